// run_study: prepare (or check) the study directory, run the trials not yet finished, rebuild
// summary.csv, record failures.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <mutex>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>
#include <moshape/studies/output_files.hpp>
#include <moshape/studies/single_run.hpp>
#include <moshape/studies/study.hpp>

#include "study_detail.hpp"
#include "yaml_settings.hpp"

namespace moshape {
namespace {

namespace fs = std::filesystem;

// An exclusive lock on DIR/.lock for as long as the study runs, so two invocations never work
// on one directory (stale staging directories can then be removed safely).
class DirectoryLock {
 public:
  explicit DirectoryLock(const fs::path& directory) {
    const fs::path path = directory / ".lock";
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw Error(path.string() + ": cannot open the study's lock file");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw Error("study directory '" + directory.string() +
                  "' is in use by another moshape study; wait for it to finish");
    }
  }
  ~DirectoryLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

std::string labels(const StudyConfiguration& c) {
  return c.problem + " / " + c.variant;
}

// What differs between two configurations' settings, as "key: old -> new".
std::string differences(const StudyConfiguration& before, const StudyConfiguration& now) {
  std::vector<std::string> changes;
  for (const RunField& field : run_fields()) {
    if (!field.identity) continue;
    const std::vector<std::string> a = field.get(before.settings);
    const std::vector<std::string> b = field.get(now.settings);
    if (field.key == "scenario") {
      const auto digest = [](const std::string& path) {
        return path.empty() ? std::string() : file_digest(path);
      };
      if (digest(before.settings.scenario) != digest(now.settings.scenario)) {
        changes.push_back("scenario: the file's content");
      }
      continue;
    }
    if (a != b) changes.push_back(field.key + ": '" + join(a) + "' -> '" + join(b) + "'");
  }
  return changes.empty() ? "its identity" : join(changes, "; ");
}

// Refuses a spec that changed configurations or seeds an existing study has; returns what it
// adds (empty when nothing).
std::string check_against(const Study& before, const Study& now, bool extend) {
  std::set<std::string> now_ids;
  for (const StudyConfiguration& c : now.configurations)
    now_ids.insert(c.id);
  for (const StudyConfiguration& old : before.configurations) {
    if (now_ids.count(old.id)) continue;
    for (const StudyConfiguration& c : now.configurations) {
      if (c.problem == old.problem && c.variant == old.variant) {
        throw InvalidArgument("the spec changes configuration " + labels(old) + " (" + old.id +
                              " -> " + c.id + "): " + differences(old, c) +
                              "; a study's configurations cannot change (use a new directory)");
      }
    }
    throw InvalidArgument("the spec no longer has configuration " + labels(old) + " (" + old.id +
                          "); a study can only grow (use a new directory for a smaller one)");
  }
  for (std::uint64_t seed : before.seeds) {
    if (std::find(now.seeds.begin(), now.seeds.end(), seed) == now.seeds.end()) {
      throw InvalidArgument("the spec no longer has seed " + std::to_string(seed) +
                            "; a study can only grow (use a new directory for fewer seeds)");
    }
  }
  if (before.log_every != now.log_every) {
    throw InvalidArgument("the spec changes log_every from " + std::to_string(before.log_every) +
                          " to " + std::to_string(now.log_every) +
                          "; the finished trials' logs would differ (use a new directory)");
  }
  std::vector<std::string> added;
  std::set<std::string> before_ids;
  for (const StudyConfiguration& c : before.configurations)
    before_ids.insert(c.id);
  for (const StudyConfiguration& c : now.configurations) {
    if (!before_ids.count(c.id)) added.push_back("configuration " + labels(c));
  }
  for (std::uint64_t seed : now.seeds) {
    if (std::find(before.seeds.begin(), before.seeds.end(), seed) == before.seeds.end())
      added.push_back("seed " + std::to_string(seed));
  }
  if (!added.empty() && !extend) {
    throw InvalidArgument("the spec adds " + join(added) +
                          " to the existing study; rerun with --extend to add them");
  }
  return join(added);
}

// Copies every scenario into DIR/scenarios/; returns original path -> path relative to DIR.
std::map<std::string, std::string> copy_scenarios(const Study& study, const fs::path& directory) {
  std::map<std::string, std::string> copies;
  for (const StudyConfiguration& c : study.configurations) {
    const std::string& scenario = c.settings.scenario;
    if (scenario.empty() || copies.count(scenario)) continue;
    const std::string content = detail::read_text_file(scenario);
    const std::string digest = detail::text_digest(content);
    const std::string name =
        "scenarios/" + fs::path(scenario).stem().string() + "-" + digest.substr(0, 8) + ".yaml";
    const fs::path target = directory / name;
    if (!fs::exists(target)) {
      fs::create_directories(target.parent_path());
      const fs::path temporary = target.string() + ".tmp-" + std::to_string(::getpid());
      write_whole_file(temporary, content);
      fs::rename(temporary, target);
    }
    copies[scenario] = name;
  }
  return copies;
}

void replace_file(const fs::path& path, const std::string& content) {
  const fs::path temporary = path.string() + ".tmp-" + std::to_string(::getpid());
  std::error_code ignored;
  fs::remove(temporary, ignored);
  write_whole_file(temporary, content);
  fs::rename(temporary, path);
}

// Staging directories that a killed invocation left (the lock says no one else is writing).
void remove_stale_staging(const fs::path& trials) {
  std::error_code error;
  if (!fs::is_directory(trials, error)) return;
  for (const auto& config : fs::directory_iterator(trials)) {
    if (!config.is_directory()) continue;
    for (const auto& entry : fs::directory_iterator(config.path())) {
      const std::string name = entry.path().filename().string();
      if (name.rfind(".seed-", 0) == 0 && name.find(".partial-") != std::string::npos) {
        fs::remove_all(entry.path(), error);
      }
    }
  }
}

struct Trial {
  std::size_t configuration;
  std::uint64_t seed;
};

std::string duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<long long>(std::llround(seconds));
  std::ostringstream out;
  if (s >= 3600) out << s / 3600 << "h";
  if (s >= 60) out << std::setw(s >= 3600 ? 2 : 1) << std::setfill('0') << (s / 60) % 60 << "m";
  out << std::setw(s >= 60 ? 2 : 1) << std::setfill('0') << s % 60 << "s";
  return out.str();
}

// The progress line: done / total, running, failed, elapsed, ETA.
class Progress {
 public:
  Progress(std::ostream* out, bool interactive, std::size_t total, std::size_t finished_before)
      : out_(out),
        interactive_(interactive),
        total_(total),
        done_(finished_before),
        before_(finished_before),
        start_(std::chrono::steady_clock::now()) {}

