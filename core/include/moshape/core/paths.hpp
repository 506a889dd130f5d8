#pragma once
/// \file
/// The one wording of a path of the wrong kind: a directory where a file is expected, or a file
/// where a directory is expected. Readers and writers call these before opening, so the message
/// names the path and what was expected instead of a stream's or the file system's own error.

#include <string>

namespace moshape {

/// Throws InvalidArgument "<path>: is a directory; expected <what>" when `path` is a directory
/// (e.g. what = "a study spec file (YAML)"). Anything else is left to the caller's open.
void refuse_directory(const std::string& path, const std::string& what);

/// Throws InvalidArgument "<path>: is an existing file, not a directory; expected <what>" when
/// `path` exists and is not a directory (e.g. what = "a study directory").
void refuse_file(const std::string& path, const std::string& what);

}  // namespace moshape
