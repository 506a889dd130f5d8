#include <moshape/cli/cli.hpp>

#include <exception>
#include <functional>
#include <iostream>
#include <map>

#include <moshape/core/errors.hpp>
#include <moshape/core/version.hpp>

namespace moshape::cli {
namespace {

struct Command {
  std::function<int(const std::vector<std::string>&, Streams)> run;
  std::string summary;
};

const std::map<std::string, Command>& commands() {
  static const std::map<std::string, Command> table = {
      {"hv", {run_hv, "exact hypervolume of point sets (moocore/WFG text format)"}},
      {"entropy", {run_entropy, "kNN entropy estimate of sample sets"}},
      {"generate", {run_generate, "write reproducible benchmark point sets"}},
      {"run", {run_run, "one optimisation run (problem x algorithm x shaping x seed)"}},
      {"shapers", {run_shapers, "list the fitness-shaping rules and their parameters"}},
      {"algorithms", {run_algorithms, "list the algorithms and their parameters"}},
      {"problems", {run_problems, "list the problems, their parameters and hooks"}},
      {"render", {run_render, "picture of a rover scenario and a run's trajectories (PNG)"}},
      {"study", {run_study, "a comparative study: configurations x seeds, resumable, MPI"}},
      {"report", {run_report, "tables, tests, effect sizes and figures of a study directory"}},
  };
  return table;
}

std::string compiler_name() {
#if defined(__clang__)
  return "clang " __clang_version__;
#elif defined(__GNUC__)
  return "g++ " __VERSION__;
#else
  return "an unknown compiler";
#endif
}

void print_usage(std::ostream& out) {
  out << "moshape: multi-objective evolutionary search with swappable fitness shaping\n\n"
         "usage: moshape <command> [options] [FILE...]\n"
         "       moshape <command> --help\n"
         "       moshape --version\n\ncommands:\n";
  for (const auto& [name, command] : commands()) {
    out << "  " << name << std::string(12 - name.size(), ' ') << command.summary << '\n';
  }
}

}  // namespace

int run_cli(const std::vector<std::string>& args, Streams streams) {
  if (args.size() < 2 || args[1] == "--help" || args[1] == "-h" || args[1] == "help") {
    print_usage(streams.out);
    return args.size() < 2 ? 1 : 0;
  }
  if (args[1] == "--version" || args[1] == "version") {
    // What a bug report needs: the version, its plug-in ABI tag and the compiler.
    streams.out << "moshape " << version_string << " (plug-in ABI " << MOSHAPE_ABI_VERSION << ", "
                << compiler_name() << ")\n";
    return 0;
  }
  const auto found = commands().find(args[1]);
  if (found == commands().end()) {
    streams.err << "moshape: unknown command '" << args[1] << "'\n";
    print_usage(streams.err);
    return 1;
  }
  try {
    return found->second.run(std::vector<std::string>(args.begin() + 2, args.end()), streams);
  } catch (const std::exception& error) {
    streams.err << "moshape " << args[1] << ": " << error.what() << '\n';
    return 1;
  }
}

}  // namespace moshape::cli
