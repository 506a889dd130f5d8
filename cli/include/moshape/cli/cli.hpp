#pragma once
// The moshape command line, callable in-process: run_cli parses arguments, runs the command
// and returns the process exit status; all output goes to the given streams.

#include <iosfwd>
#include <string>
#include <vector>

namespace moshape::cli {

struct Streams {
  std::istream& in;
  std::ostream& out;
  std::ostream& err;
  bool interactive = false;  // stderr is a terminal: commands may show progress there
};

// args[0] is the program name. Returns 0 on success, 1 on a usage or input error.
int run_cli(const std::vector<std::string>& args, Streams streams);

// One command per function; args excludes the program and command names.
int run_hv(const std::vector<std::string>& args, Streams streams);
int run_entropy(const std::vector<std::string>& args, Streams streams);
int run_generate(const std::vector<std::string>& args, Streams streams);
int run_run(const std::vector<std::string>& args, Streams streams);
int run_shapers(const std::vector<std::string>& args, Streams streams);
int run_algorithms(const std::vector<std::string>& args, Streams streams);
int run_problems(const std::vector<std::string>& args, Streams streams);
int run_render(const std::vector<std::string>& args, Streams streams);
int run_study(const std::vector<std::string>& args, Streams streams);
int run_report(const std::vector<std::string>& args, Streams streams);

}  // namespace moshape::cli
