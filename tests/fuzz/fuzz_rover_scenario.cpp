// libFuzzer target: rover scenario files, moshape's format and the paper authors' (the reader
// tells them apart by their sections; the two seed corpora start it in each). A scenario that
// parses is validated and must also convert to the renderer's JSON.
#include <moshape/problems/rover/scenario.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  moshape::fuzz::refused_or_parsed([&] {
    const moshape::rover::RoverScenario scenario =
        moshape::rover::parse_rover_scenario(moshape::fuzz::text_of(data, size), "<fuzz>");
    (void)moshape::rover::scenario_geometry_json(scenario);
  });
  return 0;
}
