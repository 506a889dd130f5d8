#include <moshape/runs/output_files.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include <moshape/core/errors.hpp>

namespace moshape {
namespace {

namespace fs = std::filesystem;

std::string reason(int error) {
  return std::strerror(error);
}

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw Error(dir.string() + ": cannot open directory to sync: " + reason(errno));
  const int synced = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (synced != 0) throw Error(dir.string() + ": cannot sync directory: " + reason(error));
}

// The process's file-creation mask, read without changing it (umask() can only be read by
// setting it, which would race with other threads creating files).
mode_t process_umask() {
  static const mode_t mask = [] {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
      if (line.rfind("Umask:", 0) == 0)
        return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
    }
    return static_cast<mode_t>(022);
  }();
  return mask;
}

// The nearest ancestor of `path` that exists (or "" when none does, for a relative path).
fs::path existing_ancestor(const fs::path& path) {
  fs::path ancestor = path;
  std::error_code ignored;
  while (!ancestor.empty() && !fs::exists(ancestor, ignored))
    ancestor = ancestor.parent_path();
  return ancestor;
}

}  // namespace

OutputFile::OutputFile(fs::path path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(path_.string() + ": cannot create file: " + reason(errno));
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
}

void OutputFile::write(std::string_view text) {
  while (!text.empty()) {
    const ssize_t written = ::write(fd_, text.data(), text.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      throw Error(path_.string() + ": write failed: " + reason(errno));
    }
    text.remove_prefix(static_cast<std::size_t>(written));
  }
}

void OutputFile::close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  if (::fsync(fd) != 0) {
    const int error = errno;
    ::close(fd);
    throw Error(path_.string() + ": cannot sync to disk: " + reason(error));
  }
  if (::close(fd) != 0) throw Error(path_.string() + ": write failed: " + reason(errno));
}

void write_whole_file(const fs::path& path, std::string_view content) {
  OutputFile file(path);
  file.write(content);
  file.close();
}

void replace_whole_file(const fs::path& path, std::string_view content) {
  std::string pattern =
      (path.parent_path() / ("." + path.filename().string() + ".tmp-XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) throw Error(path.string() + ": cannot create a temporary file: " + reason(errno));
  ::close(fd);
  const fs::path temporary(name.data());
  try {
    fs::remove(temporary);
    write_whole_file(temporary, content);
    fs::rename(temporary, path);
    // The rename is durable only once the directory entry is on disk too.
    sync_directory(path.parent_path().empty() ? fs::path(".") : path.parent_path());
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
}

void remove_stale_temporaries(const fs::path& directory) {
  std::error_code error;
  if (!fs::is_directory(directory, error)) return;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    const auto mark = name.rfind(".tmp-");
    if (name.size() > 1 && name[0] == '.' && mark != std::string::npos &&
        name.size() - mark == 11 && entry.is_regular_file(error)) {
      fs::remove(entry.path(), error);
    }
  }
}

bool holds_anything(const fs::path& path) {
  std::error_code error;
  const fs::file_status status = fs::symlink_status(path, error);
  if (!fs::exists(status)) return false;
  return !fs::is_directory(status) || !fs::is_empty(path, error);
}

namespace {

// The staging directories of `name` that killed processes left in `parent`: once the target is
// in place, none of them can ever be committed.
void remove_stale_staging(const fs::path& parent, const std::string& name) {
  const std::string prefix = "." + name + ".partial-";
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(parent, error)) {
    if (entry.path().filename().string().rfind(prefix, 0) != 0) continue;
    std::error_code ignored;
    fs::remove_all(entry.path(), ignored);
  }
}

}  // namespace

StagedDirectory::StagedDirectory(std::string target) : target_(std::move(target)) {
  const std::string who = "output directory '" + target_ + "'";
  if (target_.empty()) throw Error("output directory '' is empty; expected a path");
  const fs::path path = fs::path(target_).lexically_normal();
  std::error_code error;
  const fs::file_status status = fs::symlink_status(path, error);
  if (fs::exists(status) && !fs::is_directory(status)) {
    throw Error(who + " is an existing file; expected a directory that does not exist yet");
  }
  if (holds_anything(path)) {
    throw Error(who +
                " already exists and is not empty; choose another one (runs are never "
                "overwritten)");
  }
  fs::path parent = path.has_filename() ? path.parent_path() : path.parent_path().parent_path();
  if (parent.empty()) parent = ".";
  const fs::path ancestor = existing_ancestor(parent);
  if (!ancestor.empty() && !fs::is_directory(ancestor, error)) {
    throw Error(who + " cannot be created: '" + ancestor.string() + "' is a file, not a directory");
  }
  fs::create_directories(parent, error);
  if (error) throw Error(who + " cannot be created: " + error.message());
  std::string name = (path.has_filename() ? path : path.parent_path()).filename().string();
  std::string pattern = (parent / ("." + name + ".partial-XXXXXX")).string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (::mkdtemp(buffer.data()) == nullptr) {
    throw Error(who + " cannot be created: " + reason(errno));
  }
  staging_ = fs::path(buffer.data());
  // mkdtemp makes the directory private (0700); the result is an ordinary directory, with the
  // permissions mkdir would give it.
  ::chmod(staging_.c_str(), 0777 & ~process_umask());
}

StagedDirectory::~StagedDirectory() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void StagedDirectory::commit() {
  const std::string who = "output directory '" + target_ + "'";
  sync_directory(staging_);
  const fs::path target = fs::path(target_).lexically_normal();
  // An empty directory may stand in the way (the caller allowed it): remove it, then rename
  // without replacing, so whatever appeared in between is kept and reported.
  std::error_code error;
  if (fs::is_directory(target, error) && fs::is_empty(target, error)) ::rmdir(target.c_str());
  int renamed = ::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target.c_str(), RENAME_NOREPLACE);
  if (renamed != 0 && (errno == EINVAL || errno == ENOSYS)) {
    // A file system without RENAME_NOREPLACE (some network ones): a plain rename still never
    // replaces a directory that holds anything.
    if (fs::exists(target, error)) {
      errno = EEXIST;
    } else {
      renamed = std::rename(staging_.c_str(), target.c_str());
    }
  }
  if (renamed != 0) {
    const int why = errno;
    if (why == EEXIST || why == ENOTEMPTY) {
      throw Error(who +
                  " was created by someone else while this one was written; nothing "
                  "was replaced (choose another one)");
    }
    throw Error(who + " cannot be put in place: " + reason(why));
  }
  committed_ = true;
  fs::path parent = target.parent_path();
  sync_directory(parent.empty() ? fs::path(".") : parent);
  remove_stale_staging(parent.empty() ? fs::path(".") : parent,
                       (target.has_filename() ? target : target.parent_path()).filename().string());
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

}  // namespace moshape
