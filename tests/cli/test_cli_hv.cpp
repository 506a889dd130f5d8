#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <moshape/core/version.hpp>

#include "cli/cli_test_support.hpp"

namespace moshape::cli {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using testing::run;

TEST(CliHv, PrintsOneValuePerSetWith17SignificantDigits) {
  const auto result = run({"hv", "-r", "4 4"}, "1 3\n2 2\n3 1\n\n1 1\n# comment\n\n0.5 3.5\n");
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.out, "6\n9\n1.75\n");
}

TEST(CliHv, SeventeenDigitsForInexactValues) {
  const auto result = run({"hv", "-r", "1 1"}, "0.1 0.2\n");
  EXPECT_EQ(result.out, "0.72000000000000008\n");  // 0.9 * 0.8 in doubles
}

TEST(CliHv, MaximiseFlipsPointsAndReference) {
  const auto result = run({"hv", "-r", "0 0", "--maximise"}, "3 1\n1 3\n");
  EXPECT_EQ(result.out, "5\n");
}

TEST(CliHv, MaximiseTakesOneFlagPerObjective) {
  // moocore's test case: maximise [F, T, F] at (2, -2, 2) gives 5.
  const auto result = run({"hv", "-r", "2 -2 2", "--maximise=0,1,0"}, "1 0 1\n0 -1 0\n");
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.out, "5\n");
  EXPECT_EQ(run({"hv", "-r", "2 -2 2", "--maximise=false true false"}, "1 0 1\n0 -1 0\n").out,
            "5\n");
  const auto nothing = run({"hv", "-r", "0 0", "--maximise=1,0"}, "-1 1\n");
  EXPECT_EQ(nothing.err,
            "moshape hv: warning: <stdin> set 1 (line 1): hypervolume 0: no point is strictly "
            "better than the reference point in every objective\n");
  const auto wrong = run({"hv", "-r", "2 -2 2", "--maximise=0,1"}, "1 0 1\n");
  EXPECT_EQ(wrong.status, 1);
  EXPECT_EQ(wrong.out, "");
  EXPECT_EQ(wrong.err,
            "moshape hv: --maximise = '0,1' is invalid; expected no value (every objective "
            "maximised) or one flag per objective (3 here), each 0/1 or true/false, e.g. "
            "--maximise=0,1,0\n");
}

TEST(CliHv, MaximiseAloneDoesNotTakeTheFileAfterIt) {
  const auto dir = std::filesystem::temp_directory_path() / "moshape_cli_hv_maximise";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "rewards.txt") << "3 1\n1 3\n";
  const auto result = run({"hv", "-r", "0 0", "--maximise", (dir / "rewards.txt").string()});
  std::filesystem::remove_all(dir);
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.out, "5\n");
}

TEST(CliHv, NegativeReferenceValuesAreNotTakenForFlags) {
  const auto result = run({"hv", "-r", "-1 -1"}, "-2 -3\n");
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.out, "2\n");
}

TEST(CliHv, ContributionsPrintOneLinePerPoint) {
  const auto result = run({"hv", "-r", "4 4", "--contributions"}, "1 3\n2 2\n3 1\n2 2\n");
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.out, "1\n0\n1\n0\n\n");  // the duplicated point owns nothing
}

TEST(CliHv, TimePrintsWallAndProcessorSecondsToStderr) {
  const auto result = run({"hv", "-r", "2 2", "--time"}, "1 1\n");
  EXPECT_THAT(result.err, MatchesRegex("seconds: [0-9.e-]+\ncpu_seconds: [0-9.e-]+\n"));
}

TEST(CliHv, ReadsFilesInOrder) {
  const auto dir = std::filesystem::temp_directory_path() / "moshape_cli_hv_files";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "a.txt") << "1 1\n";
  std::ofstream(dir / "b.txt") << "0 0\n";
  const auto result = run({"hv", "-r", "2 2", (dir / "a.txt").string(), (dir / "b.txt").string()});
  EXPECT_EQ(result.out, "1\n4\n");
  std::filesystem::remove_all(dir);
}

TEST(CliHv, MissingReferencePointIsAnError) {
  const auto result = run({"hv"}, "1 1\n");
  EXPECT_EQ(result.status, 1);
  EXPECT_THAT(result.err, HasSubstr("moshape hv: missing reference point"));
  EXPECT_EQ(result.out, "");
}

TEST(CliHv, WrongDimensionNamesFileAndLine) {
  const auto result = run({"hv", "-r", "1 1 1"}, "# header\n0.5 0.5\n");
  EXPECT_EQ(result.status, 1);
  EXPECT_THAT(result.err, HasSubstr("<stdin>:2: point has 2 values but the reference point has 3"));
}

