// A shaping-rule plug-in built against the installed moshape package: `moshape run --plugin
// libmy_rules.so --shaping inverted ...` uses it without rebuilding moshape.
#include <moshape/shaping/plugin.hpp>

namespace {

// Selection sees every objective negated: a deliberately perverse rule that is easy to spot.
class Inverted final : public moshape::Shaper {
 public:
  std::string spec() const override { return "inverted"; }
  moshape::ObjectiveMatrix shape(const moshape::PopulationView& population) override {
    return -population.raw;
  }
  std::unique_ptr<moshape::Shaper> clone() const override { return std::make_unique<Inverted>(); }
};

void register_my_rules(moshape::ShaperRegistry& registry) {
  registry.add({"inverted",
                "selection sees every objective negated",
                {},
                [](const moshape::ShaperParameters&) { return std::make_unique<Inverted>(); }});
}

}  // namespace

MOSHAPE_SHAPING_PLUGIN(register_my_rules)
