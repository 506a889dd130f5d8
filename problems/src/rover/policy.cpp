#include <moshape/problems/rover/policy.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include <moshape/core/errors.hpp>

namespace moshape::rover {
namespace {

constexpr std::size_t lane_multiple = 8;  // one AVX register of floats

std::size_t padded(std::size_t n) {
  return (n + lane_multiple - 1) / lane_multiple * lane_multiple;
}

// Eight floats in GCC's generic vector type: one AVX register in the AVX2 clone, two SSE
// registers in the baseline one, with the same element-wise IEEE operations in both.
using Float8 = float __attribute__((vector_size(32)));

// Float8 values never cross a function boundary by value (helpers take and give them by
// reference), so no calling convention depends on the target (GCC's -Wpsabi).
[[gnu::always_inline]] inline void load8(Float8& v, const float* p) {
  std::memcpy(&v, p, sizeof v);
}
[[gnu::always_inline]] inline void store8(float* p, const Float8& v) {
  std::memcpy(p, &v, sizeof v);
}
// x in all eight lanes (not Float8{} + x, which costs an add and turns -0 into +0).
using Int8 = int __attribute__((vector_size(32)));
[[gnu::always_inline]] inline void splat(Float8& v, float x) {
  v = __builtin_shuffle(Float8{x}, Int8{});  // lane 0 everywhere: one vbroadcastss
}
// out += w[0..8) * x
[[gnu::always_inline]] inline void add_product(Float8& out, const float* w, const Float8& x) {
  Float8 v;
  load8(v, w);
  out += v * x;
}

// Eigen's generic_fast_tanh_float (the non-FMA clamp): a 13/6 rational approximation, with the
// polynomials evaluated by Estrin's scheme instead of Horner's: the same coefficients, about
// half the dependent latency (the network is latency-bound: every step waits for the last).
// N independent vectors at once, statement by statement, so their latencies overlap.
template <std::size_t N>
[[gnu::always_inline]] inline void tanh_n(Float8 (&v)[N]) {
  const Float8 limit = Float8{} + 7.90531110763549805f;
  const Float8 tiny = Float8{} + 0.0004f;
  Float8 x[N], x2[N], x4[N], t[N], u[N], w[N];
#pragma GCC unroll 16
  for (std::size_t n = 0; n < N; ++n) {
    x[n] = v[n] < -limit ? -limit : v[n];
    x[n] = x[n] > limit ? limit : x[n];
  }
#pragma GCC unroll 16
  for (std::size_t n = 0; n < N; ++n)
    x2[n] = x[n] * x[n];
#pragma GCC unroll 16
  for (std::size_t n = 0; n < N; ++n)
    x4[n] = x2[n] * x2[n];
// p(x2) = c0 + c1 x2 + ... + c6 x2^6 and q(x2) = d0 + ... + d3 x2^3 (Horner's order reversed).
#pragma GCC unroll 16
  for (std::size_t n = 0; n < N; ++n) {
    const Float8 e01 = x2[n] * 6.37261928875436e-04f + 4.89352455891786e-03f;
    const Float8 e23 = x2[n] * 5.12229709037114e-08f + 1.48572235717979e-05f;
    t[n] = x4[n] * e23 + e01;  // c0..c3
  }
#pragma GCC unroll 16
  for (std::size_t n = 0; n < N; ++n) {
    const Float8 e45 = x2[n] * 2.00018790482477e-13f + -8.60467152213735e-11f;
    u[n] = x4[n] * -2.76076847742355e-16f + e45;  // c4..c6
  }
#pragma GCC unroll 16
  for (std::size_t n = 0; n < N; ++n) {
    const Float8 q01 = x2[n] * 2.26843463243900e-03f + 4.89352518554385e-03f;
    const Float8 q23 = x2[n] * 1.19825839466702e-06f + 1.18534705686654e-04f;
    w[n] = x4[n] * q23 + q01;  // q
  }
#pragma GCC unroll 16
  for (std::size_t n = 0; n < N; ++n)
    t[n] = x[n] * ((x4[n] * x4[n]) * u[n] + t[n]);  // p
#pragma GCC unroll 16
  for (std::size_t n = 0; n < N; ++n) {
    const Float8 r = t[n] / w[n];
    v[n] = (v[n] < tiny && v[n] > -tiny) ? x[n] : r;
  }
}

[[gnu::always_inline]] inline void tanh8(Float8& v) {
  Float8 one[1] = {v};
  tanh_n<1>(one);
  v = one[0];
}

// out = tanh(W^T in + b), W stored [inputs][8 * V] and b after it. Input i adds into partial
// sum i mod 4 (four independent chains hide the add latency); then ((s0 + s1) + (s2 + s3)) + b.
// The order is fixed, so the vector width never changes a result.
template <std::size_t V, std::size_t R>
[[gnu::always_inline]] inline void dense_fixed(const float* w, const float* in, std::size_t inputs,
                                               float* out) {
  constexpr std::size_t row = 8 * V;
  Float8 acc[4][V] = {};
  std::size_t i = 0;
  for (; i + R < inputs; i += 4) {
#pragma GCC unroll 16
    for (std::size_t c = 0; c < 4; ++c) {
      Float8 xi;
      splat(xi, in[i + c]);
#pragma GCC unroll 16
      for (std::size_t k = 0; k < V; ++k)
        add_product(acc[c][k], w + (i + c) * row + 8 * k, xi);
    }
  }
// The last R = inputs % 4 inputs go to chains 0..R-1 (R is a template argument, so the chain
// indices are constants and acc stays in registers).
#pragma GCC unroll 16
  for (std::size_t c = 0; c < R; ++c) {
    Float8 xi;
    splat(xi, in[i + c]);
#pragma GCC unroll 16
    for (std::size_t k = 0; k < V; ++k)
      add_product(acc[c][k], w + (i + c) * row + 8 * k, xi);
  }
  const float* bias = w + inputs * row;
#pragma GCC unroll 16
  for (std::size_t k = 0; k < V; ++k) {
    Float8 b;
    load8(b, bias + 8 * k);
    Float8 sum = ((acc[0][k] + acc[1][k]) + (acc[2][k] + acc[3][k])) + b;
    tanh8(sum);
    store8(out + 8 * k, sum);
  }
}

// Both networks' layer at once, computing every value exactly as dense_fixed does (input i
// into partial sum i mod 4, in ascending i; then ((s0 + s1) + (s2 + s3)) + b, then tanh), with
// the two networks' operations interleaved instruction by instruction.
template <std::size_t V, std::size_t R>
[[gnu::always_inline]] inline void dense_pair_fixed(const float* const (&w)[2],
                                                    const float* const (&in)[2], std::size_t inputs,
                                                    float* const (&out)[2]) {
  constexpr std::size_t row = 8 * V;
  Float8 sum[2 * V];
#pragma GCC unroll 16
  for (std::size_t k = 0; k < V; ++k) {
    Float8 acc[2][4] = {};
    std::size_t i = 0;
    for (; i + R < inputs; i += 4) {
#pragma GCC unroll 16
      for (std::size_t c = 0; c < 4; ++c) {
#pragma GCC unroll 16
        for (std::size_t n = 0; n < 2; ++n) {
          Float8 xi;
          splat(xi, in[n][i + c]);
          add_product(acc[n][c], w[n] + (i + c) * row + 8 * k, xi);
        }
      }
    }
#pragma GCC unroll 16
    for (std::size_t c = 0; c < R; ++c) {
#pragma GCC unroll 16
      for (std::size_t n = 0; n < 2; ++n) {
        Float8 xi;
        splat(xi, in[n][i + c]);
        add_product(acc[n][c], w[n] + (i + c) * row + 8 * k, xi);
      }
    }
#pragma GCC unroll 16
    for (std::size_t n = 0; n < 2; ++n) {
      Float8 b;
      load8(b, w[n] + inputs * row + 8 * k);
      sum[n * V + k] = ((acc[n][0] + acc[n][1]) + (acc[n][2] + acc[n][3])) + b;
    }
  }
  tanh_n<2 * V>(sum);
#pragma GCC unroll 16
  for (std::size_t n = 0; n < 2; ++n) {
#pragma GCC unroll 16
    for (std::size_t k = 0; k < V; ++k)
      store8(out[n] + 8 * k, sum[n * V + k]);
  }
}

// Any padded width, in the same order as dense_fixed.
[[gnu::always_inline]] inline void dense_any(const float* w, const float* in, std::size_t inputs,
                                             std::size_t n, float* out) {
  const float* bias = w + inputs * n;
  for (std::size_t k = 0; k < n; k += 8) {
    Float8 acc[4] = {};
    std::size_t i = 0;
    for (; i + 4 <= inputs; i += 4) {
      for (std::size_t c = 0; c < 4; ++c) {
        Float8 xi;
        splat(xi, in[i + c]);
        add_product(acc[c], w + (i + c) * n + k, xi);
      }
    }
    for (std::size_t c = 0; c < 3; ++c) {
      if (i + c >= inputs) break;
      {
        Float8 xi;
        splat(xi, in[i + c]);
        add_product(acc[c], w + (i + c) * n + k, xi);
      }
    }
    Float8 b;
    load8(b, bias + k);
    Float8 sum = ((acc[0] + acc[1]) + (acc[2] + acc[3])) + b;
    tanh8(sum);
    store8(out + k, sum);
  }
}

// dense_fixed with R = inputs % 4.
template <std::size_t V>
[[gnu::always_inline]] inline void dense_width(const float* w, const float* in, std::size_t inputs,
                                               float* out) {
  switch (inputs % 4) {
    case 0:
      return dense_fixed<V, 0>(w, in, inputs, out);
    case 1:
      return dense_fixed<V, 1>(w, in, inputs, out);
    case 2:
      return dense_fixed<V, 2>(w, in, inputs, out);
    default:
      return dense_fixed<V, 3>(w, in, inputs, out);
  }
}

template <std::size_t V>
[[gnu::always_inline]] inline void dense_pair_width(const float* const (&w)[2],
                                                    const float* const (&in)[2], std::size_t inputs,
                                                    float* const (&out)[2]) {
  switch (inputs % 4) {
    case 0:
      return dense_pair_fixed<V, 0>(w, in, inputs, out);
    case 1:
      return dense_pair_fixed<V, 1>(w, in, inputs, out);
    case 2:
      return dense_pair_fixed<V, 2>(w, in, inputs, out);
    default:
      return dense_pair_fixed<V, 3>(w, in, inputs, out);
  }
}

[[gnu::always_inline]] inline void dense(const float* w, const float* in, std::size_t inputs,
                                         std::size_t n, float* out) {
  switch (n) {
    case 8:
      return dense_width<1>(w, in, inputs, out);
    case 16:
      return dense_width<2>(w, in, inputs, out);
    case 24:
      return dense_width<3>(w, in, inputs, out);
    case 32:
      return dense_width<4>(w, in, inputs, out);
    default:
      return dense_any(w, in, inputs, n, out);
  }
}

using KernelLayer = detail::PolicyKernelLayer;

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__)
#define MOSHAPE_POLICY_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define MOSHAPE_POLICY_CLONES
#endif

// The hot kernels, cloned for AVX2 and baseline x86-64 (chosen at load time). No FMA in either
// clone (the build uses -ffp-contract=off), so both give bit-identical results.
MOSHAPE_POLICY_CLONES
void run_layers(const float* storage, const KernelLayer* layers, std::size_t count,
                const float* input, float* output) {
  // Not zeroed: every layer writes all of its padded outputs before the next reads them.
  alignas(32) std::array<float, max_layer_width> a;
  alignas(32) std::array<float, max_layer_width> b;
  const float* in = input;
  float* out = a.data();
  for (std::size_t l = 0; l < count; ++l) {
    dense(storage + layers[l].offset, in, layers[l].inputs, layers[l].padded_outputs, out);
    in = out;
    out = (out == a.data()) ? b.data() : a.data();
  }
  output[0] = in[0];
  output[1] = in[1];
}

// Two networks of the same depth, layer by layer side by side: each layer of the second is
// independent of the first's, so the out-of-order core overlaps their latencies. Every value
// is computed exactly as run_layers computes it.
MOSHAPE_POLICY_CLONES
void run_layers_pair(const float* storage, const KernelLayer* first, const KernelLayer* second,
                     std::size_t count, const float* input_first, const float* input_second,
                     float* output_first, float* output_second) {
  alignas(32) std::array<float, max_layer_width> a[2];
  alignas(32) std::array<float, max_layer_width> b[2];
  const float* in[2] = {input_first, input_second};
  float* out[2] = {a[0].data(), a[1].data()};
  for (std::size_t l = 0; l < count; ++l) {
    const float* const w[2] = {storage + first[l].offset, storage + second[l].offset};
    const std::size_t inputs = first[l].inputs;
    const std::size_t n = first[l].padded_outputs;
    if (inputs == second[l].inputs && n == second[l].padded_outputs && (n == 8 || n == 16)) {
      const float* const ins[2] = {in[0], in[1]};
      float* const outs[2] = {out[0], out[1]};
      if (n == 8) {
        dense_pair_width<1>(w, ins, inputs, outs);
      } else {
        dense_pair_width<2>(w, ins, inputs, outs);
      }
    } else {
      dense(w[0], in[0], inputs, n, out[0]);
      dense(w[1], in[1], second[l].inputs, second[l].padded_outputs, out[1]);
    }
    for (std::size_t m = 0; m < 2; ++m) {
      in[m] = out[m];
      out[m] = (out[m] == a[m].data()) ? b[m].data() : a[m].data();
    }
  }
  output_first[0] = in[0][0];
  output_first[1] = in[0][1];
  output_second[0] = in[1][0];
  output_second[1] = in[1][1];
}

}  // namespace

