#include "catalogue.hpp"

#include <exception>
#include <ostream>

#include <moshape/core/version.hpp>

namespace moshape::cli {
namespace {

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
  for (const auto& [name, summary] : command_summaries()) {
    out << "  " << name << std::string(12 - name.size(), ' ') << summary << '\n';
  }
}

}  // namespace

const std::map<std::string, std::string>& command_summaries() {
  static const std::map<std::string, std::string> table = {
      {"hv", "exact hypervolume of point sets (moocore/WFG text format)"},
      {"entropy", "kNN entropy estimate of sample sets"},
      {"generate", "write reproducible benchmark point sets"},
      {"run", "one optimisation run (problem x algorithm x shaping x seed)"},
      {"shapers", "list the fitness-shaping rules and their parameters"},
      {"algorithms", "list the algorithms and their parameters"},
      {"problems", "list the problems, their parameters and hooks"},
      {"render", "picture of a rover scenario and a run's trajectories (PNG)"},
      {"study", "a comparative study: configurations x seeds, resumable, MPI"},
      {"report", "tables, tests, effect sizes and figures of a study directory"},
  };
  return table;
}

int run_front(
    const std::vector<std::string>& args, Streams streams,
    const std::function<int(const std::string& name, const std::vector<std::string>& rest)>& run) {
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
  if (command_summaries().count(args[1]) == 0) {
    streams.err << "moshape: unknown command '" << args[1] << "'\n";
    print_usage(streams.err);
    return 1;
  }
  return run(args[1], std::vector<std::string>(args.begin() + 2, args.end()));
}

int run_guarded(const std::string& name, CommandFunction command,
                const std::vector<std::string>& rest, Streams streams) {
  try {
    return command(rest, streams);
  } catch (const std::exception& error) {
    streams.err << "moshape " << name << ": " << error.what() << '\n';
    return 1;
  }
}

}  // namespace moshape::cli
