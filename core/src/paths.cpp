#include <moshape/core/paths.hpp>

#include <filesystem>
#include <system_error>

#include <moshape/core/errors.hpp>

namespace moshape {

void refuse_directory(const std::string& path, const std::string& what) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InvalidArgument(path + ": is a directory; expected " + what);
  }
}

void refuse_file(const std::string& path, const std::string& what) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (std::filesystem::exists(status) && !std::filesystem::is_directory(status)) {
    throw InvalidArgument(path + ": is an existing file, not a directory; expected " + what);
  }
}

}  // namespace moshape