float fast_tanh(float x) {
  Float8 v = (Float8{} + x);
  tanh8(v);
  return v[0];
}

std::string PolicySettings::validation_error() const {
  for (std::size_t i = 0; i < hidden.size(); ++i) {
    if (hidden[i] < 1 || hidden[i] > max_layer_width) {
      return "policy: hidden[" + std::to_string(i) + "] = " + std::to_string(hidden[i]) +
             " is invalid; expected a width in [1, " + std::to_string(max_layer_width) + "]";
    }
  }
  auto bad_limit = [](double v) { return !std::isfinite(v) || v < 0.0; };
  if (bad_limit(weight_init_limit)) {
    return "policy: weight_init_limit = " + std::to_string(weight_init_limit) +
           " is invalid; expected a finite number >= 0";
  }
  if (bad_limit(bias_init_limit)) {
    return "policy: bias_init_limit = " + std::to_string(bias_init_limit) +
           " is invalid; expected a finite number >= 0";
  }
  if (!std::isfinite(genome_limit) || genome_limit < weight_init_limit ||
      genome_limit < bias_init_limit || genome_limit <= 0.0) {
    return "policy: genome_limit = " + std::to_string(genome_limit) +
           " is invalid; expected a finite number > 0 and >= both init limits";
  }
  return {};
}

