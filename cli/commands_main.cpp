// moshape-commands: every command in-process, as `moshape` hands them over (main.cpp).

#include <unistd.h>

#include <iostream>
#include <string>
#include <vector>

#include <moshape/cli/cli.hpp>

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  const std::vector<std::string> args(argv, argv + argc);
  return moshape::cli::run_cli(args, {std::cin, std::cout, std::cerr, isatty(STDERR_FILENO) == 1});
}
