#pragma once
// Helpers the algorithm tests share: an identity shaper, a shaper that returns one non-finite
// value, a problem whose behaviour never moves, and an observer that records its calls.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <moshape/algorithms/algorithm.hpp>
#include <moshape/problems/zdt.hpp>
#include <moshape/shaping/shaper.hpp>

namespace moshape::testing_support {

// Selection sees the raw objectives unchanged.
class IdentityShaper final : public Shaper {
 public:
  std::string spec() const override { return "identity"; }
  ObjectiveMatrix shape(const PopulationView& population) override { return population.raw; }
  std::unique_ptr<Shaper> clone() const override { return std::make_unique<IdentityShaper>(); }
};

// The raw objectives, but for one entry set to `value` in generation `generation`.
class PoisonedShaper final : public Shaper {
 public:
  PoisonedShaper(std::size_t generation, Eigen::Index row, Eigen::Index column, double value)
      : generation_(generation), row_(row), column_(column), value_(value) {}
  std::string spec() const override { return "poisoned"; }
  ObjectiveMatrix shape(const PopulationView& population) override {
    ObjectiveMatrix shaped = population.raw;
    if (population.generation == generation_) shaped(row_, column_) = value_;
    return shaped;
  }
  std::unique_ptr<Shaper> clone() const override { return std::make_unique<PoisonedShaper>(*this); }

 private:
  std::size_t generation_;
  Eigen::Index row_;
  Eigen::Index column_;
  double value_;
};

// ZDT1 whose behaviour is ten identical samples, like a rover that never moves: every k-th
// nearest-neighbour distance is 0, so an entropy with floor 0 is -infinity.
struct StalledZdt1 {
  ZdtProblem zdt{ZdtFunction::zdt1};
  Bounds bounds() const { return zdt.bounds(); }
  std::vector<Sense> senses() const { return zdt.senses(); }
  Evaluation evaluate(const Vector& x) const {
    Evaluation evaluation = zdt.evaluate(x);
    evaluation.behaviour = SampleMatrix::Zero(10, 2);
    return evaluation;
  }
};

// Every observer call but the wall time, so two logs compare with ==.
struct LoggedGeneration {
  std::size_t generation;
  std::size_t evaluations;
  double hypervolume;
  std::size_t front_size;
  bool operator==(const LoggedGeneration&) const = default;
};

struct ObserverLog {
  std::vector<LoggedGeneration> rows;
  Observer observer() {
    return [this](const GenerationStats& stats) {
      rows.push_back({stats.generation, stats.evaluations, stats.hypervolume, stats.front_size});
    };
  }
};

// Results compare equal bit for bit.
inline bool identical(const RunResult& a, const RunResult& b) {
  if (a.genomes.size() != b.genomes.size() || a.evaluations != b.evaluations ||
      a.generations != b.generations || a.objectives != b.objectives) {
    return false;
  }
  for (std::size_t i = 0; i < a.genomes.size(); ++i) {
    if (a.genomes[i] != b.genomes[i] || a.behaviours[i] != b.behaviours[i]) return false;
  }
  return true;
}

}  // namespace moshape::testing_support
