#pragma once
/// \file
/// The empirical attainment function (EAF) of runs of a two-objective optimiser (Grunert da
/// Fonseca, Fonseca and Hall 2001; López-Ibáñez, Paquete and Stützle 2010, "Exploratory analysis
/// of stochastic local search algorithms in biobjective optimization"). A run is the set of
/// points it found; a point z of the objective plane is *attained* by a run when one of its
/// points weakly dominates z. EAF(z) is the fraction of runs that attain z.
///   - The k-th attainment surface is the boundary of the region attained by at least k runs
///     (k = 1: the best, k = r: the worst, k = median_level(r): the median surface), given as its
///     minimal points (the corners of its staircase).
///   - The EAF difference of two sets of runs is EAF_A(z) - EAF_B(z), which is constant on the
///     cells of the grid of all points' coordinates; it is returned as rectangles.
/// All objectives are minimised here (callers flip maximised ones, flip_to_minimisation); points
/// are the rows of n x 2 matrices.

#include <cstddef>
#include <vector>

#include <moshape/core/types.hpp>

namespace moshape {

/// The fraction of `runs` with a point weakly dominating (x, y).
double attained_fraction(const std::vector<ObjectiveMatrix>& runs, double x, double y);

/// The minimal points of the region attained by at least `level` of the runs, sorted by the
/// first objective ascending (the second then descends strictly). Empty when no point is
/// attained `level` times. Throws InvalidArgument unless 1 <= level <= runs.size() and every
/// matrix has two columns of finite values.
ObjectiveMatrix attainment_surface(const std::vector<ObjectiveMatrix>& runs, std::size_t level);

/// The level of the median (50 %) attainment surface of r runs: attained by at least half of
/// them, ceil(r / 2) (as moocore's 50th percentile).
std::size_t median_level(std::size_t runs);

/// A rectangle [x_lower, x_upper) x [y_lower, y_upper) on which EAF_A - EAF_B equals
/// `difference` (in [-1, 1], non-zero).
struct EafRectangle {
  double x_lower = 0.0;     ///< first objective, included
  double y_lower = 0.0;     ///< second objective, included
  double x_upper = 0.0;     ///< first objective, excluded
  double y_upper = 0.0;     ///< second objective, excluded
  double difference = 0.0;  ///< EAF_A - EAF_B on the rectangle
};

/// EAF_A - EAF_B on the box below `upper` (e.g. the hypervolume reference point): every
/// rectangle where it is non-zero, rectangles of equal difference that share a side merged along
/// the first objective, then rows with identical rectangles merged along the second; outside
/// them the difference is 0. Points that do not lie strictly below `upper` in both objectives
/// are ignored. Both sets need at least one run; throws InvalidArgument naming the rule.
std::vector<EafRectangle> eaf_difference(const std::vector<ObjectiveMatrix>& a,
                                         const std::vector<ObjectiveMatrix>& b,
                                         const Vector& upper);

}  // namespace moshape