  void started() { ++running_; }
  void finished(bool failed) {
    if (running_ > 0) --running_;
    ++done_;
    if (failed) ++failed_;
  }
  void tick(bool final = false) {
    if (out_ == nullptr) return;
    const auto now = std::chrono::steady_clock::now();
    if (!final && !interactive_ && now - last_ < std::chrono::seconds(5)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const std::size_t ran = done_ - before_;
    const double eta =
        ran == 0 ? NAN : elapsed / static_cast<double>(ran) * static_cast<double>(total_ - done_);
    std::ostringstream line;
    line << "trials " << done_ << "/" << total_ << "  running " << running_ << "  failed "
         << failed_ << "  elapsed " << duration(elapsed) << "  eta "
         << (done_ == total_ ? "0s" : duration(eta));
    if (interactive_) {
      *out_ << '\r' << line.str() << "   " << (final ? "\n" : "") << std::flush;
    } else {
      *out_ << line.str() << '\n' << std::flush;
    }
  }
  std::size_t failed() const { return failed_; }

 private:
  std::ostream* out_;
  bool interactive_;
  std::size_t total_;
  std::size_t done_;
  std::size_t before_;
  std::size_t running_ = 0;
  std::size_t failed_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_{};
};

void write_failures(const fs::path& directory, const Study& study, const std::vector<Trial>& todo,
                    const std::map<std::size_t, std::string>& failures) {
  const fs::path path = directory / "failures.csv";
  std::error_code ignored;
  if (failures.empty()) {
    fs::remove(path, ignored);
    return;
  }
  std::string text = "config,problem,variant,seed,message\n";
  for (const auto& [index, message] : failures) {
    const StudyConfiguration& c = study.configurations[todo[index].configuration];
    text += c.id + ',' + csv_field(c.problem) + ',' + csv_field(c.variant) + ',' +
            std::to_string(todo[index].seed) + ',' + csv_field(message) + '\n';
  }
  replace_file(path, text);
}

void print_dry_run(std::ostream& out, const Study& study, const std::vector<Trial>& todo,
                   const std::vector<TrialSummary>& done, std::size_t jobs) {
  std::map<std::string, std::pair<double, std::size_t>> seconds;  // per configuration
  double all = 0.0;
  for (const TrialSummary& t : done) {
    seconds[t.config].first += t.seconds;
    seconds[t.config].second += 1;
    all += t.seconds;
  }
  const double mean_all = done.empty() ? NAN : all / static_cast<double>(done.size());
  std::set<std::pair<std::string, std::uint64_t>> finished;
  for (const TrialSummary& t : done)
    finished.insert({t.config, t.seed});
  out << "study '" << study.name << "': " << study.configurations.size() << " configurations x "
      << study.seeds.size() << " seeds\n";
  double estimate = 0.0;
  for (const StudyConfiguration& c : study.configurations) {
    for (std::uint64_t seed : study.seeds) {
      const bool is_done = finished.count({c.id, seed}) > 0;
      out << (is_done ? "done    " : "to run  ") << trial_path(c.id, seed) << "  " << labels(c)
          << '\n';
    }
  }
  for (const Trial& t : todo) {
    const auto found = seconds.find(study.configurations[t.configuration].id);
    estimate += found != seconds.end()
                    ? found->second.first / static_cast<double>(found->second.second)
                    : mean_all;
  }
  out << done.size() << " done, " << todo.size() << " to run; estimated time "
      << (todo.empty()   ? "0s"
          : done.empty() ? std::string("unknown (no finished trial yet)")
                         : duration(estimate / static_cast<double>(jobs)))
      << " with " << jobs << " job" << (jobs == 1 ? "" : "s") << '\n';
}

}  // namespace

StudyOutcome run_study(const std::string& spec, const std::string& directory,
                       const StudyOptions& options, std::ostream& out) {
  const detail::MpiWorld& world = detail::mpi_world();
  const bool root = world.rank == 0;
  ShaperRegistry registry = builtin_shaper_registry();
  // Every rank reads the spec (so every rank has the same trial list); rank 0 alone checks the
  // directory and tells the others whether to go on.
  std::string problem;
  Study study;
  try {
    study = read_study_spec(spec, registry);
  } catch (const Error& error) {
    problem = error.what();
  }
  const fs::path dir(directory);
  std::optional<DirectoryLock> lock;
  std::vector<Trial> todo;
  std::vector<TrialSummary> done;
  std::size_t jobs = options.jobs != 0 ? options.jobs
                     : world.size > 1  ? 1
                                       : std::max(1u, std::thread::hardware_concurrency());
  if (root && problem.empty()) {
    try {
      const bool exists = fs::exists(dir / "study.yaml");
      if (exists) check_against(read_study(directory), study, options.extend);
      if (!options.dry_run) {
        fs::create_directories(dir);
        lock.emplace(dir);
        const std::map<std::string, std::string> copies = copy_scenarios(study, dir);
        const fs::path temporary = dir / ("study.yaml.tmp-" + std::to_string(::getpid()));
        detail::write_study_yaml(temporary, study, copies);
        fs::rename(temporary, dir / "study.yaml");
        remove_stale_staging(dir / "trials");
      }
    } catch (const std::exception& error) {
      problem = error.what();
    }
  }
  problem = detail::broadcast_text(problem);
  if (!problem.empty()) throw InvalidArgument(problem);

  // The trials not finished yet, seed by seed, so a partial study has every variant for its
  // first seeds (paired comparisons need them).
  std::size_t finished_before = 0;
  for (std::uint64_t seed : study.seeds) {
    for (std::size_t c = 0; c < study.configurations.size(); ++c) {
      if (fs::exists(dir / trial_path(study.configurations[c].id, seed))) {
        ++finished_before;
      } else {
        todo.push_back({c, seed});
      }
    }
  }
  StudyOutcome outcome;
  outcome.rank = world.rank;
  outcome.trials = study.configurations.size() * study.seeds.size();
  outcome.finished = finished_before;
  if (options.dry_run) {
    if (root) {
      if (fs::exists(dir / "study.yaml")) done = read_trial_summaries(directory, study);
      print_dry_run(out, study, todo, done, jobs);
    }
    return outcome;
  }

  // Each configuration is resolved once; a trial is it with its seed.
  std::vector<ResolvedRun> resolved;
  for (const StudyConfiguration& c : study.configurations) {
    RunConfig config = c.settings;
    config.seed = study.seeds.front();
    resolved.push_back(resolve_run(config, registry));
  }
  const auto run_trial = [&](std::size_t index) -> std::string {
    const Trial& trial = todo[index];
    const StudyConfiguration& c = study.configurations[trial.configuration];
    const ResolvedRun run = with_seed(resolved[trial.configuration], trial.seed);
    run_into_directory(run, (dir / trial_path(c.id, trial.seed)).string(), {}, study.log_every);
    return "";
  };
  Progress progress(root ? options.progress : nullptr, options.interactive, outcome.trials,
                    finished_before);
  std::map<std::size_t, std::string> failures;
  std::size_t ran = 0;
  detail::TrialEvents events;
  events.started = [&](std::size_t) { progress.started(); };
  events.finished = [&](std::size_t index, const std::string& failure) {
    progress.finished(!failure.empty());
    ++ran;
    if (!failure.empty()) {
      if (options.progress != nullptr) {
        const Trial& trial = todo[index];
        *options.progress << (options.interactive ? "\n" : "") << "trial "
                          << trial_path(study.configurations[trial.configuration].id, trial.seed)
                          << " (" << labels(study.configurations[trial.configuration])
                          << ") failed: " << failure << '\n';
      }
      failures[index] = failure;
      write_failures(dir, study, todo, failures);
    }
  };
  events.tick = [&] { progress.tick(); };
  progress.tick();
  detail::dispatch_trials(todo.size(), jobs, run_trial, events);
  outcome.failed = detail::sum_over_ranks(root ? failures.size() : 0);
  outcome.ran = detail::sum_over_ranks(root ? ran : 0);
  if (root) {
    progress.tick(true);
    write_failures(dir, study, todo, failures);
    outcome.summary = rebuild_summary(directory, study);
  }
  return outcome;
}

}  // namespace moshape
