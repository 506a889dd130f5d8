#pragma once
/// \file
/// Writing results so that several processes can share a folder and a crash loses nothing
/// finished: a result directory appears complete or not at all, and nothing that exists is ever
/// replaced.
///
/// StagedDirectory writes into a staging directory of its own (a unique name beside the target,
/// made with mkdtemp, so two writers never touch each other's files), syncs every file and the
/// directory to disk, and renames it into place with renameat2(RENAME_NOREPLACE): exactly one of
/// two writers of the same target wins, and the loser's error says so. OutputFile is the file
/// writer: unbuffered appends (so a killed process keeps every line it wrote), errors naming the
/// file and the system's reason (e.g. "No space left on device"), fsync on close.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace moshape {

/// A new file written by unbuffered appends (see the top of this file).
class OutputFile {
 public:
  /// Creates `path` (it must not exist). Throws Error naming the path and the reason.
  explicit OutputFile(std::filesystem::path path);
  ~OutputFile();  ///< closes without syncing when close() was not called (an error path)
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(std::string_view text);  ///< all of it, or throws Error naming the file
  void close();                       ///< fsync + close, or throws Error naming the file
  const std::filesystem::path& path() const { return path_; }  ///< as given

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

/// Writes `content` as the whole of the new file `path` (synced), or throws naming the file.
void write_whole_file(const std::filesystem::path& path, std::string_view content);

/// Creates or replaces `path` with `content` all at once: written to a unique temporary file
/// beside it (".<name>.tmp-XXXXXX", mkstemp), synced, renamed over it, and the directory synced
/// so the rename survives a crash. Readers see the old file or the new one, never a part.
void replace_whole_file(const std::filesystem::path& path, std::string_view content);

/// Removes the temporary files replace_whole_file left in `directory` when a process was killed
/// (call it only when no other process may be writing there).
void remove_stale_temporaries(const std::filesystem::path& directory);

/// A result directory written in a staging directory and renamed into place when complete.
class StagedDirectory {
 public:
  /// Claims the staging directory for `target`, which must not exist or be an empty directory;
  /// missing parent directories are created. Throws Error naming `target` as given and what is
  /// wrong with it (a file, not empty, a parent that is a file, no permission, ...).
  explicit StagedDirectory(std::string target);
  ~StagedDirectory();  ///< removes the staging directory unless it was committed
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  /// Where the files go until commit().
  const std::filesystem::path& path() const { return staging_; }
  const std::string& target() const { return target_; }  ///< where commit() puts it, as given

  /// Syncs the staging directory and renames it to the target; throws Error when the target
  /// appeared meanwhile (nothing is replaced) or the rename fails. Then removes the staging
  /// directories of the same target that killed processes left behind.
  void commit();

 private:
  std::string target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

/// Whether `path` exists and holds something (a file, or a directory that is not empty).
bool holds_anything(const std::filesystem::path& path);

/// One CSV field per RFC 4180: quoted (with quotes doubled) when it holds a comma, a quote or a
/// line break, else as it is.
std::string csv_field(const std::string& text);

/// The fields of one CSV line as csv_field writes them (quotes undone; empty fields kept; no
/// line break inside a field).
std::vector<std::string> csv_fields(const std::string& line);

}  // namespace moshape
