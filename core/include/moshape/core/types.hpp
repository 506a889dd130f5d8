#pragma once
/// \file
/// Basic value types shared by every moshape unit.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace moshape {

/// A half-open range [begin, end) of genome indices, e.g. one agent's policy parameters.
struct IndexRange {
  std::size_t begin = 0;  ///< first index
  std::size_t end = 0;    ///< one past the last index
};

/// One row per individual (or point), one column per objective. Row-major so that a point's
/// coordinates are contiguous, which is what every indicator kernel walks over.
using ObjectiveMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Behaviour samples of one individual: rows are samples (e.g. time steps), columns features.
using SampleMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// A read-only view of row-major values owned elsewhere: an ObjectiveMatrix or SampleMatrix, a
/// C-contiguous numpy array, one sample set of a larger buffer. The indicator, Pareto and
/// entropy functions read their point sets through it, so a caller's contiguous buffer is never
/// copied; a matrix converts to it implicitly, so callers pass matrices as before. It must not
/// outlive the memory it views.
class RowMajorView : public Eigen::Map<const ObjectiveMatrix> {
 public:
  using Base = Eigen::Map<const ObjectiveMatrix>;  ///< what it is: an Eigen map, read-only
  /// `rows` rows of `cols` contiguous values each, starting at `data`.
  RowMajorView(const double* data, Eigen::Index rows, Eigen::Index cols) : Base(data, rows, cols) {}
  /// The whole of `matrix` (implicit: a matrix is passed wherever a view is taken).
  // NOLINTNEXTLINE(google-explicit-constructor)
  RowMajorView(const ObjectiveMatrix& matrix) : Base(matrix.data(), matrix.rows(), matrix.cols()) {}
};
using ObjectiveView = RowMajorView;  ///< objective values, one row per point
using SampleView = RowMajorView;     ///< behaviour samples, one row per sample

/// A decision vector, an objective vector or a reference point.
using Vector = Eigen::VectorXd;

/// Every objective is minimised internally; a problem states the sense in which its users read
/// each objective, and I/O converts at the boundary.
enum class Sense { minimise, maximise };

std::string to_string(Sense sense);  ///< "minimise" or "maximise"
/// Accepts "min", "minimise", "minimize", "max", "maximise", "maximize"; throws otherwise.
Sense sense_from_string(const std::string& text);

/// Converts values between the problem's own sense and the internal (minimised) sense. The map
/// is its own inverse: negation for maximised objectives, identity otherwise.
void flip_to_minimisation(ObjectiveMatrix& values, const std::vector<Sense>& senses);

}  // namespace moshape