void PolicySettings::validate() const {
  if (auto error = validation_error(); !error.empty()) throw InvalidArgument(error);
}

std::size_t NetworkShape::parameter_count() const {
  std::size_t count = 0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l)
    count += (sizes[l] + 1) * sizes[l + 1];
  return count;
}

NetworkShape network_shape(std::size_t inputs, const PolicySettings& settings) {
  settings.validate();
  if (inputs < 1 || inputs > max_layer_width) {
    throw InvalidArgument("policy: " + std::to_string(inputs) +
                          " inputs is invalid; expected [1, " + std::to_string(max_layer_width) +
                          "]");
  }
  NetworkShape shape;
  shape.sizes.push_back(inputs);
  shape.sizes.insert(shape.sizes.end(), settings.hidden.begin(), settings.hidden.end());
  shape.sizes.push_back(2);
  return shape;
}

PolicyNetworks::PolicyNetworks(std::vector<NetworkShape> shapes) {
  for (const NetworkShape& shape : shapes) {
    Rover rover;
    rover.first_layer = layers_.size();
    rover.genome_begin = genome_size_;
    for (std::size_t l = 0; l + 1 < shape.sizes.size(); ++l) {
      Layer layer;
      layer.inputs = shape.sizes[l];
      layer.outputs = shape.sizes[l + 1];
      layer.padded_outputs = padded(layer.outputs);
      layer.storage_offset = storage_size_;
      layer.genome_offset = genome_size_;
      storage_size_ += (layer.inputs + 1) * layer.padded_outputs;
      genome_size_ += (layer.inputs + 1) * layer.outputs;
      layers_.push_back(layer);
      kernel_.push_back({layer.storage_offset, layer.inputs, layer.padded_outputs});
    }
    rover.layer_count = layers_.size() - rover.first_layer;
    rover.genome_end = genome_size_;
    rovers_.push_back(rover);
  }
}

