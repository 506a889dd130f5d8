// run_study: prepare (or check) the study directory, run the trials not yet finished, rebuild
// summary.csv, record failures.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <map>
#include <memory>
#include <mutex>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>

#include <moshape/core/errors.hpp>
#include <moshape/core/paths.hpp>
#include <moshape/core/text.hpp>
#include <moshape/core/version.hpp>
#include <moshape/runs/output_files.hpp>
#include <moshape/runs/single_run.hpp>
#include <moshape/studies/study.hpp>

#include <moshape/runs/yaml_settings.hpp>
#include "study_detail.hpp"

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
    if (fd_ < 0) {
      throw Error(path.string() + ": cannot open the study's lock file: " + std::strerror(errno));
    }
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

// Copies every scenario (the text the configurations were resolved from) into DIR/scenarios/
// as <stem>-<digest>.yaml; returns original path -> path relative to DIR. A copy of a copy keeps
// its name, so rerunning DIR/study.yaml into DIR adds nothing.
std::map<std::string, std::string> copy_scenarios(const Study& study,
                                                  const std::vector<ResolvedRun>& resolved,
                                                  const fs::path& directory) {
  std::map<std::string, std::string> copies;
  for (std::size_t i = 0; i < study.configurations.size(); ++i) {
    const std::string& scenario = study.configurations[i].settings.scenario;
    if (scenario.empty() || copies.count(scenario)) continue;
    const std::string tag = "-" + resolved[i].scenario_digest.substr(0, 8);
    std::string stem = fs::path(scenario).stem().string();
    if (stem.size() > tag.size() && stem.compare(stem.size() - tag.size(), tag.size(), tag) == 0) {
      stem.resize(stem.size() - tag.size());
    }
    const std::string name = "scenarios/" + stem + tag + ".yaml";
    if (!fs::exists(directory / name)) {
      fs::create_directories(directory / "scenarios");
      replace_whole_file(directory / name, resolved[i].scenario_text);
    }
    copies[scenario] = name;
  }
  return copies;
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
  replace_whole_file(path, text);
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

namespace {

// A study read and checked: its configurations resolved once (every rank builds the same).
struct PreparedStudy {
  Study study;
  std::vector<ResolvedRun> resolved;
};

// A trial directory appears only when complete (StagedDirectory), so one without its files was
// made by something else (an empty directory, a copy cut short): counting it as done would end
// in a summary that cannot be rebuilt, so it is refused by name before any trial runs.
void refuse_unfinished_trial_directories(const Study& study, const fs::path& dir) {
  for (const StudyConfiguration& c : study.configurations) {
    for (const std::uint64_t seed : study.seeds) {
      const fs::path trial = dir / trial_path(c.id, seed);
      std::error_code error;
      if (!fs::exists(trial, error)) continue;
      std::vector<std::string> missing;
      for (const char* file : {"run.yaml", "generations.csv", "front.csv"}) {
        if (!fs::is_regular_file(trial / file, error)) missing.push_back(file);
      }
      if (!fs::is_directory(trial, error) || !missing.empty()) {
        throw InvalidArgument(
            trial.string() + " is not a finished trial (" +
            (fs::is_directory(trial, error) ? "no " + join(missing, ", no ") : "not a directory") +
            "); trial directories appear only when complete, so this one was made by something "
            "else: remove it and rerun, and the trial runs again");
      }
    }
  }
}

// A directory with trials but no study.yaml had it deleted: nothing says with which settings
// (log_every, say) its trials ran, so they cannot be checked against the spec, nor reused.
void refuse_trials_without_study_yaml(const fs::path& dir) {
  const fs::path trials = dir / "trials";
  std::error_code error;
  if (fs::exists(dir / "study.yaml") || !fs::is_directory(trials, error) ||
      fs::is_empty(trials, error)) {
    return;
  }
  throw InvalidArgument(dir.string() + " holds trials but no study.yaml (deleted?): their " +
                        "settings cannot be checked against the spec; restore study.yaml or use " +
                        "a new directory");
}

// Trials of two moshape versions in one study may not be comparable (a rule fixed in between):
// refused unless the caller allows it, and then said.
void check_version(const Study& before, const StudyOptions& options) {
  if (before.moshape_version == version_string) return;
  if (!options.allow_version_change) {
    throw InvalidArgument("the study's trials so far were run by moshape " +
                          before.moshape_version + ", this is moshape " + version_string +
                          "; results of the two may differ (summary.csv records each trial's "
                          "version): rerun into a new directory, or continue with "
                          "--allow-version-change");
  }
  if (options.progress != nullptr) {
    *options.progress << "moshape study: warning: the study's trials so far were run by moshape "
                      << before.moshape_version << ", this is " << version_string
                      << "; continuing as --allow-version-change asks (summary.csv records each "
                         "trial's version)\n";
  }
}

// Rank 0's work before any trial: under the lock, check DIR against its study.yaml, copy the
// scenarios, write study.yaml and remove what a killed invocation left. Returns the lock.
std::unique_ptr<DirectoryLock> prepare_directory(const PreparedStudy& prepared, const fs::path& dir,
                                                 const StudyOptions& options) {
  refuse_file(dir.string(), "a study directory (one that does not exist yet, or a study's)");
  fs::create_directories(dir);
  auto lock = std::make_unique<DirectoryLock>(dir);
  refuse_trials_without_study_yaml(dir);
  if (fs::exists(dir / "study.yaml")) {
    const Study before = read_study(dir.string());
    check_against(before, prepared.study, options.extend);
    check_version(before, options);
  }
  refuse_unfinished_trial_directories(prepared.study, dir);
  const std::map<std::string, std::string> copies =
      copy_scenarios(prepared.study, prepared.resolved, dir);
  std::ostringstream yaml;
  detail::write_study_yaml(yaml, prepared.study, copies);
  replace_whole_file(dir / "study.yaml", yaml.str());
  remove_stale_temporaries(dir);
  remove_stale_temporaries(dir / "scenarios");
  remove_stale_staging(dir / "trials");
  return lock;
}

// The trials not finished yet, seed by seed (a partial study then has every variant for its
// first seeds, as paired comparisons need), each encoded as seed index x configurations +
// configuration index.
std::vector<std::uint64_t> unfinished_trials(const Study& study, const fs::path& dir) {
  std::vector<std::uint64_t> todo;
  for (std::size_t s = 0; s < study.seeds.size(); ++s) {
    for (std::size_t c = 0; c < study.configurations.size(); ++c) {
      if (!fs::exists(dir / trial_path(study.configurations[c].id, study.seeds[s]))) {
        todo.push_back(s * study.configurations.size() + c);
      }
    }
  }
  return todo;
}

std::vector<Trial> decode_trials(const Study& study, const std::vector<std::uint64_t>& codes) {
  std::vector<Trial> trials;
  for (std::uint64_t code : codes) {
    trials.push_back({static_cast<std::size_t>(code % study.configurations.size()),
                      study.seeds[code / study.configurations.size()]});
  }
  return trials;
}

// The ids and seeds in one number: two ranks that read different studies differ here.
std::uint64_t fingerprint(const Study& study) {
  std::string text;
  for (const StudyConfiguration& c : study.configurations)
    text += c.id + ";";
  for (std::uint64_t seed : study.seeds)
    text += std::to_string(seed) + ";";
  return std::hash<std::string>{}(text);
}

// Runs `step` and returns its failure's message ("" when it succeeded).
template <class Step>
std::string failure_of(Step&& step) {
  try {
    step();
  } catch (const std::exception& error) {
    return error.what();
  }
  return "";
}

void throw_if_failed(const std::string& local) {
  const std::string failure = detail::agree_on_failure(local);
  if (!failure.empty()) throw InvalidArgument(failure);
}

std::size_t default_jobs(const StudyOptions& options, const detail::MpiWorld& world) {
  if (options.jobs != 0) return options.jobs;
  return world.size > 1 ? 1 : std::max(1u, std::thread::hardware_concurrency());
}

// Trials side by side must not each take every core: "all threads" means one when several run.
void serialise_parallel_trials(std::vector<ResolvedRun>& resolved, const Registries& registry) {
  for (ResolvedRun& run : resolved) {
    if (run.config.threads != 0) continue;
    RunConfig serial = run.config;
    serial.threads = 1;
    run = resolve_run(serial, registry);
  }
}

// Lists what a run would do, refusing whatever the run would refuse (a file as DIR, trials
// without study.yaml, a changed spec, additions without --extend, another version's trials,
// trial directories that are not finished trials).
StudyOutcome dry_run(const PreparedStudy& prepared, const fs::path& dir, std::size_t workers,
                     const StudyOptions& options, std::ostream& out) {
  const Study& study = prepared.study;
  StudyOutcome outcome;
  outcome.trials = study.configurations.size() * study.seeds.size();
  refuse_file(dir.string(), "a study directory (one that does not exist yet, or a study's)");
  refuse_trials_without_study_yaml(dir);
  const bool exists = fs::exists(dir / "study.yaml");
  if (exists) {
    const Study before = read_study(dir.string());
    check_against(before, study, options.extend);
    check_version(before, options);
  }
  refuse_unfinished_trial_directories(study, dir);
  const std::vector<Trial> todo = decode_trials(study, unfinished_trials(study, dir));
  const std::vector<TrialSummary> done =
      exists ? read_trial_summaries(dir.string(), study) : std::vector<TrialSummary>{};
  outcome.finished = done.size();
  print_dry_run(out, study, todo, done, workers);
  return outcome;
}

}  // namespace

StudyOutcome run_study(const std::string& spec, const std::string& directory,
                       const StudyOptions& options, std::ostream& out) {
  const detail::MpiWorld& world = detail::mpi_world();
  const bool root = world.rank == 0;
  const fs::path dir(directory);
  Registries builtin;
  if (options.registries == nullptr) builtin = builtin_registries();
  Registries& registry = options.registries != nullptr ? *options.registries : builtin;
  PreparedStudy prepared;
  // Every step that can fail is agreed on by all ranks before the next, so that a rank that
  // cannot read the spec (or rank 0 refusing the directory) stops every rank with its message.
  throw_if_failed(failure_of([&] {
    if (!detail::mpi_threads_supported()) {
      throw Error("the MPI library lacks MPI_THREAD_FUNNELED, which moshape study needs");
    }
    prepared.study = detail::read_study_spec(spec, registry, prepared.resolved);
  }));
  const Study& study = prepared.study;
  const std::size_t jobs = default_jobs(options, world);
  if (root && options.progress != nullptr) {
    for (std::size_t c = 0; c < study.configurations.size(); ++c) {
      for (const std::string& warning : prepared.resolved[c].warnings) {
        *options.progress << "moshape study: warning: " << labels(study.configurations[c]) << ": "
                          << warning << '\n';
      }
    }
  }
  if (options.dry_run) {
    StudyOutcome outcome;
    if (root) {
      outcome = dry_run(prepared, dir, jobs * static_cast<std::size_t>(world.size), options, out);
    }
    outcome.rank = world.rank;
    return outcome;
  }
  std::unique_ptr<DirectoryLock> lock;
  std::vector<std::uint64_t> codes;
  throw_if_failed(failure_of([&] {
    if (root) {
      lock = prepare_directory(prepared, dir, options);
      codes = unfinished_trials(study, dir);
    }
    if (jobs > 1 || world.size > 1) serialise_parallel_trials(prepared.resolved, registry);
  }));
  // Every rank works on rank 0's list, after checking that it read the same study.
  const std::uint64_t mine = fingerprint(study);
  throw_if_failed(detail::broadcast_values({mine})[0] != mine
                      ? "this rank read another study from '" + spec + "' than rank 0"
                      : "");
  const std::vector<Trial> todo = decode_trials(study, detail::broadcast_values(codes));

  StudyOutcome outcome;
  outcome.rank = world.rank;
  outcome.trials = study.configurations.size() * study.seeds.size();
  outcome.finished = outcome.trials - todo.size();
  // Trials stopped by a cancel request (not started, or stopped with their checkpoint): neither
  // finished nor failed. One flag per trial, each written by the one worker that runs it.
  std::vector<std::uint8_t> cancelled(todo.size(), 0);
  const auto run_trial = [&](std::size_t index) -> std::string {
    if (options.cancel != nullptr && options.cancel->requested()) {
      cancelled[index] = 1;
      return "";
    }
    const Trial& trial = todo[index];
    const StudyConfiguration& c = study.configurations[trial.configuration];
    const ResolvedRun run = with_seed(prepared.resolved[trial.configuration], trial.seed);
    // A trial's checkpoint lies beside its directory: trials/<id>/seed-<r>.checkpoint.
    const std::string trial_dir = (dir / trial_path(c.id, trial.seed)).string();
    const RunCheckpoints checkpoints{checkpoint_path(trial_dir), run.config.checkpoint_every,
                                     options.cancel};
    try {
      run_into_directory(run, trial_dir, {}, study.log_every, checkpoints);
    } catch (const RunCancelled&) {
      cancelled[index] = 1;
    }
    return "";
  };
  Progress progress(root ? options.progress : nullptr, options.interactive, outcome.trials,
                    outcome.finished);
  std::map<std::size_t, std::string> failures;
  std::size_t ran = 0;
  detail::TrialEvents events;
  events.started = [&](std::size_t) { progress.started(); };
  std::vector<std::size_t> finished;  // trials reported done, by any rank (root only)
  events.finished = [&](std::size_t index, const std::string& failure) {
    if (cancelled[index]) return;
    progress.finished(!failure.empty());
    ++ran;
    if (failure.empty()) {
      finished.push_back(index);
      return;
    }
    if (options.progress != nullptr) {
      const Trial& trial = todo[index];
      *options.progress << (options.interactive ? "\n" : "") << "trial "
                        << trial_path(study.configurations[trial.configuration].id, trial.seed)
                        << " (" << labels(study.configurations[trial.configuration])
                        << ") failed: " << failure << '\n';
    }
    failures[index] = failure;
    // Written as failures come, so a study killed later still shows them; a write error waits
    // for the end (the dispatcher's thread must not unwind past its workers).
    failure_of([&] { write_failures(dir, study, todo, failures); });
  };
  events.tick = [&] { progress.tick(); };
  progress.tick();
  detail::dispatch_trials(todo.size(), jobs, run_trial, events);
  outcome.failed = detail::sum_over_ranks(root ? failures.size() : 0);
  outcome.cancelled = detail::sum_over_ranks(
      static_cast<std::size_t>(std::count(cancelled.begin(), cancelled.end(), 1)));
  outcome.ran = detail::sum_over_ranks(root ? ran : 0);
  std::string finish_problem;
  if (root) {
    progress.tick(true);
    finish_problem = failure_of([&] {
      write_failures(dir, study, todo, failures);
      // Another rank's trial directory may not be visible here yet (a network file system
      // caching attributes): the rebuild waits for every trial a rank reported finished.
      std::vector<std::string> expected;
      for (const std::size_t index : finished) {
        expected.push_back(
            trial_path(study.configurations[todo[index].configuration].id, todo[index].seed));
      }
      outcome.summary = rebuild_summary_when_visible(directory, study, expected);
    });
  }
  throw_if_failed(finish_problem);
  return outcome;
}

}  // namespace moshape
