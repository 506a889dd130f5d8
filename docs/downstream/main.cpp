// Uses the installed moshape package: the hypervolume of a small front and a kNN entropy.
#include <cmath>
#include <iostream>

#include <moshape/core/entropy.hpp>
#include <moshape/core/hypervolume.hpp>

int main() {
  moshape::ObjectiveMatrix front(3, 2);
  front << 0.0, 1.0, 0.5, 0.5, 1.0, 0.0;
  const moshape::Vector reference = moshape::Vector::Constant(2, 2.0);
  // Slices along f1: 0.5 * 1 + 0.5 * 1.5 + 1 * 2 = 3.25.
  const double hv = moshape::hypervolume(front, reference);

  moshape::SampleMatrix samples(4, 1);
  samples << 0.0, 1.0, 3.0, 6.0;
  moshape::EntropySettings settings;
  settings.k = 1;
  // Nearest-other distances 1, 1, 2, 3 (plus the 1e-12 floor).
  const double entropy = moshape::knn_entropy(samples, settings);
  const double expected_entropy =
      (std::log(1.0 + 1e-12) * 2 + std::log(2.0 + 1e-12) + std::log(3.0 + 1e-12)) / 4.0;

  std::cout << "hypervolume " << hv << "\nentropy " << entropy << '\n';
  const bool ok = std::abs(hv - 3.25) < 1e-12 && std::abs(entropy - expected_entropy) < 1e-12;
  return ok ? 0 : 1;
}
