// Every command names a directory given where a file is expected, and a file given where a
// directory is expected; a dry run refuses what the run would refuse.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/cli_test_support.hpp"

namespace moshape::cli {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::run;

class CliPaths : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("moshape_cli_paths_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "folder");
    std::ofstream(dir_ / "file.txt") << "0 0\n";
    std::ofstream(dir_ / "spec.yaml") << "problems: [{problem: zdt1, variables: 4}]\n"
                                         "budget: {generations: 2}\n"
                                         "settings: {population: 8}\n"
                                         "seeds: [1]\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(CliPaths, ADirectoryWhereAFileIsExpectedIsNamed) {
  const auto hv = run({"hv", "-r", "1 1", path("folder")});
  EXPECT_EQ(hv.status, 1);
  EXPECT_THAT(hv.err,
              HasSubstr(path("folder") + ": is a directory; expected a file of point sets"));
  const auto entropy = run({"entropy", path("folder")});
  EXPECT_THAT(entropy.err, HasSubstr(path("folder") + ": is a directory; expected a file"));
  const auto study = run({"study", path("folder"), "--out", path("out")});
  EXPECT_EQ(study.status, 1);
  EXPECT_THAT(study.err, HasSubstr(path("folder") + ": is a directory; expected a study spec"));
  const auto config = run({"run", "--config", path("folder"), "--out", path("out")});
  EXPECT_THAT(config.err,
              HasSubstr(path("folder") + ": is a directory; expected a run configuration file"));
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(CliPaths, AFileWhereADirectoryIsExpectedIsNamed) {
  const auto study = run({"study", path("spec.yaml"), "--out", path("file.txt")});
  EXPECT_EQ(study.status, 1);
  EXPECT_THAT(study.err, HasSubstr(path("file.txt") +
                                   ": is an existing file, not a directory; expected a study "
                                   "directory"));
  const auto dry = run({"study", path("spec.yaml"), "--out", path("file.txt"), "--dry-run"});
  EXPECT_EQ(dry.status, 1);
  EXPECT_THAT(dry.err, HasSubstr("is an existing file, not a directory"));
  const auto report = run({"report", path("file.txt")});
  EXPECT_EQ(report.status, 1);
  EXPECT_THAT(report.err, HasSubstr(path("file.txt")));
  const auto out = run({"run", "--generations", "1", "--out", path("file.txt")});
  EXPECT_THAT(out.err, HasSubstr("is an existing file; expected a directory"));
  EXPECT_EQ(testing::slurp(dir_ / "file.txt"), "0 0\n");  // left as it was
}

// A dry run of a spec that adds seeds to a study refuses them without --extend, as the run does.
TEST_F(CliPaths, ADryRunRefusesWhatTheRunWouldRefuse) {
  ASSERT_EQ(run({"study", path("spec.yaml"), "--out", path("study")}).status, 0);
  std::ofstream(dir_ / "more.yaml") << "problems: [{problem: zdt1, variables: 4}]\n"
                                       "budget: {generations: 2}\n"
                                       "settings: {population: 8}\n"
                                       "seeds: [1, 2]\n";
  const auto run_refused = run({"study", path("more.yaml"), "--out", path("study")});
  EXPECT_EQ(run_refused.status, 1);
  const auto dry = run({"study", path("more.yaml"), "--out", path("study"), "--dry-run"});
  EXPECT_EQ(dry.status, 1);
  EXPECT_THAT(dry.err, HasSubstr("the spec adds seed 2"));
  const auto extended =
      run({"study", path("more.yaml"), "--out", path("study"), "--dry-run", "--extend"});
  EXPECT_EQ(extended.status, 0) << extended.err;
  EXPECT_THAT(extended.out, HasSubstr("1 done, 1 to run"));
}

}  // namespace
}  // namespace moshape::cli
