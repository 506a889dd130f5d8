// Child processes for the shipped scripts: exit status and signal, captured stderr, stdout to a
// file, a program that cannot be started, and the one-line failure message.
#include <moshape/reports/process.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <moshape/core/errors.hpp>

#include "studies/study_test_support.hpp"

namespace moshape {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using testing_support::slurp;

TEST(Process, KeepsStderrAppendsStdoutToTheFileAndReportsTheExitStatus) {
  const fs::path out = fs::temp_directory_path() / "moshape_process_stdout.txt";
  fs::remove(out);
  {
    std::ofstream earlier(out);
    earlier << "earlier\n";
  }
  const ProcessResult result =
      run_process({"sh", "-c", "echo to-stdout; echo to-stderr >&2; exit 3"}, out);
  EXPECT_TRUE(result.exited);
  EXPECT_EQ(result.code, 3);
  EXPECT_FALSE(result.succeeded());
  EXPECT_EQ(result.errors, "to-stderr\n");
  EXPECT_EQ(slurp(out), "earlier\nto-stdout\n");
  fs::remove(out);
}

TEST(Process, ASuccessAndAKillAreTold) {
  EXPECT_TRUE(run_process({"sh", "-c", "exit 0"}).succeeded());
  const ProcessResult killed = run_process({"sh", "-c", "kill -9 $$"});
  EXPECT_FALSE(killed.exited);
  EXPECT_EQ(killed.code, 9);
  EXPECT_EQ(script_failure("draw.py", killed), "draw.py: killed by signal 9");
}

TEST(Process, AProgramThatCannotStartIsAnErrorNamingIt) {
  try {
    run_process({"/nonexistent/moshape-python", "script.py"});
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_THAT(std::string(error.what()),
                HasSubstr("cannot start /nonexistent/moshape-python: No such file or directory"));
  }
  EXPECT_THROW(run_process({}), InvalidArgument);
}

TEST(Process, AFailureIsTheLastLineTheScriptWroteNamedAfterIt) {
  ProcessResult result;
  result.exited = true;
  result.code = 1;
  result.errors = "Traceback (most recent call last):\n  File \"x\"\nValueError: bad json\n\n";
  EXPECT_EQ(script_failure("draw.py", result), "draw.py: ValueError: bad json");
  result.errors = "draw.py: --out: cannot write here\n";
  EXPECT_EQ(script_failure("draw.py", result), "draw.py: --out: cannot write here");
  result.errors = "";
  EXPECT_EQ(script_failure("draw.py", result), "draw.py: failed with exit status 1");
  EXPECT_EQ(last_line_of("first\nsecond\n \t\n"), "second");
  EXPECT_EQ(last_line_of("\n\n"), "");
}

TEST(Process, TheInterpreterIsTheSystemPythonWhenThereIsOne) {
  EXPECT_EQ(script_interpreter(),
            fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : std::string("python3"));
}

}  // namespace
}  // namespace moshape
