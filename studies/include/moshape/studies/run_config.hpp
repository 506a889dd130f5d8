#pragma once
// The full configuration of one optimisation run, as `moshape run` and study specs give it.
// It is a plain validated struct; run.yaml stores it resolved (every default written out), and
// reading that file back gives the same configuration, so any run can be repeated exactly.

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <moshape/algorithms/algorithm.hpp>
#include <moshape/algorithms/nsga2.hpp>
#include <moshape/core/problem.hpp>
#include <moshape/shaping/registry.hpp>

namespace moshape {

struct RunConfig {
  // Problem: a rover scenario file when `scenario` is set, else a synthetic problem by name
  // (zdt1..zdt6, dtlz1..dtlz7).
  std::string scenario;
  std::string problem = "zdt1";
  std::size_t objectives = 0;  // 0 = the problem's standard count
  std::size_t variables = 0;   // 0 = the problem's standard count

  // Algorithm and its stopping rule: generations, or an evaluation budget when > 0.
  std::string algorithm = "nsga2";  // nsga2 or spea2
  std::size_t population = 100;
  std::size_t archive = 0;  // SPEA2 archive size; 0 = population
  // NSGA-II's truncation of the last front; anything but crowding is an error for spea2.
  Nsga2Survival survival = Nsga2Survival::crowding;
  std::size_t generations = 250;
  std::size_t evaluations = 0;

  // Variation: crossover sbx|none|sbx-per-agent (rover: SBX applied to each rover's policy as
  // a block), mutation polynomial|policy.
  std::string crossover = "sbx";
  double crossover_probability = 0.9;
  double crossover_eta = 20.0;
  std::string mutation = "polynomial";
  double mutation_probability = 0.0;  // polynomial, per variable; 0 = 1/n
  double mutation_eta = 20.0;         // polynomial
  double mutation_rate = 0.75;        // policy
  double mutation_scale = 0.5;        // policy

  // Fitness shaping: a registry spec, and plug-ins that add rules.
  std::string shaping = "none";
  std::vector<std::string> plugins;

  // NLopt refinement spec (see parse_refinement_spec); empty = none. every=0 refines the final
  // front after the run, every=K >= 1 inside the run.
  std::string refine;

  std::uint64_t seed = 1;
  std::size_t threads = 1;

  // Hypervolume reference point in the problem's own sense; empty = the problem's default.
  std::vector<double> reference_point;

  // The paper's Table 1 settings for rover runs: population 75, 10 000 generations, policy
  // mutation 0.75 / 0.5, no crossover.
  static RunConfig rover_defaults(const std::string& scenario);

  std::string validation_error() const;  // empty when valid; names the field, value and rule
  void validate() const;                 // throws InvalidArgument(validation_error())
};

// Writes `config` as YAML (every field). `shaping` should already be canonical.
void write_run_config(std::ostream& out, const RunConfig& config);

// Reads a run.yaml (or any subset of its keys; missing keys keep their defaults). Throws
// Error naming the file, the key (and line) and what was expected.
RunConfig read_run_config(const std::string& path);

// The pieces a configuration resolves to.
Problem make_run_problem(const RunConfig& config);
std::unique_ptr<Algorithm> make_run_algorithm(const RunConfig& config, const Problem& problem);

}  // namespace moshape
