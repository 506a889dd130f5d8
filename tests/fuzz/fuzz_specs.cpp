// libFuzzer target: the spec strings of --shaping (the shaper registry) and --refine (NLopt
// refinement). A spec that parses must give its canonical form, which parses to the same.
#include <moshape/algorithms/refinement.hpp>
#include <moshape/shaping/registry.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const moshape::ShaperRegistry registry = moshape::builtin_shaper_registry();
  const std::string text = moshape::fuzz::text_of(data, size);
  moshape::fuzz::refused_or_parsed([&] {
    const std::string canonical = registry.make(text)->spec();
    if (registry.make(canonical)->spec() != canonical) __builtin_trap();
  });
  moshape::fuzz::refused_or_parsed([&] {
    const std::string canonical = moshape::parse_refinement_spec(text).to_spec();
    if (moshape::parse_refinement_spec(canonical).to_spec() != canonical) __builtin_trap();
  });
  return 0;
}
