// docs/tutorials/shaping-rule.md: loads the coverage-bonus plug-in the way `moshape` does and
// runs moshape's conformance check on its rule, then checks the bonus on two hand-made teams.
// Usage: check_coverage_bonus PLUGIN.so; exit status 0 when the rule conforms.
#include <iostream>
#include <string>
#include <vector>

#include <moshape/shaping/conformance.hpp>
#include <moshape/shaping/plugin.hpp>
#include <moshape/shaping/registry.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: check_coverage_bonus PLUGIN.so\n";
    return 2;
  }
  // [tutorial:conformance]
  moshape::ShaperRegistry registry = moshape::builtin_shaper_registry();
  moshape::load_shaping_plugin(argv[1], registry);
  const auto rule = registry.make("coverage-bonus:weight=2,cell=0.25,width=1,height=1");
  const std::vector<std::string> violations =
      moshape::check_shaper_conformance(*rule, moshape::make_conformance_population(), &registry);
  for (const std::string& violation : violations)
    std::cerr << "coverage-bonus: " << violation << '\n';
  // [tutorial:conformance]

  // A team that stays in one cell against one that visits four of the 16 cells: the bonus is
  // 2 * 1/16 and 2 * 4/16, subtracted from the (minimised) objectives.
  moshape::ObjectiveMatrix raw = moshape::ObjectiveMatrix::Zero(2, 1);
  moshape::SampleMatrix still(2, 4), moving(2, 4);
  still << 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1;
  moving << 0.1, 0.1, 0.6, 0.1, 0.1, 0.6, 0.6, 0.6;
  const std::vector<moshape::SampleMatrix> behaviours = {still, moving};
  const std::vector<moshape::Sense> senses = {moshape::Sense::minimise};
  const moshape::ObjectiveMatrix shaped = rule->clone()->shape({raw, behaviours, senses});
  const bool bonus_right = shaped(0, 0) == -2.0 / 16 && shaped(1, 0) == -8.0 / 16;
  if (!bonus_right) std::cerr << "coverage-bonus: unexpected bonus " << shaped.transpose() << '\n';
  std::cout << rule->spec() << ": " << (violations.empty() ? "conforms" : "violations") << '\n';
  return violations.empty() && bonus_right ? 0 : 1;
}