std::vector<std::pair<std::size_t, std::size_t>> PolicyNetworks::genome_blocks() const {
  std::vector<std::pair<std::size_t, std::size_t>> blocks;
  for (const Rover& rover : rovers_)
    blocks.emplace_back(rover.genome_begin, rover.genome_end);
  return blocks;
}

void PolicyNetworks::load(const double* genome, float* storage) const {
  for (const Layer& layer : layers_) {
    float* w = storage + layer.storage_offset;
    const double* g = genome + layer.genome_offset;
    const std::size_t row = layer.padded_outputs;
    for (std::size_t i = 0; i < layer.inputs; ++i) {
      for (std::size_t o = 0; o < layer.outputs; ++o) {
        w[i * row + o] = static_cast<float>(g[o * layer.inputs + i]);
      }
      std::fill(w + i * row + layer.outputs, w + (i + 1) * row, 0.0f);
    }
    float* bias = w + layer.inputs * row;
    const double* gb = g + layer.outputs * layer.inputs;
    for (std::size_t o = 0; o < layer.outputs; ++o)
      bias[o] = static_cast<float>(gb[o]);
    std::fill(bias + layer.outputs, bias + row, 0.0f);
  }
}

void PolicyNetworks::forward(std::size_t rover, const float* storage, const float* input,
                             float* output) const {
  const Rover& r = rovers_[rover];
  run_layers(storage, kernel_.data() + r.first_layer, r.layer_count, input, output);
}

