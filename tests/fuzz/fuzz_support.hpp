#pragma once
// Shared plumbing of the libFuzzer targets: every input either parses or is refused with a
// moshape::Error (the documented outcome of bad input). Anything else escaping — another
// exception type, a crash, a sanitizer report, a leak, a hang — is a bug libFuzzer reports.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include <moshape/core/errors.hpp>

namespace moshape::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A file of this process holding `text`, for the readers that take a path. The same path is
// reused by every input of one process.
inline std::string temp_file(const std::string& text, const char* suffix) {
  static const std::string directory = [] {
    char pattern[] = "/tmp/moshape-fuzz-XXXXXX";
    const char* made = mkdtemp(pattern);
    return std::string(made ? made : "/tmp");
  }();
  const std::string path = directory + "/input" + suffix;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path;
}

// Runs `parse`, accepting a moshape::Error as the refusal of a bad input.
template <class Parse>
void refused_or_parsed(Parse&& parse) {
  try {
    parse();
  } catch (const moshape::Error&) {
  }
}

}  // namespace moshape::fuzz
