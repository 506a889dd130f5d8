#include <moshape/core/random.hpp>

#include <cmath>
#include <numbers>

#include <moshape/core/errors.hpp>

namespace moshape {

std::uint64_t mix_seed(std::uint64_t value) {
  value += 0x9e3779b97f4a7c15ULL;
  value = (value ^ (value >> 30)) * 0xbf58476d1ce4e5b9ULL;
  value = (value ^ (value >> 27)) * 0x94d049bb133111ebULL;
  return value ^ (value >> 31);
}

Xoshiro256pp::Xoshiro256pp(std::uint64_t seed) {
  for (std::uint64_t& word : state_) {
    seed += 0x9e3779b97f4a7c15ULL;  // SplitMix64 step; never yields an all-zero state
    std::uint64_t z = seed;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    word = z ^ (z >> 31);
  }
}

Engine make_engine(std::uint64_t seed, std::uint64_t stream) {
  // Two rounds of mixing keep (seed, stream) pairs from colliding for small integers.
  return Engine(mix_seed(mix_seed(seed) ^ mix_seed(stream + 0x632be59bd9b4e019ULL)));
}

double standard_normal(Engine& engine) {
  // 1 - u lies in (0, 1], so the log is finite.
  const double u1 = 1.0 - uniform01(engine);
  const double u2 = uniform01(engine);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::uint64_t uniform_index(Engine& engine, std::uint64_t n) {
  if (n == 0) throw InvalidArgument("uniform_index: n must be positive, got 0");
  // Rejection keeps every index equally likely.
  const std::uint64_t limit = Engine::max() - (Engine::max() % n);
  std::uint64_t draw = engine();
  while (draw >= limit)
    draw = engine();
  return draw % n;
}

}  // namespace moshape
