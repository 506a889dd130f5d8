#pragma once
// Lanes: the rover kernels run `policy_lanes` episodes side by side, one per vector lane, so
// the work of one step is wide and independent instead of one long dependency chain.
//
// Every value is computed per lane with exactly rounded IEEE operations (fused multiply-adds
// only where the code says so, never by the compiler's contraction: the rover library builds
// with -ffp-contract=off), so a lane's result does not depend on the other lanes, on the vector
// width, or on the instruction-set build that runs.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <type_traits>

#include <moshape/problems/rover/policy.hpp>

namespace moshape::rover::lanes {

inline constexpr std::size_t L = policy_lanes;
static_assert(L == 8, "the network kernels hold the lanes in one vector of eight floats");

// GCC's generic vectors, at most one AVX register wide: a conditional on a wider vector is
// lowered element by element. The world kernels work on the lanes in halves of D4.
using F8 = float __attribute__((vector_size(32)));
using I32x8 = int __attribute__((vector_size(32)));
using F4 = float __attribute__((vector_size(16)));
using D4 = double __attribute__((vector_size(32)));
using I4 = std::int64_t __attribute__((vector_size(32)));  // masks of D4 comparisons (0 / -1)

// Lane shuffles with constant indices into the two operands' concatenation: GCC's
// __builtin_shuffle (whose mask is an integer vector of the operands' shape), clang's
// __builtin_shufflevector (clang builds the fuzz targets).
template <class V>
struct ShuffleMask;
template <>
struct ShuffleMask<F8> {
  using type = I32x8;
};
template <>
struct ShuffleMask<F4> {
  using type = int __attribute__((vector_size(16)));
};
template <>
struct ShuffleMask<D4> {
  using type = I4;
};
#if defined(__clang__)
#define MOSHAPE_SHUFFLE(a, b, ...) __builtin_shufflevector(a, b, __VA_ARGS__)
#else
#define MOSHAPE_SHUFFLE(a, b, ...) \
  __builtin_shuffle(a, b, typename ShuffleMask<std::remove_cvref_t<decltype(a)>>::type{__VA_ARGS__})
#endif
inline constexpr std::size_t H = 4;  // lanes of a D4

// Vectors never cross a function boundary by value (helpers take references), so no calling
// convention depends on the target (GCC's -Wpsabi).
template <class V, class T>
[[gnu::always_inline]] inline void load(V& v, const T* p) {
  std::memcpy(&v, p, sizeof v);
}
template <class V, class T>
[[gnu::always_inline]] inline void store(T* p, const V& v) {
  std::memcpy(p, &v, sizeof v);
}
[[gnu::always_inline]] inline void splat(F8& v, float x) {
  // x in every lane (not F8{} + x, which turns -0 into +0)
  v = MOSHAPE_SHUFFLE(F8{x}, F8{x}, 0, 0, 0, 0, 0, 0, 0, 0);
}
[[gnu::always_inline]] inline void splat(D4& v, double x) {
  v = MOSHAPE_SHUFFLE(D4{x}, D4{x}, 0, 0, 0, 0);
}
[[gnu::always_inline]] inline void narrow(F4& out, const D4& in) {
  out = __builtin_convertvector(in, F4);
}
[[gnu::always_inline]] inline bool none(const I4& mask) {
  return !(mask[0] | mask[1] | mask[2] | mask[3]);
}
[[gnu::always_inline]] inline void sqrt4(D4& v) {
#pragma GCC unroll 4
  for (std::size_t l = 0; l < H; ++l)
    v[l] = __builtin_sqrt(v[l]);  // exactly rounded; vectorised (the library has -fno-math-errno)
}
// std::clamp's order: below lo gives lo, above hi gives hi, else (also NaN) v.
[[gnu::always_inline]] inline void clamp4(D4& v, double lo, double hi) {
  D4 low;
  D4 high;
  splat(low, lo);
  splat(high, hi);
  v = v < low ? low : v;
  v = high < v ? high : v;
}

// acc = a * b + acc with one rounding (see fused_add for floats below).
template <bool Fma>
[[gnu::always_inline]] inline void fused_add(D4& acc, const D4& a, const D4& b) {
  double x[H];
  double y[H];
  double z[H];
  std::memcpy(x, &a, sizeof x);
  std::memcpy(y, &b, sizeof y);
  std::memcpy(z, &acc, sizeof z);
  for (std::size_t l = 0; l < H; ++l)
    z[l] = __builtin_fma(x[l], y[l], z[l]);
  std::memcpy(&acc, z, sizeof z);
}

// e^x for x in [-700, 700] to about 3e-10 relative (the sensors store it as float; below
// -700: 0), by the same operations in every lane: x = k ln 2 + r with |r| <= ln 2 / 2, a
// degree-8 Taylor polynomial of e^r by fused multiply-adds, and 2^k added into the exponent
// bits. std::exp is not used because it cannot be vectorised identically on every target.
template <bool Fma>
[[gnu::always_inline]] inline void exp4(D4& v) {
  constexpr double log2e = 1.4426950408889634;
  constexpr double ln2_hi = 0x1.62e42fee00000p-1;  // trailing zeros: k * ln2_hi is exact
  constexpr double ln2_lo = 0x1.a39ef35793c76p-33;
  constexpr double shifter = 0x1.8p52;  // adding it rounds to an integer kept in the low bits
  D4 x = v;
  clamp4(x, -700.0, 700.0);
  const D4 t = x * log2e + shifter;
  const D4 k = t - shifter;
  const D4 r = (x - k * ln2_hi) - k * ln2_lo;
  // Horner's scheme, 1/8! ... 1/0!.
  constexpr double coefficients[] = {
      1.0 / 40320.0, 1.0 / 5040.0, 1.0 / 720.0, 1.0 / 120.0, 1.0 / 24.0, 1.0 / 6.0, 0.5, 1.0, 1.0};
  D4 p;
  splat(p, coefficients[0]);
  for (std::size_t i = 1; i < std::size(coefficients); ++i) {
    D4 next;
    splat(next, coefficients[i]);
    fused_add<Fma>(next, p, r);
    p = next;
  }
  I4 bits;
  I4 scale;
  std::memcpy(&bits, &p, sizeof bits);
  std::memcpy(&scale, &t, sizeof scale);
  bits += scale << 52;  // the low bits of t hold k (two's complement): p * 2^k
  D4 result;
  std::memcpy(&result, &bits, sizeof result);
  const D4 zero{};
  v = v < -700.0 ? zero : result;
}

// Parameters [0, size) of L genomes into the lane-interleaved storage (parameter k of lane l
// at k * L + l), converted to float: four parameters of every lane at a time, transposed with
// shuffles instead of 32 scattered stores.
[[gnu::always_inline]] inline void load_genomes(const double* const (&genomes)[L], std::size_t size,
                                                float* storage) {
  std::size_t k = 0;
  for (; k + 4 <= size; k += 4) {
    for (std::size_t group = 0; group < L; group += 8) {
      F4 c[8];
#pragma GCC unroll 8
      for (std::size_t l = 0; l < 8; ++l) {
        D4 g;
        load(g, genomes[group + l] + k);
        c[l] = __builtin_convertvector(g, F4);
      }
      // lows[p] = (c[2p][0], c[2p+1][0], c[2p][1], c[2p+1][1]); highs the same for [2], [3].
      F4 lows[4];
      F4 highs[4];
#pragma GCC unroll 4
      for (std::size_t p = 0; p < 4; ++p) {
        lows[p] = MOSHAPE_SHUFFLE(c[2 * p], c[2 * p + 1], 0, 4, 1, 5);
        highs[p] = MOSHAPE_SHUFFLE(c[2 * p], c[2 * p + 1], 2, 6, 3, 7);
      }
      float* out = storage + k * L + group;
#pragma GCC unroll 2
      for (std::size_t q = 0; q < 2; ++q) {  // lanes 0-3 of the group, then 4-7
        const F4& l01 = lows[2 * q];
        const F4& l23 = lows[2 * q + 1];
        const F4& h01 = highs[2 * q];
        const F4& h23 = highs[2 * q + 1];
        store(out + 0 * L + 4 * q, F4(MOSHAPE_SHUFFLE(l01, l23, 0, 1, 4, 5)));
        store(out + 1 * L + 4 * q, F4(MOSHAPE_SHUFFLE(l01, l23, 2, 3, 6, 7)));
        store(out + 2 * L + 4 * q, F4(MOSHAPE_SHUFFLE(h01, h23, 0, 1, 4, 5)));
        store(out + 3 * L + 4 * q, F4(MOSHAPE_SHUFFLE(h01, h23, 2, 3, 6, 7)));
      }
    }
  }
  for (; k < size; ++k) {
    for (std::size_t l = 0; l < L; ++l)
      storage[k * L + l] = static_cast<float>(genomes[l][k]);
  }
}

// acc = a * b + acc with one rounding, exactly the same in every build: with Fma (kernels built
// for a target with the FMA instruction) one vfmadd, otherwise the C library's correctly
// rounded fmaf per lane.
template <bool Fma>
[[gnu::always_inline]] inline void fused_add(F8& acc, const F8& a, const F8& b) {
  float x[8];
  float y[8];
  float z[8];
  std::memcpy(x, &a, sizeof x);
  std::memcpy(y, &b, sizeof y);
  std::memcpy(z, &acc, sizeof z);
  for (std::size_t l = 0; l < 8; ++l)
    z[l] = __builtin_fmaf(x[l], y[l], z[l]);
  std::memcpy(&acc, z, sizeof z);
}
// out = a * b + c, fused.
template <bool Fma>
[[gnu::always_inline]] inline void fused(F8& out, const F8& a, float b, float c) {
  F8 vb;
  splat(vb, b);
  splat(out, c);
  fused_add<Fma>(out, a, vb);
}

// tanh exactly as Eigen 3.4's generic_fast_tanh_float on FMA targets (a 13/6 rational in x,
// |error| about 1e-7, exactly x for |x| < 4e-4, odd, within [-1, 1], NaN for NaN): the same
// clamp, coefficients and Horner steps as fused multiply-adds. N independent vectors at once,
// step by step, so their latencies overlap. Written with one instruction per step in mind: the
// clamps in the operand order of x86 minps/maxps as Eigen's pmin/pmax use them (a NaN input
// passes through), each Horner step as one fused multiply-add into its own accumulator.
template <std::size_t N, bool Fma>
[[gnu::always_inline]] inline void tanh_n(F8 (&v)[N]) {
  F8 high;
  F8 low;
  F8 tiny;
  splat(high, 7.99881172180175781f);
  splat(low, -7.99881172180175781f);
  splat(tiny, 0.0004f);
  // p(x) = x (a1 + a3 x^2 + ... + a13 x^12), q(x) = b0 + b2 x^2 + b4 x^4 + b6 x^6.
  constexpr float alpha[] = {-2.76076847742355e-16f, 2.00018790482477e-13f, -8.60467152213735e-11f,
                             5.12229709037114e-08f,  1.48572235717979e-05f, 6.37261928875436e-04f,
                             4.89352455891786e-03f};
  constexpr float beta[] = {1.19825839466702e-06f, 1.18534705686654e-04f, 2.26843463243900e-03f,
                            4.89352518554385e-03f};
  F8 x[N], x2[N], p[N], q[N];
#pragma GCC unroll 16
  for (std::size_t n = 0; n < N; ++n) {
    x[n] = high < v[n] ? high : v[n];  // Eigen's pmin(v, high): minps(high, v)
    x[n] = low > x[n] ? low : x[n];    // Eigen's pmax(x, low): maxps(low, x)
    x2[n] = x[n] * x[n];
  }
#pragma GCC unroll 16
  for (std::size_t n = 0; n < N; ++n) {
    splat(p[n], alpha[1]);
    F8 a;
    splat(a, alpha[0]);
    fused_add<Fma>(p[n], x2[n], a);
  }
  for (std::size_t k = 2; k < std::size(alpha); ++k) {
#pragma GCC unroll 16
    for (std::size_t n = 0; n < N; ++n) {
      F8 next;
      splat(next, alpha[k]);
      fused_add<Fma>(next, x2[n], p[n]);
      p[n] = next;
    }
  }
#pragma GCC unroll 16
  for (std::size_t n = 0; n < N; ++n) {
    splat(q[n], beta[1]);
    F8 b;
    splat(b, beta[0]);
    fused_add<Fma>(q[n], x2[n], b);
  }
  for (std::size_t k = 2; k < std::size(beta); ++k) {
#pragma GCC unroll 16
    for (std::size_t n = 0; n < N; ++n) {
      F8 next;
      splat(next, beta[k]);
      fused_add<Fma>(next, x2[n], q[n]);
      q[n] = next;
    }
  }
#pragma GCC unroll 16
  for (std::size_t n = 0; n < N; ++n) {
    const F8 r = (x[n] * p[n]) / q[n];
    // |v| < tiny: the sign bit cleared, then one comparison.
    I32x8 bits;
    std::memcpy(&bits, &v[n], sizeof bits);
    bits &= 0x7fffffff;
    F8 magnitude;
    std::memcpy(&magnitude, &bits, sizeof magnitude);
    v[n] = magnitude < tiny ? x[n] : r;
  }
}

// tanh_n in groups of at most four vectors: enough to overlap their latencies, few enough that
// a group's temporaries stay in registers.
template <std::size_t N, bool Fma>
[[gnu::always_inline]] inline void tanh_blocks(F8 (&v)[N]) {
  constexpr std::size_t group = 4;
  if constexpr (N <= group) {
    tanh_n<N, Fma>(v);
  } else {
    F8 part[group];
    F8 rest[N - group];
#pragma GCC unroll 16
    for (std::size_t n = 0; n < group; ++n)
      part[n] = v[n];
#pragma GCC unroll 16
    for (std::size_t n = group; n < N; ++n)
      rest[n - group] = v[n];
    tanh_n<group, Fma>(part);
    tanh_blocks<N - group, Fma>(rest);
#pragma GCC unroll 16
    for (std::size_t n = 0; n < group; ++n)
      v[n] = part[n];
#pragma GCC unroll 16
    for (std::size_t n = group; n < N; ++n)
      v[n] = rest[n - group];
  }
}

// One dense layer for every lane: out_o = tanh(b_o + sum_i w_oi in_i), accumulated from the
// bias by fused multiply-adds in ascending i. `w` is the layer's weights in the genome's order
// (row o = output o), each parameter stored as L lane values; the biases follow. Outputs go in
// blocks of N, so N chains of additions run at once.
template <std::size_t N, bool Fma>
[[gnu::always_inline]] inline void dense_block(const float* w, const float* bias, const float* in,
                                               std::size_t inputs, float* out) {
  F8 acc[N];
#pragma GCC unroll 16
  for (std::size_t j = 0; j < N; ++j)
    load(acc[j], bias + j * L);
  for (std::size_t i = 0; i < inputs; ++i) {
    F8 x;
    load(x, in + i * L);
#pragma GCC unroll 16
    for (std::size_t j = 0; j < N; ++j) {
      F8 wj;
      load(wj, w + (j * inputs + i) * L);
      fused_add<Fma>(acc[j], wj, x);
    }
  }
  tanh_blocks<N, Fma>(acc);
#pragma GCC unroll 16
  for (std::size_t j = 0; j < N; ++j)
    store(out + j * L, acc[j]);
}

template <bool Fma>
[[gnu::always_inline]] inline void dense(const float* w, std::size_t inputs, std::size_t outputs,
                                         const float* in, float* out) {
  const float* bias = w + inputs * outputs * L;
  std::size_t o = 0;
  for (; o + 8 <= outputs; o += 8)
    dense_block<8, Fma>(w + o * inputs * L, bias + o * L, in, inputs, out + o * L);
  const float* wr = w + o * inputs * L;
  const float* br = bias + o * L;
  float* outr = out + o * L;
  switch (outputs - o) {
    case 0:
      return;
    case 1:
      return dense_block<1, Fma>(wr, br, in, inputs, outr);
    case 2:
      return dense_block<2, Fma>(wr, br, in, inputs, outr);
    case 3:
      return dense_block<3, Fma>(wr, br, in, inputs, outr);
    case 4:
      return dense_block<4, Fma>(wr, br, in, inputs, outr);
    case 5:
      return dense_block<5, Fma>(wr, br, in, inputs, outr);
    case 6:
      return dense_block<6, Fma>(wr, br, in, inputs, outr);
    default:
      return dense_block<7, Fma>(wr, br, in, inputs, outr);
  }
}

// A rover's whole network for every lane: `input` holds inputs x L floats (input c of lane l at
// c * L + l), `output` gets 2 x L. `storage` is the team's lane-interleaved parameters.
template <bool Fma>
[[gnu::always_inline]] inline void forward(const float* storage, const PolicyLayer* layers,
                                           std::size_t count, const float* input, float* output) {
  // Not zeroed: every layer writes all its outputs before the next reads them.
  alignas(64) float a[max_layer_width * L];
  alignas(64) float b[max_layer_width * L];
  const float* in = input;
  float* out = a;
  for (std::size_t l = 0; l < count; ++l) {
    float* target = (l + 1 == count) ? output : out;
    dense<Fma>(storage + layers[l].genome_offset * L, layers[l].inputs, layers[l].outputs, in,
               target);
    in = target;
    out = (out == a) ? b : a;
  }
}

}  // namespace moshape::rover::lanes

#if defined(__x86_64__) && defined(__GNUC__)
// Kernels built for AVX-512 and AVX2 (both with FMA) besides baseline x86-64, chosen at run
// time; all compute identically (see above).
#define MOSHAPE_ROVER_ISA_VARIANTS 1
#endif
