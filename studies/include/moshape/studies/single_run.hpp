#pragma once
// One run from a RunConfig to its output directory:
//   front.csv        final non-dominated set, raw objectives in the problem's own sense
//   genomes.csv      the decision vectors of the front members
//   generations.csv  one row per generation: generation,evaluations,hypervolume,front_size,seconds,
//                    refinement_evaluations,refinement_nonfinite (after-run refinement adds one
//                    last row, generation = last + 1, with the refined front's statistics)
//   trajectories.csv rover runs: every front member's path, member,step,rover,x,y
//   run.yaml         the resolved configuration, enough to rerun the run
// Files are written into a staging directory that is renamed into place only when complete,
// so an interrupted or failed run leaves no half-written output, and an existing run is never
// overwritten.

#include <functional>
#include <string>

#include <moshape/algorithms/algorithm.hpp>
#include <moshape/studies/run_config.hpp>

namespace moshape {

struct SingleRunOutcome {
  RunConfig resolved;  // canonical shaping spec, reference point filled in
  std::vector<std::string> objective_names;
  std::vector<Sense> senses;
  RunResult result;
  std::vector<GenerationStats> generations;
  // Rover runs: each front member's positions, (steps + 1) x 2R, keyed by member index.
  std::vector<std::pair<std::size_t, SampleMatrix>> trajectories;
};

// Runs `config`; `progress` (may be empty) sees every generation's statistics as they come.
// `registry` resolves the shaping spec; config.plugins are loaded into it first.
SingleRunOutcome execute_run(const RunConfig& config, ShaperRegistry& registry,
                             const Observer& progress = {});

// Writes the outcome into `directory` (which must not exist or be empty).
void write_run_outputs(const std::string& directory, const SingleRunOutcome& outcome);

}  // namespace moshape
