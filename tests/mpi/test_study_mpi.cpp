// A study spread over 2 MPI ranks (OpenMPI on loopback) gives exactly the files of one job, and
// a rank killed mid-study ends the study (mpirun names it) instead of hanging rank 0.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "studies/study_test_support.hpp"

namespace moshape {
namespace {

namespace fs = std::filesystem;

int run(const std::string& command) {
  return std::system(command.c_str());
}

TEST(StudyMpi, TwoRanksGiveTheFilesOfOneJob) {
  // OpenMPI refuses root without these; --oversubscribe lets 2 ranks share fewer cores.
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  const fs::path root = fs::temp_directory_path() / "moshape_study_mpi";
  fs::remove_all(root);
  fs::create_directories(root);
  std::ofstream(root / "spec.yaml") << "problems: [{problem: zdt1, variables: 6}]\n"
                                       "shaping: [none, 'novelty-bonus:k=[3,5]']\n"
                                       "settings: {population: 8}\n"
                                       "budget: {generations: 30}\n"
                                       "seeds: 1..4\n";
  const std::string spec = (root / "spec.yaml").string();
  ASSERT_EQ(run(std::string(MOSHAPE_CLI) + " study " + spec + " --out " + (root / "one").string() +
                " --jobs 1 > /dev/null"),
            0);
  ASSERT_EQ(run(std::string(MOSHAPE_MPIEXEC) + " -np 2 --oversubscribe " + MOSHAPE_CLI + " study " +
                spec + " --out " + (root / "ranks").string() + " > /dev/null"),
            0);
  EXPECT_EQ(testing_support::contents(root / "one"), testing_support::contents(root / "ranks"));
  fs::remove_all(root);
}

TEST(StudyMpi, AKilledRankEndsTheStudyAndTheSameCommandResumesIt) {
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  const fs::path root = fs::temp_directory_path() / "moshape_study_mpi_killed";
  fs::remove_all(root);
  fs::create_directories(root);
  std::ofstream(root / "spec.yaml") << "problems:\n"
                                       "  - name: wall\n"
                                       "    scenario: " MOSHAPE_ROVER_SCENARIOS
                                       "/exp1-wall.yaml\n"
                                       "    reference_point: [-1, -1]\n"
                                       "shaping: [none]\n"
                                       "budget: {generations: 40000}\n"
                                       "seeds: 1..2\n"
                                       "checkpoint_every: 500\n";
  const std::string study = std::string(MOSHAPE_CLI) + " study " + (root / "spec.yaml").string() +
                            " --out " + (root / "dir").string();
  // Rank 1 is killed 3 s in; mpirun must end the job (a hang would meet the 60 s timeout).
  const std::string killed =
      "sh -c '" + std::string(MOSHAPE_MPIEXEC) + " -np 2 --oversubscribe " + study + " > " +
      (root / "log").string() + " 2>&1 & m=$!; sleep 3; kill -9 $(pgrep -P $m | tail -n 1); " +
      "timeout 60 sh -c \"while kill -0 $m 2>/dev/null; do sleep 0.2; done\" || exit 124; " +
      "wait $m; exit $?'";
  const int status = run(killed);
  ASSERT_NE(WEXITSTATUS(status), 124) << "the study hung after its rank 1 was killed";
  EXPECT_NE(WEXITSTATUS(status), 0);
  std::ifstream log(root / "log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("rank 1"), std::string::npos) << text;
  // The same study, now on one process, resumes from the trials' checkpoints and finishes.
  ASSERT_EQ(run(study + " --jobs 2 > /dev/null 2>&1"), 0);
  std::ifstream summary(root / "dir" / "summary.csv");
  std::string line;
  int rows = -1;
  while (std::getline(summary, line))
    ++rows;
  EXPECT_EQ(rows, 2);
  fs::remove_all(root);
}

}  // namespace
}  // namespace moshape
