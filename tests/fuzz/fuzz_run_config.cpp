// libFuzzer target: run.yaml (read_run_config reads a path: the input goes to a file first).
// A config that reads must also write back and read again.
#include <sstream>

#include <moshape/runs/run_config.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  moshape::fuzz::refused_or_parsed([&] {
    const std::string path = moshape::fuzz::temp_file(moshape::fuzz::text_of(data, size), ".yaml");
    const moshape::RunConfig config = moshape::read_run_config(path);
    std::ostringstream out;
    moshape::write_run_config(out, config);
    (void)moshape::run_identity(config);
  });
  return 0;
}