void PolicyNetworks::forward_team(const float* storage, const float* input,
                                  std::size_t input_stride, float* output) const {
  std::size_t r = 0;
  for (; r + 1 < rovers_.size(); r += 2) {
    const Rover& first = rovers_[r];
    const Rover& second = rovers_[r + 1];
    if (first.layer_count != second.layer_count) {
      forward(r, storage, input + r * input_stride, output + 2 * r);
      forward(r + 1, storage, input + (r + 1) * input_stride, output + 2 * r + 2);
      continue;
    }
    run_layers_pair(storage, kernel_.data() + first.first_layer,
                    kernel_.data() + second.first_layer, first.layer_count,
                    input + r * input_stride, input + (r + 1) * input_stride, output + 2 * r,
                    output + 2 * r + 2);
  }
  if (r < rovers_.size()) forward(r, storage, input + r * input_stride, output + 2 * r);
}

Vector sample_policy_genome(const std::vector<NetworkShape>& shapes, const PolicySettings& settings,
                            Engine& engine) {
  std::size_t size = 0;
  for (const NetworkShape& shape : shapes)
    size += shape.parameter_count();
  Vector genome(static_cast<Eigen::Index>(size));
  Eigen::Index k = 0;
  for (const NetworkShape& shape : shapes) {
    for (std::size_t l = 0; l + 1 < shape.sizes.size(); ++l) {
      const std::size_t weights = shape.sizes[l] * shape.sizes[l + 1];
      for (std::size_t i = 0; i < weights; ++i) {
        genome[k++] = uniform(engine, -settings.weight_init_limit, settings.weight_init_limit);
      }
      for (std::size_t i = 0; i < shape.sizes[l + 1]; ++i) {
        genome[k++] = uniform(engine, -settings.bias_init_limit, settings.bias_init_limit);
      }
    }
  }
  return genome;
}

}  // namespace moshape::rover
