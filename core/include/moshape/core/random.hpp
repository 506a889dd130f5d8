#pragma once
// Explicitly seeded random engines. There is no global engine: every draw comes from an engine
// derived from the run's seed and passed by reference.

#include <cstdint>
#include <random>

namespace moshape {

using Engine = std::mt19937_64;

// SplitMix64 finaliser: a bijective mix used to derive independent stream seeds.
std::uint64_t mix_seed(std::uint64_t value);

// The engine for stream `stream` of a run seeded with `seed`. Distinct streams (e.g. one per
// individual) are independent of each other and of how work is split across threads.
Engine make_engine(std::uint64_t seed, std::uint64_t stream = 0);

// Uniform double in [0, 1) from the top 53 bits of one draw. Unlike std::uniform_real_distribution
// its output is specified exactly, so results do not depend on the standard library.
inline double uniform01(Engine& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

// Uniform double in [low, high).
inline double uniform(Engine& engine, double low, double high) {
  return low + (high - low) * uniform01(engine);
}

// Standard normal deviate by the Box-Muller transform (one of the pair is used).
double standard_normal(Engine& engine);

// Uniform integer in [0, n) without modulo bias; n must be positive.
std::uint64_t uniform_index(Engine& engine, std::uint64_t n);

}  // namespace moshape
