// libFuzzer target: study specs (read_study_spec reads a path: the input goes to a file first).
// Reading a spec expands and resolves every configuration, so this also drives the problem,
// algorithm, shaping and refinement checks with what a spec can hold.
#include <moshape/shaping/registry.hpp>
#include <moshape/studies/study.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  moshape::fuzz::refused_or_parsed([&] {
    const std::string path = moshape::fuzz::temp_file(moshape::fuzz::text_of(data, size), ".yaml");
    moshape::ShaperRegistry registry = moshape::builtin_shaper_registry();
    (void)moshape::read_study_spec(path, registry);
  });
  return 0;
}
