#pragma once
/// \file
/// Explicitly seeded random engines. There is no global engine: every draw comes from an engine
/// derived from the run's seed and passed by reference.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace moshape {

/// xoshiro256++ (Blackman and Vigna 2019): 256 bits of state, period 2^256 - 1, passes BigCrush,
/// and about three times faster than std::mt19937_64, which matters where every one of a rover
/// genome's ~1000 parameters is mutated each generation. A UniformRandomBitGenerator.
class Xoshiro256pp {
 public:
  using result_type = std::uint64_t;  ///< 64 random bits per draw
  /// The state is filled from `seed` with SplitMix64, as the authors recommend.
  explicit Xoshiro256pp(std::uint64_t seed = 0);

  static constexpr result_type min() { return 0; }  ///< smallest draw
  /// Largest draw.
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }

  /// The next draw; advances the state.
  result_type operator()() {
    const std::uint64_t result = rotl(state_[0] + state_[3], 23) + state_[0];
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  /// The whole state, for checkpoints; from_state() gives an engine that continues exactly.
  std::array<std::uint64_t, 4> state() const {
    return {state_[0], state_[1], state_[2], state_[3]};
  }
  /// The engine whose state() is `state`. An all-zero state is refused (InvalidArgument): the
  /// generator would draw zeros forever.
  static Xoshiro256pp from_state(const std::array<std::uint64_t, 4>& state);

  /// Same state: the two will draw the same sequence.
  friend bool operator==(const Xoshiro256pp&, const Xoshiro256pp&) = default;

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4];
};

/// The engine every moshape draw comes from.
using Engine = Xoshiro256pp;

/// Eight xoshiro256++ streams side by side, seeded from eight draws of a parent engine: bulk
/// random bits (e.g. a mutation touching every parameter of a 1000-parameter policy) at vector
/// speed, where one engine's serial state update would be the bottleneck. Lane l is exactly
/// Xoshiro256pp(l-th parent draw).
class Xoshiro256ppLanes {
 public:
  static constexpr std::size_t lanes = 8;      ///< streams side by side
  explicit Xoshiro256ppLanes(Engine& parent);  ///< takes `lanes` draws of `parent` as seeds
  /// Writes `count` draws: lane l's i-th output is out[lanes * i + l] (a partial last group is
  /// cut short).
  void generate(std::uint64_t* out, std::size_t count);

 private:
  // [group][word][lane]: two independent groups of four lanes, each step one vector operation
  // per word, the two groups' dependency chains interleaved.
  std::uint64_t state_[2][4][4];
};

/// SplitMix64 finaliser: a bijective mix used to derive independent stream seeds.
std::uint64_t mix_seed(std::uint64_t value);

/// The engine for stream `stream` of a run seeded with `seed`. Distinct streams (e.g. one per
/// individual) are independent of each other and of how work is split across threads.
Engine make_engine(std::uint64_t seed, std::uint64_t stream = 0);

/// Uniform double in [0, 1) from the top 53 bits of one draw. Unlike std::uniform_real_distribution
/// its output is specified exactly, so results do not depend on the standard library.
inline double uniform01(Engine& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

/// Uniform double in [low, high).
inline double uniform(Engine& engine, double low, double high) {
  return low + (high - low) * uniform01(engine);
}

/// Standard normal deviate by the Box-Muller transform (one of the pair is used).
double standard_normal(Engine& engine);

/// Uniform integer in [0, n) without modulo bias; n must be positive.
std::uint64_t uniform_index(Engine& engine, std::uint64_t n);

}  // namespace moshape
