// Shaping rule "entropy-bonus" (the paper's): every objective gets beta times the kNN entropy
// of the individual's behaviour, in the objective's own sense, so more diverse behaviour always
// looks better to selection. Internally objectives are minimised, so the bonus is subtracted.
#include <moshape/shaping/builtin.hpp>
#include <moshape/shaping/entropy_parameters.hpp>

namespace moshape {
namespace {

enum class BetaSchedule { constant, linear };

class EntropyBonus final : public Shaper {
 public:
  EntropyBonus(std::string spec, double beta, BetaSchedule schedule, EntropySettings settings)
      : spec_(std::move(spec)), beta_(beta), schedule_(schedule), settings_(settings) {}

  std::string spec() const override { return spec_; }

  ObjectiveMatrix shape(const PopulationView& population) override {
    const double beta =
        schedule_ == BetaSchedule::linear ? beta_ * (1.0 - population.progress) : beta_;
    // beta = 0 must equal "none" exactly, even where an entropy would be infinite.
    if (beta == 0.0) return population.raw;
    const Vector entropies = behaviour_entropies(population.behaviours, settings_, workspace_);
    ObjectiveMatrix shaped = population.raw;
    shaped.colwise() -= beta * entropies;
    return shaped;
  }

  std::unique_ptr<Shaper> clone() const override {
    return std::make_unique<EntropyBonus>(spec_, beta_, schedule_, settings_);
  }

 private:
  std::string spec_;
  double beta_;
  BetaSchedule schedule_;
  EntropySettings settings_;
  EntropyWorkspace workspace_;
};

}  // namespace

void register_entropy_bonus(ShaperRegistry& registry) {
  std::vector<ParameterSpec> parameters = {
      real_parameter("beta", "0.05", "weight of the entropy bonus", 0),
      choice_parameter("schedule", "constant",
                       "beta over the run: constant, or linear decay to 0 at the end",
                       {"constant", "linear"}),
  };
  for (ParameterSpec& p : entropy_parameter_specs())
    parameters.push_back(std::move(p));
  registry.add(
      {"entropy-bonus", "the paper's rule: every objective + beta * kNN entropy of the behaviour",
       std::move(parameters), [](const ShaperParameters& p) {
         const BetaSchedule schedule =
             p.choice("schedule") == "linear" ? BetaSchedule::linear : BetaSchedule::constant;
         return std::make_unique<EntropyBonus>(p.canonical_spec(), p.real("beta"), schedule,
                                               entropy_settings_from(p));
       }});
}

}  // namespace moshape
