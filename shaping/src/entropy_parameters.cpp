#include <moshape/shaping/entropy_parameters.hpp>

namespace moshape {

std::vector<ParameterSpec> entropy_parameter_specs() {
  return {
      integer_parameter("k", "5", "neighbour rank of the kNN estimate", 1),
      choice_parameter("estimator", "proxy",
                       "proxy = mean log k-th distance (the paper's), kl = Kozachenko-Leonenko",
                       {"proxy", "kl"}),
      real_parameter("floor", "1e-12", "added to each k-th distance before the log", 0),
  };
}

EntropySettings entropy_settings_from(const ShaperParameters& parameters) {
  EntropySettings settings;
  settings.k = parameters.integer("k");
  settings.estimator = entropy_estimator_from_string(parameters.choice("estimator"));
  settings.floor = parameters.real("floor");
  settings.validate();
  return settings;
}

Vector behaviour_entropies(const std::vector<SampleMatrix>& behaviours,
                           const EntropySettings& settings, EntropyWorkspace& workspace) {
  Vector entropies(static_cast<Eigen::Index>(behaviours.size()));
  for (std::size_t i = 0; i < behaviours.size(); ++i) {
    entropies[static_cast<Eigen::Index>(i)] = workspace.estimate(behaviours[i], settings);
  }
  return entropies;
}

}  // namespace moshape
