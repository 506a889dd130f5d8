#include <moshape/studies/single_run.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include <moshape/algorithms/refinement.hpp>
#include <moshape/core/errors.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/problems/rover/rover.hpp>
#include <moshape/problems/synthetic.hpp>
#include <moshape/shaping/plugin.hpp>

namespace moshape {
namespace {

namespace fs = std::filesystem;

// The reference point in the internal (minimised) sense.
Vector internal_reference(const std::vector<double>& reference, const std::vector<Sense>& senses) {
  Vector internal(static_cast<Eigen::Index>(reference.size()));
  for (std::size_t i = 0; i < reference.size(); ++i) {
    internal[static_cast<Eigen::Index>(i)] =
        senses[i] == Sense::maximise ? -reference[i] : reference[i];
  }
  return internal;
}

std::ofstream open_for_writing(const fs::path& path) {
  std::ofstream out(path);
  if (!out) throw Error(path.string() + ": cannot open file for writing");
  out << std::setprecision(17);
  return out;
}

void close_checked(std::ofstream& out, const fs::path& path) {
  out.close();
  if (!out) throw Error(path.string() + ": write failed");
}

void write_front(const fs::path& dir, const SingleRunOutcome& outcome) {
  const std::vector<std::size_t> front = non_dominated_indices(outcome.result.objectives);
  const std::vector<Sense>& senses = outcome.senses;
  {
    const fs::path path = dir / "front.csv";
    std::ofstream out = open_for_writing(path);
    out << "member";
    for (const std::string& name : outcome.objective_names)
      out << ',' << name;
    out << '\n';
    for (std::size_t member : front) {
      out << member;
      for (std::size_t j = 0; j < senses.size(); ++j) {
        const double internal = outcome.result.objectives(static_cast<Eigen::Index>(member),
                                                          static_cast<Eigen::Index>(j));
        out << ',' << (senses[j] == Sense::maximise ? -internal : internal);
      }
      out << '\n';
    }
    close_checked(out, path);
  }
  const fs::path path = dir / "genomes.csv";
  std::ofstream out = open_for_writing(path);
  out << "member";
  const Eigen::Index dimension = front.empty() ? 0 : outcome.result.genomes[front[0]].size();
  for (Eigen::Index i = 0; i < dimension; ++i)
    out << ",x" << i;
  out << '\n';
  for (std::size_t member : front) {
    out << member;
    const Vector& genome = outcome.result.genomes[member];
    for (Eigen::Index i = 0; i < genome.size(); ++i)
      out << ',' << genome[i];
    out << '\n';
  }
  close_checked(out, path);
}

void write_generations(const fs::path& dir, const std::vector<GenerationStats>& generations) {
  const fs::path path = dir / "generations.csv";
  std::ofstream out = open_for_writing(path);
  out << "generation,evaluations,hypervolume,front_size,seconds,refinement_evaluations,"
         "refinement_nonfinite\n";
  for (const GenerationStats& g : generations) {
    out << g.generation << ',' << g.evaluations << ',' << g.hypervolume << ',' << g.front_size
        << ',' << g.seconds << ',' << g.refinement_evaluations << ',' << g.refinement_nonfinite
        << '\n';
  }
  close_checked(out, path);
}

void write_trajectories(const fs::path& dir, const SingleRunOutcome& outcome) {
  const fs::path path = dir / "trajectories.csv";
  std::ofstream out = open_for_writing(path);
  out << "member,step,rover,x,y\n";
  for (const auto& [member, positions] : outcome.trajectories) {
    for (Eigen::Index step = 0; step < positions.rows(); ++step) {
      for (Eigen::Index rover = 0; rover < positions.cols() / 2; ++rover) {
        out << member << ',' << step << ',' << rover << ',' << positions(step, 2 * rover) << ','
            << positions(step, 2 * rover + 1) << '\n';
      }
    }
  }
  close_checked(out, path);
}

// The statistics of the final population after an after-run refinement, as one more row.
GenerationStats refined_row(const GenerationStats& last, const RunResult& result,
                            const Vector& reference, double seconds) {
  GenerationStats row = last;
  row.generation = last.generation + 1;
  row.evaluations = result.evaluations;
  const std::vector<std::size_t> front = non_dominated_indices(result.objectives);
  ObjectiveMatrix points(static_cast<Eigen::Index>(front.size()), result.objectives.cols());
  for (std::size_t i = 0; i < front.size(); ++i) {
    points.row(static_cast<Eigen::Index>(i)) =
        result.objectives.row(static_cast<Eigen::Index>(front[i]));
  }
  row.hypervolume = hypervolume(points, reference);
  row.front_size = front.size();
  row.seconds = seconds;
  row.refinement_evaluations = result.refinement.evaluations;
  row.refinement_nonfinite = result.refinement.nonfinite;
  return row;
}

bool holds_anything(const fs::path& dir) {
  return fs::exists(dir) && (!fs::is_directory(dir) || !fs::is_empty(dir));
}

}  // namespace

SingleRunOutcome execute_run(const RunConfig& config, ShaperRegistry& registry,
                             const Observer& progress) {
  config.validate();
  for (const std::string& plugin : config.plugins)
    load_shaping_plugin(plugin, registry);
  std::unique_ptr<Shaper> shaper = registry.make(config.shaping);
  const Problem problem = make_run_problem(config);
  const auto start = std::chrono::steady_clock::now();

  SingleRunOutcome outcome;
  outcome.resolved = config;
  outcome.resolved.shaping = shaper->spec();
  outcome.objective_names = problem.objective_names();
  outcome.senses = problem.senses();
  if (outcome.resolved.reference_point.empty()) {
    if (is_synthetic(problem)) {
      const Vector reference = synthetic_reference_point(problem);
      outcome.resolved.reference_point.assign(reference.data(),
                                              reference.data() + reference.size());
    } else {
      // Rover rewards are non-negative: the hypervolume of the rewards above zero.
      outcome.resolved.reference_point.assign(problem.objective_count(), 0.0);
    }
  }
  std::optional<RefinementSettings> refinement;
  if (!config.refine.empty()) {
    refinement = parse_refinement_spec(config.refine);
    outcome.resolved.refine = refinement->to_spec();
  }
  if (outcome.resolved.reference_point.size() != problem.objective_count()) {
    throw InvalidArgument("reference_point has " +
                          std::to_string(outcome.resolved.reference_point.size()) +
                          " values; problem '" + problem.name() + "' has " +
                          std::to_string(problem.objective_count()) + " objectives");
  }

  RunLimits limits;
  limits.generations = config.generations;
  limits.evaluations = config.evaluations;
  // An after-run refinement spends its evaluations inside the run's budget: the run keeps
  // members x budget of it back for the refinement.
  const bool refine_after = refinement && refinement->every == 0;
  if (refine_after && config.evaluations > 0) {
    const std::size_t reserve = refinement->members * refinement->budget;
    if (config.evaluations <= reserve) {
      throw InvalidArgument("evaluations = " + std::to_string(config.evaluations) +
                            " leaves nothing for the run after the refinement's reserve of " +
                            std::to_string(reserve) + " (members x budget); expected more");
    }
    limits.evaluations = config.evaluations - reserve;
  }
  limits.reference_point = internal_reference(outcome.resolved.reference_point, problem.senses());
  const std::unique_ptr<Algorithm> algorithm = make_run_algorithm(config, problem);
  outcome.result =
      algorithm->run(problem, *shaper, limits, config.seed, [&](const GenerationStats& stats) {
        outcome.generations.push_back(stats);
        if (progress) progress(stats);
      });
  if (refine_after) {
    const std::optional<std::size_t> budget =
        config.evaluations > 0
            ? std::optional<std::size_t>(config.evaluations - outcome.result.evaluations)
            : std::nullopt;
    outcome.result = refine_result(problem, std::move(outcome.result), *refinement, config.seed,
                                   shaper.get(), budget);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    outcome.generations.push_back(
        refined_row(outcome.generations.back(), outcome.result, limits.reference_point, seconds));
  }
  if (const auto* rover = problem.extract<rover::RoverProblem>()) {
    for (std::size_t member : non_dominated_indices(outcome.result.objectives)) {
      outcome.trajectories.emplace_back(
          member, rover->trajectory(outcome.result.genomes[member]).positions);
    }
  }
  return outcome;
}

void write_run_outputs(const std::string& directory, const SingleRunOutcome& outcome) {
  const fs::path target(directory);
  if (holds_anything(target)) {
    throw Error("output directory '" + directory +
                "' already exists and is not empty; choose another one (runs are never "
                "overwritten)");
  }
  // Everything goes to a sibling staging directory first, renamed into place when complete.
  fs::path staging = target;
  staging += ".partial";
  fs::remove_all(staging);
  fs::create_directories(staging);
  try {
    write_front(staging, outcome);
    write_generations(staging, outcome.generations);
    if (!outcome.trajectories.empty()) write_trajectories(staging, outcome);
    const fs::path yaml = staging / "run.yaml";
    std::ofstream out = open_for_writing(yaml);
    write_run_config(out, outcome.resolved);
    close_checked(out, yaml);
    if (fs::exists(target)) fs::remove(target);  // empty directory
    fs::rename(staging, target);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(staging, ignored);
    throw;
  }
}

}  // namespace moshape
