// Fault injection: the disk fills up while a run writes its files. A child process lowers
// RLIMIT_FSIZE (and ignores SIGXFSZ, so a write past it fails with EFBIG instead of killing the
// process), then runs into a directory. The run must fail naming the file, leave no run
// directory (nor a staging one), and an earlier run beside it must be untouched.
#include <moshape/runs/single_run.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <moshape/core/errors.hpp>

namespace moshape {
namespace {

namespace fs = std::filesystem;

std::map<std::string, std::string> files_of(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    files[fs::relative(entry.path(), dir).string()] = text.str();
  }
  return files;
}

// Runs `body` in a child whose files may not grow past `limit` bytes; returns what it printed
// to the pipe (its error message) and its exit status.
template <class Body>
std::pair<std::string, int> with_file_size_limit(rlim_t limit, Body body) {
  int channel[2];
  if (pipe(channel) != 0) return {"pipe failed", -1};
  const pid_t child = fork();
  if (child == 0) {
    ::close(channel[0]);
    signal(SIGXFSZ, SIG_IGN);
    const rlimit small{limit, limit};
    setrlimit(RLIMIT_FSIZE, &small);
    std::string message;
    int status = 0;
    try {
      body();
    } catch (const std::exception& error) {
      message = error.what();
      status = 1;
    }
    if (!message.empty() && ::write(channel[1], message.data(), message.size()) < 0) status = 2;
    _exit(status);
  }
  ::close(channel[1]);
  std::string message;
  char buffer[512];
  for (ssize_t n; (n = ::read(channel[0], buffer, sizeof buffer)) > 0;)
    message.append(buffer, static_cast<std::size_t>(n));
  ::close(channel[0]);
  int status = 0;
  waitpid(child, &status, 0);
  return {message, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

TEST(DiskFull, ARunThatCannotWriteFailsNamingTheFileAndLeavesNothing) {
  const fs::path parent = fs::temp_directory_path() / "moshape_disk_full";
  fs::remove_all(parent);
  fs::create_directories(parent);
  RunConfig config;
  config.problem = "zdt1";
  config.population = 40;
  config.generations = 20;
  ShaperRegistry registry = builtin_shaper_registry();
  const ResolvedRun run = resolve_run(config, registry);
  run_into_directory(run, (parent / "earlier").string());
  const auto before = files_of(parent);

  // 4 KiB: generations.csv fits, genomes.csv (40 members x 30 variables) does not.
  const auto [message, status] =
      with_file_size_limit(4096, [&] { run_into_directory(run, (parent / "full").string()); });
  EXPECT_EQ(status, 1);
  EXPECT_THAT(message, ::testing::MatchesRegex(".*genomes\\.csv: write failed: File too large"));
  EXPECT_FALSE(fs::exists(parent / "full"));
  EXPECT_EQ(files_of(parent), before);  // no staging directory, the earlier run intact
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(parent))
    ++entries;
  EXPECT_EQ(entries, 1u);
  fs::remove_all(parent);
}

}  // namespace
}  // namespace moshape
