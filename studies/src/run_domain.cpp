#include "run_domain.hpp"

#include <iomanip>
#include <sstream>

#include <moshape/problems/rover/rover.hpp>
#include <moshape/problems/synthetic.hpp>

namespace moshape::detail {
namespace {

class SyntheticDomain final : public RunDomain {
 public:
  Problem make_problem(const RunConfig& config, const std::string&) const override {
    return make_synthetic_problem(config.problem, {config.objectives, config.variables});
  }
  std::vector<double> default_reference_point(const Problem& problem) const override {
    const Vector reference = synthetic_reference_point(problem);
    return {reference.data(), reference.data() + reference.size()};
  }
  std::vector<IndexRange> agent_blocks(const Problem&) const override { return {}; }
  std::vector<RunFile> extra_outputs(const Problem&, const RunResult&,
                                     const std::vector<std::size_t>&) const override {
    return {};
  }
};

class RoverDomain final : public RunDomain {
 public:
  Problem make_problem(const RunConfig& config, const std::string& scenario_text) const override {
    return rover::RoverProblem(rover::parse_rover_scenario(scenario_text, config.scenario));
  }
  // Rover rewards are non-negative: the hypervolume of the rewards above zero.
  std::vector<double> default_reference_point(const Problem& problem) const override {
    return std::vector<double>(problem.objective_count(), 0.0);
  }
  std::vector<IndexRange> agent_blocks(const Problem& problem) const override {
    std::vector<IndexRange> blocks;
    for (const auto& [begin, end] : rover_of(problem).agent_blocks())
      blocks.push_back({begin, end});
    return blocks;
  }
  // trajectories.csv: every front member's path, member,step,rover,x,y.
  std::vector<RunFile> extra_outputs(const Problem& problem, const RunResult& result,
                                     const std::vector<std::size_t>& front) const override {
    std::ostringstream out;
    out << std::setprecision(17) << "member,step,rover,x,y\n";
    for (std::size_t member : front) {
      const SampleMatrix positions = rover_of(problem).trajectory(result.genomes[member]).positions;
      for (Eigen::Index step = 0; step < positions.rows(); ++step) {
        for (Eigen::Index rover = 0; rover < positions.cols() / 2; ++rover) {
          out << member << ',' << step << ',' << rover << ',' << positions(step, 2 * rover) << ','
              << positions(step, 2 * rover + 1) << '\n';
        }
      }
    }
    return {{"trajectories.csv", out.str()}};
  }

 private:
  static const rover::RoverProblem& rover_of(const Problem& problem) {
    // make_problem built it, so the type is known.
    return *problem.extract<rover::RoverProblem>();
  }
};

}  // namespace

const RunDomain& run_domain_of(const RunConfig& config) {
  static const SyntheticDomain synthetic;
  static const RoverDomain rover;
  if (config.scenario.empty()) return synthetic;
  return rover;
}

}  // namespace moshape::detail
