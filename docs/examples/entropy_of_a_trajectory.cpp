// docs/indicators.md, "kNN entropy": the paper's estimator on a team's joint trajectory, and
// why a team that spreads out scores higher. Compiled and run by ctest.
#include <iostream>

#include <moshape/core/entropy.hpp>

int main() {
  // Two rovers over 25 steps: row t holds (x1, y1, x2, y2) before the move at step t.
  const int steps = 25;
  moshape::SampleMatrix idle(steps, 4);
  moshape::SampleMatrix exploring(steps, 4);
  for (int t = 0; t < steps; ++t) {
    idle.row(t) << 3.0, 3.0 + 0.01 * t, 3.0, 4.0;                // barely moves
    exploring.row(t) << 3.0 + 0.5 * t, 3.0, 3.0, 4.0 + 0.5 * t;  // both rovers travel
  }
  moshape::EntropySettings settings;  // k = 5, proxy estimator, floor 1e-12
  const double h_idle = moshape::knn_entropy(idle, settings);
  const double h_exploring = moshape::knn_entropy(exploring, settings);
  std::cout << "idle " << h_idle << "\nexploring " << h_exploring << '\n';

  // With five samples or fewer the estimate is defined as 0.
  const double h_short = moshape::knn_entropy(idle.topRows(5), settings);
  return (h_exploring > h_idle && h_short == 0.0) ? 0 : 1;
}