TEST(CliHv, InconsistentPointNamesFileAndLine) {
  const auto result = run({"hv", "-r", "1 1"}, "0.5 0.5\n0.1 0.2 0.3\n");
  EXPECT_EQ(result.status, 1);
  EXPECT_THAT(result.err, HasSubstr("<stdin>:2: point has 3 values, expected 2"));
}

TEST(CliHv, NonNumberNamesFileLineAndTokenAndPrintsNothing) {
  const auto result = run({"hv", "-r", "1 1"}, "0.5 0.5\n\n0.1 abc\n");
  EXPECT_EQ(result.status, 1);
  EXPECT_THAT(result.err, HasSubstr("<stdin>:3: 'abc' is not a number"));
  EXPECT_EQ(result.out, "");  // the first set's value is not printed either
}

TEST(CliHv, MissingFileIsAnError) {
  const auto result = run({"hv", "-r", "1 1", "/nonexistent/front.txt"});
  EXPECT_EQ(result.status, 1);
  EXPECT_THAT(result.err, HasSubstr("/nonexistent/front.txt: cannot open file for reading"));
}

TEST(CliHv, BadReferenceAndUnknownOptionAreErrors) {
  EXPECT_EQ(run({"hv", "-r", "1 x"}, "").err,
            "moshape hv: --reference = '1 x' is invalid; expected numbers separated by blanks or "
            "commas ('x' is not a number)\n");
  const auto unknown = run({"hv", "-r", "1", "--maximize-all"}, "");
  EXPECT_EQ(unknown.status, 1);
  EXPECT_THAT(unknown.err, HasSubstr("--maximize-all"));
}

TEST(CliHv, InputWithoutAnySetIsAnErrorNamingIt) {
  for (const char* text : {"", "# only a comment\n", "\n\n  \n", "# a\n\n# b\n"}) {
    const auto result = run({"hv", "-r", "1 1"}, text);
    EXPECT_EQ(result.status, 1);
    EXPECT_EQ(result.err,
              "moshape hv: <stdin>: no point set (the input is empty or holds only blank lines "
              "and comments)\n");
    EXPECT_EQ(result.out, "");
  }
}

TEST(CliHv, ZeroBecauseNothingDominatesTheReferenceIsKeptWithAWarning) {
  const auto maximised = run({"hv", "-r", "1 1", "--maximise"}, "1 1\n0 3\n\n2 2\n");
  EXPECT_EQ(maximised.status, 0);
  EXPECT_EQ(maximised.out, "0\n1\n");
  EXPECT_EQ(maximised.err,
            "moshape hv: warning: <stdin> set 1 (line 1): hypervolume 0: no point is strictly "
            "greater than the reference point in every objective\n");
  const auto minimised = run({"hv", "-r", "1 1"}, "0.5 0.5\n\n# x\n1 0\n");
  EXPECT_EQ(minimised.out, "0.25\n0\n");
  EXPECT_EQ(minimised.err,
            "moshape hv: warning: <stdin> set 2 (line 4): hypervolume 0: no point is strictly "
            "less than the reference point in every objective\n");
}

// Sets are computed as they are read, but nothing is printed until every input has been:
// a warned set before a bad one, or a file before a bad file, prints neither warning nor value.
TEST(CliHv, ABadSetAfterAWarnedOneOrAGoodFilePrintsNothingButTheError) {
  const auto later_bad = run({"hv", "-r", "1 1"}, "2 2\n\n0.5 0.5\n\n0.1 x\n");
  EXPECT_EQ(later_bad.status, 1);
  EXPECT_EQ(later_bad.out, "");
  EXPECT_EQ(later_bad.err, "moshape hv: <stdin>:5: 'x' is not a number\n");
  const auto empty_second = run({"hv", "-r", "1 1", "-", "-"}, "0.5 0.5\n");
  EXPECT_EQ(empty_second.status, 1);
  EXPECT_EQ(empty_second.out, "");
  EXPECT_THAT(empty_second.err, HasSubstr("<stdin>: no point set"));
}

TEST(CliHv, HelpHidesTheInternalInputOption) {
  const auto result = run({"hv", "--help"});
  EXPECT_THAT(result.out, ::testing::Not(HasSubstr("--input")));
  EXPECT_THAT(result.out, HasSubstr("[FILE...]"));
}

