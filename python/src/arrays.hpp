#pragma once
// numpy arrays in and out of the bindings. Input: a C-contiguous float64 array is viewed in
// place (RowMajorView over its buffer); anything else array-like is converted once to such an
// array, which the returned holder keeps alive. A wrong dtype, rank or shape is a ValueError
// naming the function, the argument, the shape received and the shape expected.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <string>
#include <vector>

#include <moshape/core/types.hpp>

namespace moshape::python {

namespace py = pybind11;

/// float64, C order: the layout every kernel reads without a copy.
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// An argument read as float64 in C order, with its shape checked.
struct ArrayArgument {
  DoubleArray array;    ///< the caller's array itself when it had that layout, else its conversion
  bool copied = false;  ///< whether a conversion was needed

  const double* data() const { return array.data(); }
  py::ssize_t dim(py::ssize_t axis) const { return array.shape(axis); }
};

/// `value` as a float64 C-order array of `rank` dimensions. `function` and `argument` name the
/// call in messages, `expected` the shape in words, e.g. "(n points, m objectives)". Refuses
/// non-numeric dtypes (complex, strings, objects) and other ranks with a ValueError.
ArrayArgument array_argument(py::handle value, int rank, const std::string& function,
                             const std::string& argument, const std::string& expected);

/// The number of dimensions numpy reads `value` with; -1 when it cannot read it as an array.
int array_rank(py::handle value);

/// A 2-D argument as a view of its rows.
inline RowMajorView rows_of(const ArrayArgument& argument) {
  return RowMajorView(argument.data(), argument.dim(0), argument.dim(1));
}

/// "(3, 4)", as numpy prints a shape.
std::string shape_text(const py::array& array);

/// A 1-D argument of exactly `size` values (a reference point) as a Vector.
Vector vector_argument(py::handle value, Eigen::Index size, const std::string& function,
                       const std::string& argument, const std::string& expected);

/// `maximise` as one flag per objective: a bool for all of them, or a sequence of `objectives`
/// bools (numpy bool arrays included). Anything else is a ValueError naming the function.
std::vector<bool> maximise_flags(py::handle maximise, Eigen::Index objectives,
                                 const std::string& function);

/// Points in the minimised sense: the caller's buffer as it is when nothing is maximised,
/// else a copy with the maximised columns negated (so `maximise` costs one copy).
class MinimisedPoints {
 public:
  MinimisedPoints(const ArrayArgument& points, const std::vector<bool>& maximise);
  RowMajorView view() const { return RowMajorView(data_, rows_, cols_); }

 private:
  ObjectiveMatrix flipped_;  // empty unless some objective is maximised
  const double* data_;
  Eigen::Index rows_;
  Eigen::Index cols_;
};

/// Negates the maximised entries of a point in place.
void flip_maximised(Vector& point, const std::vector<bool>& maximise);

/// A new numpy array holding `matrix` (rows x cols, C order).
py::array_t<double> to_numpy(const ObjectiveMatrix& matrix);
/// A new 1-D numpy array holding `vector`.
py::array_t<double> to_numpy(const Vector& vector);
/// A new 1-D int64 numpy array of indices.
py::array_t<std::int64_t> to_numpy(const std::vector<std::size_t>& indices);
/// Vectors of equal length as the rows of a new 2-D array (0 x 0 when empty).
py::array_t<double> rows_to_numpy(const std::vector<Vector>& rows);

}  // namespace moshape::python
