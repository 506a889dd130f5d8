// The `moshape` program. It runs `hv` itself (and usage, --version) and hands every other command
// to moshape-commands, the program that has them all (catalogue.hpp says why there are two).
// The hand-over is an exec: the same process id, arguments, streams and environment, so
// signals, mpirun and exit statuses see one program.

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include <moshape/cli/cli.hpp>

#include "commands/catalogue.hpp"

namespace {

namespace fs = std::filesystem;

// moshape-commands, at the same place relative to this program in the build tree and once
// installed (MOSHAPE_COMMANDS_FROM_BINARY: bin/ to libexec/).
fs::path commands_program() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  const fs::path folder = error ? fs::path(".") : self.parent_path();
  return (folder / MOSHAPE_COMMANDS_FROM_BINARY / "moshape-commands").lexically_normal();
}

int hand_over(const std::string& command, char** argv, std::ostream& err) {
  const fs::path program = commands_program();
  execv(program.c_str(), argv);
  err << "moshape " << command << ": cannot start " << program.string() << " ("
      << std::strerror(errno)
      << "); expected moshape-commands there, the program that runs every command but hv, "
         "installed with moshape\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  const std::vector<std::string> args(argv, argv + argc);
  const moshape::cli::Streams streams{std::cin, std::cout, std::cerr, isatty(STDERR_FILENO) == 1};
  return moshape::cli::run_front(
      args, streams, [&](const std::string& name, const std::vector<std::string>& rest) {
        if (name == "hv")
          return moshape::cli::run_guarded(name, moshape::cli::run_hv, rest, streams);
        return hand_over(name, argv, streams.err);
      });
}
