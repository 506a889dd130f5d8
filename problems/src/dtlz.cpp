#include <moshape/problems/dtlz.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <moshape/core/errors.hpp>

#include "front_sampling.hpp"

namespace moshape {
namespace {

constexpr double pi = std::numbers::pi;

std::size_t standard_k(int number) {
  if (number == 1) return 5;
  if (number == 7) return 20;
  return 10;
}

// g of DTLZ1 and DTLZ3: a Rastrigin-like multimodal distance function.
double rastrigin_g(const Eigen::Ref<const Vector>& tail) {
  double sum = 0.0;
  for (const double xi : tail)
    sum += (xi - 0.5) * (xi - 0.5) - std::cos(20.0 * pi * (xi - 0.5));
  return 100.0 * (static_cast<double>(tail.size()) + sum);
}

double sphere_g(const Eigen::Ref<const Vector>& tail) {
  return (tail.array() - 0.5).square().sum();
}

// f_m = radius * prod_{i < M-1-m} cos(angle_i) * (m > 0 ? sin(angle_{M-1-m}) : 1).
Vector sphere_objectives(const Vector& angles, double radius) {
  const Eigen::Index m_count = angles.size() + 1;
  Vector f(m_count);
  for (Eigen::Index m = 0; m < m_count; ++m) {
    double value = radius;
    for (Eigen::Index i = 0; i < m_count - 1 - m; ++i)
      value *= std::cos(angles[i]);
    if (m > 0) value *= std::sin(angles[m_count - 1 - m]);
    f[m] = value;
  }
  return f;
}

// DTLZ5/6 angles: theta_1 = x_1 pi/2; the others pi/(4(1+g)) (1 + 2 g x_i), pi/4 on the front.
Vector degenerate_angles(const Vector& x, Eigen::Index m_count, double g) {
  Vector angles(m_count - 1);
  angles[0] = x[0] * pi / 2.0;
  for (Eigen::Index i = 1; i < m_count - 1; ++i) {
    angles[i] = pi / (4.0 * (1.0 + g)) * (1.0 + 2.0 * g * x[i]);
  }
  return angles;
}

// One coordinate's share t (1 + sin(3 pi t)) of DTLZ7's h.
double dtlz7_gain(double t) {
  return t * (1.0 + std::sin(3.0 * pi * t));
}

// The values of one of the first M-1 coordinates that lie on DTLZ7's front (h is separable,
// so the front is the product of these sets); ends of the sets are resolved to 1e-5.
std::vector<double> dtlz7_front_coordinates() {
  return detail::non_dominated_parameters([](double t) { return -dtlz7_gain(t); }, 100001);
}

}  // namespace

std::size_t dtlz_standard_variables(int number, std::size_t objectives) {
  return objectives + standard_k(number) - 1;
}

DtlzProblem::DtlzProblem(int number, std::size_t objectives, std::size_t variables)
    : number_(number), objectives_(objectives), variables_(variables) {
  if (number < 1 || number > 7) {
    throw InvalidArgument("dtlz: number = " + std::to_string(number) +
                          " is invalid; expected 1 to 7");
  }
  if (objectives < 2) {
    throw InvalidArgument(name() + ": objectives = " + std::to_string(objectives) +
                          " is invalid; expected a number >= 2");
  }
  if (variables_ == 0) variables_ = dtlz_standard_variables(number, objectives);
  if (variables_ < objectives_) {
    throw InvalidArgument(name() + ": variables = " + std::to_string(variables) +
                          " is invalid; expected 0 (standard) or a number >= objectives (" +
                          std::to_string(objectives) + ")");
  }
}

std::string DtlzProblem::name() const {
  return "dtlz" + std::to_string(number_);
}

std::vector<std::string> DtlzProblem::objective_names() const {
  std::vector<std::string> names;
  for (std::size_t m = 1; m <= objectives_; ++m)
    names.push_back("f" + std::to_string(m));
  return names;
}

std::vector<Sense> DtlzProblem::senses() const {
  return std::vector<Sense>(objectives_, Sense::minimise);
}

Bounds DtlzProblem::bounds() const {
  const auto n = static_cast<Eigen::Index>(variables_);
  return Bounds{Vector::Zero(n), Vector::Ones(n)};
}

Vector DtlzProblem::objectives(const Vector& x) const {
  const auto m_count = static_cast<Eigen::Index>(objectives_);
  const Eigen::Index k = x.size() - m_count + 1;
  const auto tail = x.tail(k);
  switch (number_) {
    case 1: {
      const double scale = 0.5 * (1.0 + rastrigin_g(tail));
      Vector f(m_count);
      for (Eigen::Index m = 0; m < m_count; ++m) {
        double value = scale;
        for (Eigen::Index i = 0; i < m_count - 1 - m; ++i)
          value *= x[i];
        if (m > 0) value *= 1.0 - x[m_count - 1 - m];
        f[m] = value;
      }
      return f;
    }
    case 2:
    case 3: {
      const double g = number_ == 2 ? sphere_g(tail) : rastrigin_g(tail);
      return sphere_objectives(x.head(m_count - 1) * (pi / 2.0), 1.0 + g);
    }
    case 4: {
      // alpha = 100 crowds solutions towards the f_M axis.
      const Vector angles = (x.head(m_count - 1).array().pow(100.0) * (pi / 2.0)).matrix();
      return sphere_objectives(angles, 1.0 + sphere_g(tail));
    }
    case 5:
    case 6: {
      const double g = number_ == 5 ? sphere_g(tail) : tail.array().pow(0.1).sum();
      return sphere_objectives(degenerate_angles(x, m_count, g), 1.0 + g);
    }
    default: {
      const double g = 1.0 + 9.0 / static_cast<double>(k) * tail.sum();
      Vector f(m_count);
      f.head(m_count - 1) = x.head(m_count - 1);
      double h = static_cast<double>(m_count);
      for (Eigen::Index i = 0; i < m_count - 1; ++i)
        h -= dtlz7_gain(x[i]) / (1.0 + g);
      f[m_count - 1] = (1.0 + g) * h;
      return f;
    }
  }
}

Evaluation DtlzProblem::evaluate(const Vector& x) const {
  return Evaluation{objectives(x), x.transpose()};
}

ObjectiveMatrix DtlzProblem::pareto_front(std::size_t points) const {
  const auto m_count = static_cast<Eigen::Index>(objectives_);
  points = std::max<std::size_t>(points, 2);
  if (number_ == 1) return 0.5 * detail::simplex_lattice(objectives_, points);
  if (number_ <= 4) {
    ObjectiveMatrix front = detail::simplex_lattice(objectives_, points);
    front.rowwise().normalize();
    return front;
  }
  if (number_ <= 6) {
    ObjectiveMatrix front(static_cast<Eigen::Index>(points), m_count);
    Vector x = Vector::Zero(m_count);  // only x_1 matters when g = 0
    for (std::size_t i = 0; i < points; ++i) {
      x[0] = static_cast<double>(i) / static_cast<double>(points - 1);
      front.row(static_cast<Eigen::Index>(i)) =
          sphere_objectives(degenerate_angles(x, m_count, 0.0), 1.0).transpose();
    }
    return front;
  }
  // DTLZ7: grid over the front's coordinate sets, f_M = 2 (M - sum t/2 (1 + sin 3 pi t)).
  const auto axes = static_cast<std::size_t>(m_count - 1);
  auto per_axis = static_cast<std::size_t>(
      std::floor(std::pow(static_cast<double>(points), 1.0 / static_cast<double>(axes)) + 1e-9));
  const std::vector<double> values =
      detail::pick_evenly(dtlz7_front_coordinates(), std::max<std::size_t>(per_axis, 2));
  per_axis = values.size();
  std::size_t total = 1;
  for (std::size_t a = 0; a < axes; ++a)
    total *= per_axis;
  ObjectiveMatrix front(static_cast<Eigen::Index>(total), m_count);
  for (std::size_t row = 0; row < total; ++row) {
    std::size_t code = row;
    double h = static_cast<double>(m_count);
    for (std::size_t a = 0; a < axes; ++a) {
      const double t = values[code % per_axis];
      code /= per_axis;
      front(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(a)) = t;
      h -= dtlz7_gain(t) / 2.0;
    }
    front(static_cast<Eigen::Index>(row), m_count - 1) = 2.0 * h;
  }
  return front;
}

Vector DtlzProblem::reference_point() const {
  const auto m_count = static_cast<Eigen::Index>(objectives_);
  if (number_ == 1) return Vector::Constant(m_count, 0.55);
  if (number_ <= 4) return Vector::Constant(m_count, 1.1);
  if (number_ <= 6) return detail::padded_nadir(pareto_front(1001));
  // DTLZ7: coordinates i < M range over [0, max t]; f_M from 2M - (M-1) max gain to 2M.
  const std::vector<double> values = dtlz7_front_coordinates();
  double best_gain = 0.0;
  for (const double t : values)
    best_gain = std::max(best_gain, dtlz7_gain(t));
  Vector reference = Vector::Constant(m_count, 1.1 * values.back());
  const double nadir = 2.0 * static_cast<double>(m_count);
  reference[m_count - 1] = nadir + 0.1 * static_cast<double>(m_count - 1) * best_gain;
  return reference;
}

}  // namespace moshape
