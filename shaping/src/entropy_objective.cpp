// Shaping rule "entropy-objective": the kNN entropy of the behaviour becomes one more objective
// (maximised), the alternative to the entropy bonus that the paper argues against.
#include <moshape/shaping/builtin.hpp>
#include <moshape/shaping/entropy_parameters.hpp>
#include <moshape/shaping/state.hpp>

namespace moshape {
namespace {

class EntropyObjective final : public Shaper, public StatelessShaper {
 public:
  EntropyObjective(std::string spec, EntropySettings settings)
      : spec_(std::move(spec)), settings_(settings) {
    published_.settings = settings_;
  }

  std::string spec() const override { return spec_; }

  ObjectiveMatrix shape(const PopulationView& population) override {
    published_.values = behaviour_entropies(population.behaviours, settings_, workspace_);
    ObjectiveMatrix shaped(population.raw.rows(), population.raw.cols() + 1);
    shaped.leftCols(population.raw.cols()) = population.raw;
    shaped.rightCols(1) = -published_.values;  // maximised entropy, minimised internally
    return shaped;
  }

  std::unique_ptr<Shaper> clone() const override {
    return std::make_unique<EntropyObjective>(spec_, settings_);
  }

  // Each individual's extra objective is its own behaviour's entropy.
  ShaperScope scope() const override { return {.population = false, .progress = false}; }
  const PublishedEntropies* published_entropies() const override {
    return published_.values.size() == 0 ? nullptr : &published_;  // null before any call
  }

 private:
  std::string spec_;
  EntropySettings settings_;
  EntropyWorkspace workspace_;
  PublishedEntropies published_;  // of the last shape() call
};

}  // namespace

void register_entropy_objective(ShaperRegistry& registry) {
  registry.add({"entropy-objective", "kNN entropy of the behaviour as an extra objective",
                entropy_parameter_specs(), [](const ShaperParameters& p) {
                  return std::make_unique<EntropyObjective>(p.canonical_spec(),
                                                            entropy_settings_from(p));
                }});
}

}  // namespace moshape
