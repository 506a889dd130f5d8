#pragma once
// Runs the moshape command line in-process and captures what it prints; reads the files it
// wrote.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <moshape/cli/cli.hpp>

namespace moshape::cli::testing {

struct CliResult {
  int status = 0;
  std::string out;
  std::string err;
};

inline CliResult run(std::vector<std::string> args, const std::string& stdin_text = "") {
  args.insert(args.begin(), "moshape");
  std::istringstream in(stdin_text);
  std::ostringstream out;
  std::ostringstream err;
  CliResult result;
  result.status = run_cli(args, {in, out, err});
  result.out = out.str();
  result.err = err.str();
  return result;
}

// The whole of a file ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace moshape::cli::testing
