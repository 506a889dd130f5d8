// A study spread over 2 MPI ranks (OpenMPI on loopback) gives exactly the files of one job.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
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

}  // namespace
}  // namespace moshape
