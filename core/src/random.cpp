#include <moshape/core/random.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include <moshape/core/errors.hpp>

namespace moshape {

Xoshiro256pp Xoshiro256pp::from_state(const std::array<std::uint64_t, 4>& state) {
  if (state[0] == 0 && state[1] == 0 && state[2] == 0 && state[3] == 0) {
    throw InvalidArgument("xoshiro256++ state is all zero; expected a state an engine had");
  }
  Xoshiro256pp engine;
  for (int i = 0; i < 4; ++i)
    engine.state_[i] = state[static_cast<std::size_t>(i)];
  return engine;
}

std::uint64_t mix_seed(std::uint64_t value) {
  value += 0x9e3779b97f4a7c15ULL;
  value = (value ^ (value >> 30)) * 0xbf58476d1ce4e5b9ULL;
  value = (value ^ (value >> 27)) * 0x94d049bb133111ebULL;
  return value ^ (value >> 31);
}

// The state of xoshiro256++ seeded with `seed`: SplitMix64 outputs, mix_seed(seed + i * gamma)
// for word i (never all zero).
static void seed_state(std::uint64_t seed, std::uint64_t (&words)[4]) {
  constexpr std::uint64_t gamma = 0x9e3779b97f4a7c15ULL;
  for (std::uint64_t i = 0; i < 4; ++i)
    words[i] = mix_seed(seed + i * gamma);
}

Xoshiro256pp::Xoshiro256pp(std::uint64_t seed) {
  seed_state(seed, state_);
}

Xoshiro256ppLanes::Xoshiro256ppLanes(Engine& parent) {
  for (std::size_t lane = 0; lane < lanes; ++lane) {
    std::uint64_t words[4];
    seed_state(parent(), words);  // lane l is Xoshiro256pp(l-th draw)
    for (std::size_t word = 0; word < 4; ++word)
      state_[lane / 4][word][lane % 4] = words[word];
  }
}

namespace {
using U64x4 = std::uint64_t __attribute__((vector_size(32)));
// Vectors never pass by value (no target-dependent calling convention: GCC's -Wpsabi).
template <int K>
[[gnu::always_inline]] inline void rotl(U64x4& x) {
  x = (x << K) | (x >> (64 - K));
}
[[gnu::always_inline]] inline void step(U64x4 (&s)[4], U64x4& result) {
  result = s[0] + s[3];
  rotl<23>(result);
  result += s[0];
  const U64x4 t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  rotl<45>(s[3]);
}
}  // namespace

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__)
__attribute__((target_clones("avx2", "default")))
#endif
void Xoshiro256ppLanes::generate(std::uint64_t* out, std::size_t count) {
  U64x4 a[4];
  U64x4 b[4];
  std::memcpy(a, state_[0], sizeof a);
  std::memcpy(b, state_[1], sizeof b);
  for (std::size_t i = 0; i < count; i += lanes) {
    U64x4 result[2];
    step(a, result[0]);
    step(b, result[1]);
    if (i + lanes <= count) {
      std::memcpy(out + i, result, sizeof result);  // a fixed size: two vector stores
    } else {
      std::memcpy(out + i, result, sizeof(std::uint64_t) * (count - i));
    }
  }
  std::memcpy(state_[0], a, sizeof a);
  std::memcpy(state_[1], b, sizeof b);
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
