// moshape study: a whole comparative study (configurations x seeds), resumable, under MPI too.

#include <ostream>

#include <moshape/core/errors.hpp>
#include <moshape/studies/study.hpp>

#include "options.hpp"
#include "signals.hpp"

namespace po = boost::program_options;

namespace moshape::cli {

int run_study(const std::vector<std::string>& args, Streams streams) {
  po::options_description options("options");
  options.add_options()("out", po::value<std::string>(), "the study directory (required)")(
      "jobs", po::value<std::string>(),
      "trials side by side on this machine (default: one per hardware thread; under MPI: one "
      "per rank)")("extend", "allow the spec to add configurations or seeds to the study")(
      "allow-version-change",
      "continue a study whose trials another moshape version ran (refused otherwise)")(
      "dry-run", "list the trials (done / to run) and the estimated time; run nothing")(
      "spec", po::value<std::vector<std::string>>(), "the study spec (positional)");
  const ParsedOptions parsed = parse_options(args, options, "spec");
  if (parsed.help) {
    print_help(
        streams.out, "moshape study SPEC.yaml --out DIR [--jobs N] [--extend] [--dry-run]",
        "Runs every trial (configuration x seed) of a study spec that DIR does not hold\n"
        "yet: DIR/study.yaml (the resolved spec), DIR/scenarios/, DIR/trials/<id>/seed-<r>/\n"
        "(the files of `moshape run`, each appearing when complete), DIR/summary.csv (one\n"
        "row per finished trial) and DIR/failures.csv (trials that threw). Rerunning the\n"
        "same command resumes; under `mpirun -np N` rank 0 hands the trials out. Results\n"
        "are identical for any --jobs and any number of ranks.",
        options);
    return 0;
  }
  const po::variables_map& values = parsed.values;
  const std::vector<std::string> specs = values.count("spec")
                                             ? values["spec"].as<std::vector<std::string>>()
                                             : std::vector<std::string>{};
  if (specs.size() != 1) throw Error("expected one study spec (see --help)");
  if (values.count("out") == 0) throw Error("missing --out DIR: where the study lives");
  StudyOptions study_options;
  if (values.count("jobs")) {
    study_options.jobs = static_cast<std::size_t>(unsigned_value(values, "jobs"));
    if (study_options.jobs == 0) {
      throw InvalidArgument(invalid_option("jobs", "0", "an integer >= 1"));
    }
  }
  study_options.extend = values.count("extend") > 0;
  study_options.allow_version_change = values.count("allow-version-change") > 0;
  study_options.dry_run = values.count("dry-run") > 0;
  study_options.progress = &streams.err;
  study_options.interactive = streams.interactive;
  study_options.cancel = &cancel_on_signals();
  const std::string directory = values["out"].as<std::string>();
  const StudyOutcome outcome = moshape::run_study(specs[0], directory, study_options, streams.out);
  if (outcome.rank != 0 || study_options.dry_run) return outcome.failed > 0 ? 1 : 0;
  streams.out << study_overview(read_study(directory), outcome.summary) << "summary: " << directory
              << "/summary.csv (" << outcome.summary.size() << " of " << outcome.trials
              << " trials)\n";
  if (outcome.failed > 0) {
    streams.err << "moshape study: " << outcome.failed << " of " << outcome.ran
                << " trials failed; see " << directory << "/failures.csv\n";
    return 1;
  }
  if (outcome.cancelled > 0) {
    streams.err << "moshape study: cancelled; " << outcome.cancelled
                << " trials did not finish (those that had started left their checkpoints, "
                   "trials/<id>/seed-<r>.checkpoint); run the same command again to resume\n";
    return cancelled_status;
  }
  return 0;
}

}  // namespace moshape::cli
