// libFuzzer target: the point-set reader of moshape hv / entropy (moocore/WFG text format).
#include <sstream>

#include <moshape/core/point_set.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  moshape::fuzz::refused_or_parsed([&] {
    std::istringstream in(moshape::fuzz::text_of(data, size));
    const std::vector<moshape::PointSet> sets = moshape::read_point_sets(in, "<fuzz>");
    std::ostringstream out;
    std::vector<moshape::ObjectiveMatrix> matrices;
    for (const moshape::PointSet& set : sets)
      matrices.push_back(set.points);
    moshape::write_point_sets(out, matrices);  // what was read can be written back
  });
  moshape::fuzz::refused_or_parsed(
      [&] { moshape::parse_point(moshape::fuzz::text_of(data, size), "--reference"); });
  return 0;
}
