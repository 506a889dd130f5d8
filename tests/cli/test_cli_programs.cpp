// The two programs themselves (cli/main.cpp, cli/commands_main.cpp): `moshape` runs hv, usage
// and --version in-process and hands every other command to moshape-commands, whose output,
// errors and exit status then are the command's.

#include <sys/wait.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli/cli_test_support.hpp"

namespace moshape::cli::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class CliPrograms : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() / ("moshape_programs_" + std::string(test->name()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  // `program arguments`, its stdout, stderr and exit status (through the shell).
  CliResult launch(const std::string& program, const std::string& arguments) const {
    const fs::path out = folder_ / "out.txt";
    const fs::path err = folder_ / "err.txt";
    const std::string command =
        "'" + program + "' " + arguments + " >'" + out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }

  fs::path folder_;
};

TEST_F(CliPrograms, HvVersionAndUsageAreTheCommandLinesOwn) {
  const fs::path sets = folder_ / "sets.txt";
  std::ofstream(sets) << "0.2 0.7\n0.5 0.4\n\n0.1 0.1\n";
  const CliResult hv = launch(MOSHAPE_PROGRAM, "hv -r '1 1' '" + sets.string() + "'");
  EXPECT_EQ(hv.status, 0) << hv.err;
  EXPECT_EQ(hv.out, run({"hv", "-r", "1 1", sets.string()}).out);
  EXPECT_EQ(launch(MOSHAPE_PROGRAM, "--version").out, run({"--version"}).out);
  EXPECT_EQ(launch(MOSHAPE_PROGRAM, "--help").out, run({"--help"}).out);
  const CliResult unknown = launch(MOSHAPE_PROGRAM, "nonsense");
  EXPECT_EQ(unknown.status, 1);
  EXPECT_EQ(unknown.err, run({"nonsense"}).err);
}

TEST_F(CliPrograms, OtherCommandsRunInMoshapeCommandsWithTheirOutputAndStatus) {
  const CliResult help = launch(MOSHAPE_PROGRAM, "run --help");
  EXPECT_EQ(help.status, 0) << help.err;
  EXPECT_EQ(help.out, run({"run", "--help"}).out);
  const CliResult generated = launch(MOSHAPE_PROGRAM, "generate -n 3 -m 2 --seed 4");
  EXPECT_EQ(generated.out, run({"generate", "-n", "3", "-m", "2", "--seed", "4"}).out);
  const CliResult bad = launch(MOSHAPE_PROGRAM, "study --jobs 0 spec.yaml");
  EXPECT_EQ(bad.status, 1);
  EXPECT_EQ(bad.err, run({"study", "--jobs", "0", "spec.yaml"}).err);
  EXPECT_THAT(bad.err, HasSubstr("moshape study: "));
}

// Copied where no moshape-commands sits beside it, `moshape` still computes hypervolumes, and
// says what is missing, and where, for any other command.
TEST_F(CliPrograms, WithoutMoshapeCommandsHvRunsAndOtherCommandsNameTheMissingProgram) {
  const fs::path alone = folder_ / "bin" / "moshape";
  fs::create_directories(alone.parent_path());
  fs::copy_file(MOSHAPE_PROGRAM, alone);
  const fs::path sets = folder_ / "sets.txt";
  std::ofstream(sets) << "0.5 0.5\n";
  const CliResult hv = launch(alone.string(), "hv -r '1 1' '" + sets.string() + "'");
  EXPECT_EQ(hv.status, 0) << hv.err;
  EXPECT_EQ(hv.out, "0.25\n");
  const CliResult handed = launch(alone.string(), "run --help");
  EXPECT_EQ(handed.status, 1);
  const std::string expected_path = (folder_ / "libexec" / "moshape-commands").string();
  EXPECT_THAT(handed.err, HasSubstr("moshape run: cannot start " + expected_path));
  EXPECT_THAT(handed.err, HasSubstr("expected moshape-commands there"));
}

}  // namespace
}  // namespace moshape::cli::testing
