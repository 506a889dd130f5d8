#pragma once
// Helpers the algorithm tests share: an identity shaper and an observer that records its calls.

#include <memory>
#include <string>
#include <vector>

#include <moshape/algorithms/algorithm.hpp>
#include <moshape/shaping/shaper.hpp>

namespace moshape::testing_support {

// Selection sees the raw objectives unchanged.
class IdentityShaper final : public Shaper {
 public:
  std::string spec() const override { return "identity"; }
  ObjectiveMatrix shape(const PopulationView& population) override { return population.raw; }
  std::unique_ptr<Shaper> clone() const override { return std::make_unique<IdentityShaper>(); }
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
