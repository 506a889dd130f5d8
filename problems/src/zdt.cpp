#include <moshape/problems/zdt.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <moshape/core/errors.hpp>

#include "front_sampling.hpp"

namespace moshape {
namespace {

constexpr double pi = std::numbers::pi;

double zdt6_f1(double x1) {
  return 1.0 - std::exp(-4.0 * x1) * std::pow(std::sin(6.0 * pi * x1), 6);
}

// Smallest f1 of ZDT6 (about 0.2807753191): golden-section search on the first bump of
// exp(-4x) sin^6(6 pi x), x in [0, 1/6], which is unimodal there.
double zdt6_min_f1() {
  double low = 0.0;
  double high = 1.0 / 6.0;
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int i = 0; i < 200; ++i) {
    const double a = high - ratio * (high - low);
    const double b = low + ratio * (high - low);
    if (zdt6_f1(a) < zdt6_f1(b)) {
      high = b;
    } else {
      low = a;
    }
  }
  return zdt6_f1(0.5 * (low + high));
}

// ZDT3's f2 on the g = 1 curve.
double zdt3_front_f2(double f1) {
  return 1.0 - std::sqrt(f1) - f1 * std::sin(10.0 * pi * f1);
}

// f2 = g * h(f1 / g) for each function.
double zdt_f2(ZdtFunction function, double f1, double g) {
  const double ratio = f1 / g;
  switch (function) {
    case ZdtFunction::zdt1:
    case ZdtFunction::zdt4:
      return g * (1.0 - std::sqrt(ratio));
    case ZdtFunction::zdt2:
    case ZdtFunction::zdt6:
      return g * (1.0 - ratio * ratio);
    case ZdtFunction::zdt3:
      return g * (1.0 - std::sqrt(ratio) - ratio * std::sin(10.0 * pi * f1));
  }
  return 0.0;
}

double zdt_g(ZdtFunction function, const Vector& x) {
  const auto n = static_cast<double>(x.size());
  const auto tail = x.tail(x.size() - 1);
  switch (function) {
    case ZdtFunction::zdt4: {
      double sum = 0.0;
      for (const double xi : tail)
        sum += xi * xi - 10.0 * std::cos(4.0 * pi * xi);
      return 1.0 + 10.0 * (n - 1.0) + sum;
    }
    case ZdtFunction::zdt6:
      return 1.0 + 9.0 * std::pow(tail.sum() / (n - 1.0), 0.25);
    default:
      return 1.0 + 9.0 * tail.sum() / (n - 1.0);
  }
}

}  // namespace

std::string to_string(ZdtFunction function) {
  switch (function) {
    case ZdtFunction::zdt1:
      return "zdt1";
    case ZdtFunction::zdt2:
      return "zdt2";
    case ZdtFunction::zdt3:
      return "zdt3";
    case ZdtFunction::zdt4:
      return "zdt4";
    case ZdtFunction::zdt6:
      return "zdt6";
  }
  return "zdt?";
}

std::size_t zdt_standard_variables(ZdtFunction function) {
  return function == ZdtFunction::zdt4 || function == ZdtFunction::zdt6 ? 10 : 30;
}

ZdtProblem::ZdtProblem(ZdtFunction function, std::size_t variables)
    : function_(function),
      variables_(variables == 0 ? zdt_standard_variables(function) : variables) {
  if (variables_ < 2) {
    throw InvalidArgument(to_string(function) + ": variables = " + std::to_string(variables) +
                          " is invalid; expected 0 (standard) or a number >= 2");
  }
}

std::string ZdtProblem::name() const {
  return to_string(function_);
}

Bounds ZdtProblem::bounds() const {
  const auto n = static_cast<Eigen::Index>(variables_);
  Bounds box{Vector::Zero(n), Vector::Ones(n)};
  if (function_ == ZdtFunction::zdt4) {
    box.lower.tail(n - 1).setConstant(-5.0);
    box.upper.tail(n - 1).setConstant(5.0);
  }
  return box;
}

Vector ZdtProblem::objectives(const Vector& x) const {
  const double f1 = function_ == ZdtFunction::zdt6 ? zdt6_f1(x[0]) : x[0];
  const double g = zdt_g(function_, x);
  Vector f(2);
  f << f1, zdt_f2(function_, f1, g);
  return f;
}

Evaluation ZdtProblem::evaluate(const Vector& x) const {
  return Evaluation{objectives(x), x.transpose()};
}

ObjectiveMatrix ZdtProblem::pareto_front(std::size_t points) const {
  points = std::max<std::size_t>(points, 2);
  std::vector<double> f1;
  if (function_ == ZdtFunction::zdt3) {
    // Oversampled 20x: the non-dominated part covers about a third of f1 in [0, 1].
    f1 = detail::pick_evenly(
        detail::non_dominated_parameters(zdt3_front_f2, std::max<std::size_t>(20 * points, 10000)),
        points);
  } else {
    const double low = function_ == ZdtFunction::zdt6 ? zdt6_min_f1() : 0.0;
    for (std::size_t i = 0; i < points; ++i) {
      f1.push_back(low + (1.0 - low) * static_cast<double>(i) / static_cast<double>(points - 1));
    }
  }
  ObjectiveMatrix front(static_cast<Eigen::Index>(f1.size()), 2);
  for (std::size_t i = 0; i < f1.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    front(row, 0) = f1[i];
    front(row, 1) = zdt_f2(function_, f1[i], 1.0);
  }
  return front;
}

Vector ZdtProblem::reference_point() const {
  if (function_ == ZdtFunction::zdt1 || function_ == ZdtFunction::zdt2 ||
      function_ == ZdtFunction::zdt4) {
    return Vector::Constant(2, 1.1);  // exact: the front spans [0,1] x [0,1]
  }
  return detail::padded_nadir(pareto_front(10001));
}

}  // namespace moshape
