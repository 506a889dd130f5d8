// A shaping rule living in a plug-in: "scaled" multiplies every objective by a factor.
#include <moshape/shaping/plugin.hpp>

namespace {

class Scaled final : public moshape::Shaper {
 public:
  Scaled(std::string spec, double factor) : spec_(std::move(spec)), factor_(factor) {}
  std::string spec() const override { return spec_; }
  moshape::ObjectiveMatrix shape(const moshape::PopulationView& population) override {
    return factor_ * population.raw;
  }
  std::unique_ptr<moshape::Shaper> clone() const override {
    return std::make_unique<Scaled>(spec_, factor_);
  }

 private:
  std::string spec_;
  double factor_;
};

void register_example_rules(moshape::ShaperRegistry& registry) {
  registry.add({"scaled",
                "every objective times a factor",
                {moshape::real_parameter("factor", "2", "the factor", 0)},
                [](const moshape::ShaperParameters& p) {
                  return std::make_unique<Scaled>(p.canonical_spec(), p.real("factor"));
                }});
}

}  // namespace

MOSHAPE_SHAPING_PLUGIN(register_example_rules)
