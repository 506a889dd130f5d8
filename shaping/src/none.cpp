// Shaping rule "none": selection sees the raw objectives.
#include <moshape/shaping/builtin.hpp>
#include <moshape/shaping/state.hpp>

namespace moshape {
namespace {

class NoShaping final : public Shaper, public StatelessShaper {
 public:
  std::string spec() const override { return "none"; }
  ObjectiveMatrix shape(const PopulationView& population) override { return population.raw; }
  std::unique_ptr<Shaper> clone() const override { return std::make_unique<NoShaping>(); }
  ShaperScope scope() const override { return {.population = false, .progress = false}; }
};

}  // namespace

void register_none(ShaperRegistry& registry) {
  registry.add({"none", "selection sees the raw objectives", {}, [](const ShaperParameters&) {
                  return std::make_unique<NoShaping>();
                }});
}

}  // namespace moshape
