// A plug-in whose second rule cannot be added: its name is invalid or, with
// MOSHAPE_TEST_CLASHING_RULE, it is the name of a built-in rule. Neither rule may reach the
// caller's registry.
#include <moshape/shaping/plugin.hpp>

namespace {

class Unchanged final : public moshape::Shaper {
 public:
  std::string spec() const override { return "first-of-two"; }
  moshape::ObjectiveMatrix shape(const moshape::PopulationView& population) override {
    return population.raw;
  }
  std::unique_ptr<moshape::Shaper> clone() const override { return std::make_unique<Unchanged>(); }
};

std::unique_ptr<moshape::Shaper> make_unchanged(const moshape::ShaperParameters&) {
  return std::make_unique<Unchanged>();
}

void register_failing_rules(moshape::ShaperRegistry& registry) {
  registry.add({"first-of-two", "selection sees the raw objectives", {}, &make_unchanged});
#ifdef MOSHAPE_TEST_CLASHING_RULE
  registry.add({"entropy-bonus", "a second entropy bonus", {}, &make_unchanged});
#else
  registry.add({"second:of-two", "a rule whose name is invalid", {}, &make_unchanged});
#endif
}

}  // namespace

MOSHAPE_SHAPING_PLUGIN(register_failing_rules)
