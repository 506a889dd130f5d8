#include <moshape/problems/rover/registration.hpp>

#include <iomanip>
#include <numeric>
#include <sstream>

#include <moshape/core/text.hpp>
#include <moshape/problems/rover/escape.hpp>
#include <moshape/problems/rover/rover.hpp>

namespace moshape::rover {
namespace {

const RoverProblem& rover_of(const Problem& problem) {
  const RoverProblem* rover = problem.extract<RoverProblem>();
  if (rover == nullptr) {
    throw InvalidArgument("problem '" + problem.name() + "' is not a rover problem");
  }
  return *rover;
}

// The paths of `members` in trajectories.csv's layout, member,step,rover,x,y.
std::string paths_csv(std::span<const std::size_t> members,
                      const std::vector<SampleMatrix>& positions) {
  std::ostringstream out;
  out << std::setprecision(17) << "member,step,rover,x,y\n";
  for (std::size_t member : members) {
    const SampleMatrix& path = positions[member];
    for (Eigen::Index step = 0; step < path.rows(); ++step) {
      for (Eigen::Index rover = 0; rover < path.cols() / 2; ++rover) {
        out << member << ',' << step << ',' << rover << ',' << path(step, 2 * rover) << ','
            << path(step, 2 * rover + 1) << '\n';
      }
    }
  }
  return out.str();
}

// trajectories.csv: every front member's path; archive-trajectories.csv: every archive
// member's; far-pois.csv where the scenario has far POIs.
std::vector<RunFile> trajectories(const Problem& problem, const FinalMembers& kept) {
  const RoverScenario& scenario = rover_of(problem).scenario();
  const bool far = !far_pois(scenario).empty();
  // Simulated once per member the files need: the front's, or everyone's.
  std::vector<bool> in_front(kept.genomes.size(), false);
  for (const std::size_t member : kept.front)
    in_front[member] = true;
  std::vector<SampleMatrix> positions(kept.genomes.size());
  for (std::size_t member = 0; member < kept.genomes.size(); ++member) {
    if (in_front[member] || far || kept.archive)
      positions[member] = rover_of(problem).trajectory(kept.genomes[member]).positions;
  }
  std::vector<RunFile> files = {{"trajectories.csv", paths_csv(kept.front, positions)}};
  if (kept.archive) {
    std::vector<std::size_t> everyone(kept.genomes.size());
    std::iota(everyone.begin(), everyone.end(), std::size_t{0});
    files.push_back({"archive-trajectories.csv", paths_csv(everyone, positions)});
  }
  // Whether each member the run keeps is paid by a far POI: an archive may keep such a member
  // outside the global front.
  if (far) files.push_back({"far-pois.csv", kept_far_pois_csv(scenario, positions, in_front)});
  return files;
}

// A descriptor over the team's positions (2 values per rover) in the world's box.
BehaviourDescriptor team_descriptor(const RoverScenario& scenario, std::string name,
                                    std::string summary) {
  BehaviourDescriptor descriptor;
  descriptor.name = std::move(name);
  descriptor.summary = std::move(summary);
  const auto values = static_cast<Eigen::Index>(2 * scenario.rovers.size());
  descriptor.lower = Vector::Zero(values);
  descriptor.upper.resize(values);
  for (std::size_t r = 0; r < scenario.rovers.size(); ++r) {
    descriptor.components.push_back("rover" + std::to_string(r) + ".x");
    descriptor.components.push_back("rover" + std::to_string(r) + ".y");
    descriptor.upper(static_cast<Eigen::Index>(2 * r)) = scenario.width;
    descriptor.upper(static_cast<Eigen::Index>(2 * r + 1)) = scenario.height;
  }
  return descriptor;
}

// The behaviour is the joint trajectory, one row per step, (x, y) of every rover.
std::vector<BehaviourDescriptor> team_descriptors(const Problem& problem) {
  const RoverScenario& scenario = rover_of(problem).scenario();
  BehaviourDescriptor final_positions =
      team_descriptor(scenario, "final-positions", "every rover's position after the last step");
  final_positions.describe = [](const Vector&, const Evaluation& evaluation) -> Vector {
    return evaluation.behaviour.row(evaluation.behaviour.rows() - 1).transpose();
  };
  BehaviourDescriptor mean_positions =
      team_descriptor(scenario, "mean-positions", "every rover's mean position over the episode");
  mean_positions.describe = [](const Vector&, const Evaluation& evaluation) -> Vector {
    return evaluation.behaviour.colwise().mean().transpose();
  };
  return {final_positions, mean_positions};
}

// Escape from the local optimum (escape.hpp), for scenarios that name far POIs.
std::vector<TrialOutcome> escape_outcomes(const Problem& problem) {
  const RoverScenario& scenario = rover_of(problem).scenario();
  const std::vector<std::size_t> far = far_pois(scenario);
  if (far.empty()) return {};
  std::vector<std::string> names;
  for (std::size_t p : far)
    names.push_back(scenario.pois[p].name);
  TrialOutcome escape;
  escape.name = "escape";
  escape.title = "Escape from the local optimum";
  escape.explanation =
      "A trial escapes when its final front holds a member paid at least once by a far POI (" +
      join(names) +
      ": the POIs whose name starts with `far`), its payments recomputed from the member's "
      "path in trajectories.csv by the rover library's reward rule.";
  escape.achieved_column = "escaped";
  escape.rate_column = "escape rate";
  escape.members_column = "front members paid by a far POI";
  escape.judge = [scenario](const std::string& directory) {
    const TrialEscape trial = trial_escape(directory, scenario);
    return FrontVerdict{trial.escaped(), trial.members, trial.escaped_members};
  };
  escape.kept_explanation =
      "Kept: the same criterion on every member the algorithm keeps at the end (NSGA-II's final "
      "population, MOME's whole archive), from far-pois.csv, so an archive that keeps a far-POI "
      "member outside the global front is seen.";
  escape.kept_members_column = "kept members paid by a far POI";
  escape.none_achieved =
      "Every front stays with the near POIs, before the wall: a difference in hypervolume between "
      "these variants is a denser or wider near trade-off, not a way past the wall.";
  escape.judge_kept = [](const std::string& directory) {
    const TrialEscape trial = kept_escape(directory);
    return FrontVerdict{trial.escaped(), trial.members, trial.escaped_members};
  };
  return {escape};
}

}  // namespace

void register_rover_problem(ProblemRegistry& registry) {
  ProblemDomain domain;
  domain.name = "rover";
  domain.summary =
      "the paper's multi-rover domain: a team of neural-network policies, rewards maximised";
  domain.reads_file = true;
  domain.make = [](const ProblemSource& source) -> Problem {
    return RoverProblem(parse_rover_scenario(source.file_text, source.file));
  };
  // Rover rewards are non-negative: the hypervolume of the rewards above zero.
  domain.default_reference_point = [](const Problem& problem) {
    return std::vector<double>(problem.objective_count(), 0.0);
  };
  domain.agent_blocks = [](const Problem& problem) {
    std::vector<IndexRange> blocks;
    for (const auto& [begin, end] : rover_of(problem).agent_blocks())
      blocks.push_back({begin, end});
    return blocks;
  };
  domain.extra_outputs = trajectories;
  domain.descriptors = team_descriptors;
  domain.outcomes = escape_outcomes;
  registry.add(std::move(domain));
}

}  // namespace moshape::rover
