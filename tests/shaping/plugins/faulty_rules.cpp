// Shaping rules that fail on purpose, for the fault tests: "throwing-rule" throws a plain
// std::runtime_error at generation 2; "nan-rule" gives individual 3 a NaN selection value at
// generation 1 and "inf-rule" gives it +infinity.
#include <limits>
#include <stdexcept>

#include <moshape/shaping/plugin.hpp>

namespace {

enum class Fault { throws, nan, inf };

class Faulty final : public moshape::Shaper {
 public:
  Faulty(std::string spec, Fault fault) : spec_(std::move(spec)), fault_(fault) {}
  std::string spec() const override { return spec_; }
  moshape::ObjectiveMatrix shape(const moshape::PopulationView& population) override {
    moshape::ObjectiveMatrix shaped = population.raw;
    if (fault_ == Fault::throws && population.generation == 2)
      throw std::runtime_error("deliberate failure");
    if (fault_ != Fault::throws && population.generation == 1 && shaped.rows() > 3) {
      shaped(3, 0) = fault_ == Fault::nan ? std::numeric_limits<double>::quiet_NaN()
                                          : std::numeric_limits<double>::infinity();
    }
    return shaped;
  }
  std::unique_ptr<moshape::Shaper> clone() const override {
    return std::make_unique<Faulty>(spec_, fault_);
  }

 private:
  std::string spec_;
  Fault fault_;
};

void add(moshape::ShaperRegistry& registry, const char* name, Fault fault) {
  registry.add(
      {name, "fails on purpose (fault tests)", {}, [fault](const moshape::ShaperParameters& p) {
         return std::make_unique<Faulty>(p.canonical_spec(), fault);
       }});
}

void register_faulty_rules(moshape::ShaperRegistry& registry) {
  add(registry, "throwing-rule", Fault::throws);
  add(registry, "nan-rule", Fault::nan);
  add(registry, "inf-rule", Fault::inf);
}

}  // namespace

MOSHAPE_SHAPING_PLUGIN(register_faulty_rules)