TEST(CliHv, HelpDocumentsEveryOption) {
  const auto result = run({"hv", "--help"});
  EXPECT_EQ(result.status, 0);
  for (const char* option :
       {"--reference", "--maximise", "--time", "--contributions", "--algorithm"}) {
    EXPECT_THAT(result.out, HasSubstr(option));
  }
}

TEST(CliHv, AVolumeBeyondDoublesRangeOrAnOutOfRangeReferenceIsRefused) {
  const auto overflow = run({"hv", "-r", "1e308 1e308"}, "0 0\n\n1 1\n");
  EXPECT_EQ(overflow.status, 1);
  EXPECT_EQ(overflow.out, "");  // not even the sets before it
  EXPECT_THAT(overflow.err,
              HasSubstr("<stdin>:1: computing the hypervolume of this set overflows a double"));
  const auto contributions = run({"hv", "-r", "1e308 1e308", "--contributions"}, "0 0\n");
  EXPECT_THAT(contributions.err,
              HasSubstr("computing the contributions of this set overflows a double"));
  const auto huge = run({"hv", "-r", "1e400 1"}, "0 0\n");
  EXPECT_EQ(huge.status, 1);
  EXPECT_THAT(huge.err, HasSubstr("--reference = '1e400 1' is invalid; expected numbers separated "
                                  "by blanks or commas within double's range ('1e400' is out of "
                                  "range)"));
}

TEST(CliHv, ANonFiniteCoordinateIsNamedBeforeAnythingIsPrinted) {
  for (const char* bad : {"nan", "inf", "-inf"}) {
    const auto result =
        run({"hv", "-r", "2 2"}, std::string("0 1\n1 0\n\n0.5 0.5\n\n0 1\n1 ") + bad + "\n");
    EXPECT_EQ(result.status, 1);
    EXPECT_EQ(result.out, "");
    EXPECT_THAT(result.err, HasSubstr(std::string("<stdin>:6: point 2 of the set starting here "
                                                  "has objective 2 = ") +
                                      bad + "; expected finite numbers"));
    EXPECT_THAT(result.err, ::testing::Not(HasSubstr("hypervolume 0")));
  }
  const auto maximised = run({"hv", "-r", "0 0", "--maximise"}, "1 inf\n");
  EXPECT_THAT(maximised.err, HasSubstr("objective 2 = inf"));
}

TEST(Cli, VersionNamesTheVersionAndTheCompiler) {
  for (const char* flag : {"--version", "version"}) {
    const auto result = run({flag});
    EXPECT_EQ(result.status, 0);
    EXPECT_THAT(result.out, ::testing::StartsWith(std::string("moshape ") + MOSHAPE_VERSION_STRING +
                                                  " (plug-in ABI "));
  }
  EXPECT_THAT(run({"--help"}).out, HasSubstr("moshape --version"));
}

TEST(Cli, TopLevelHelpListsCommandsAndUnknownCommandFails) {
  const auto help = run({"--help"});
  EXPECT_EQ(help.status, 0);
  for (const char* command :
       {"hv", "entropy", "generate", "run", "shapers", "algorithms", "problems"}) {
    EXPECT_THAT(help.out, HasSubstr(command));
  }
  const auto unknown = run({"frobnicate"});
  EXPECT_EQ(unknown.status, 1);
  EXPECT_THAT(unknown.err, HasSubstr("unknown command 'frobnicate'"));
}

}  // namespace
}  // namespace moshape::cli

namespace moshape::cli {
namespace {

TEST(CliHvAlgorithm, EveryAlgorithmGivesTheSameValueAndUnknownOnesAreListed) {
  const std::string front = "0.1 0.5 0.7\n0.4 0.2 0.6\n0.8 0.3 0.1\n0.5 0.5 0.5\n";
  // Different summation orders: equal to rounding, not bit for bit.
  const double expected = std::stod(testing::run({"hv", "-r", "1 1 1"}, front).out);
  EXPECT_NEAR(expected, 0.322, 1e-15);
  for (const char* algorithm : {"sweep_3d", "wfg", "qhv", "brute_force"}) {
    const auto result = testing::run({"hv", "-r", "1 1 1", "--algorithm", algorithm}, front);
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_NEAR(std::stod(result.out), expected, 1e-15) << algorithm;
  }
  EXPECT_THAT(
      testing::run({"hv", "-r", "1 1 1", "--algorithm", "hso"}, front).err,
      ::testing::HasSubstr("--algorithm = 'hso' is invalid; expected one of: automatic, sweep_2d, "
                           "sweep_3d, hv4d, wfg, qhv, brute_force"));
}

}  // namespace
}  // namespace moshape::cli
