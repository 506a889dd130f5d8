#include "scripts.hpp"

#include <filesystem>
#include <system_error>

namespace moshape::cli {
namespace {

namespace fs = std::filesystem;

// The folder of the running program (empty when the kernel does not tell it).
fs::path binary_folder() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path() : self.parent_path();
}

}  // namespace

std::vector<std::string> script_locations(const std::string& name) {
  std::vector<std::string> places;
  const fs::path folder = binary_folder();
  if (!folder.empty()) {
    places.push_back((folder / MOSHAPE_SCRIPTS_FROM_BINARY / name).lexically_normal().string());
  }
  places.push_back((fs::path(MOSHAPE_SOURCE_SCRIPTS) / name).string());
  return places;
}

std::string shipped_script(const std::string& name) {
  for (const std::string& candidate : script_locations(name)) {
    std::error_code error;
    if (fs::is_regular_file(candidate, error)) return candidate;
  }
  return "";
}

}  // namespace moshape::cli
