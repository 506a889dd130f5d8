#include <moshape/problems/rover/policy.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include <moshape/core/errors.hpp>

// The Float8 helpers are always inlined (never called across an ABI boundary), so GCC's note
// that passing AVX vectors by value depends on the target does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace moshape::rover {
namespace {

constexpr std::size_t lane_multiple = 8;  // one AVX register of floats

std::size_t padded(std::size_t n) {
  return (n + lane_multiple - 1) / lane_multiple * lane_multiple;
}

// Eight floats in GCC's generic vector type: one AVX register in the AVX2 clone, two SSE
// registers in the baseline one, with the same element-wise IEEE operations in both.
using Float8 = float __attribute__((vector_size(32)));

[[gnu::always_inline]] inline Float8 load8(const float* p) {
  Float8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
[[gnu::always_inline]] inline void store8(float* p, Float8 v) {
  std::memcpy(p, &v, sizeof v);
}
[[gnu::always_inline]] inline Float8 broadcast(float x) {
  return Float8{} + x;
}

// Eigen's generic_fast_tanh_float (the non-FMA clamp): a 13/6 rational approximation.
[[gnu::always_inline]] inline Float8 tanh8(Float8 a) {
  const Float8 limit = broadcast(7.90531110763549805f);
  Float8 x = a < -limit ? -limit : a;
  x = x > limit ? limit : x;
  const Float8 x2 = x * x;
  Float8 p = x2 * -2.76076847742355e-16f + 2.00018790482477e-13f;
  p = x2 * p + -8.60467152213735e-11f;
  p = x2 * p + 5.12229709037114e-08f;
  p = x2 * p + 1.48572235717979e-05f;
  p = x2 * p + 6.37261928875436e-04f;
  p = x2 * p + 4.89352455891786e-03f;
  p = x * p;
  Float8 q = x2 * 1.19825839466702e-06f + 1.18534705686654e-04f;
  q = x2 * q + 2.26843463243900e-03f;
  q = x2 * q + 4.89352518554385e-03f;
  const Float8 r = p / q;
  const Float8 tiny = broadcast(0.0004f);
  return (a < tiny && a > -tiny) ? x : r;
}

// out = tanh(W^T in + b), W stored [inputs][8 * V] and b after it. Input i adds into partial
// sum i mod 4 (four independent chains hide the add latency); then ((s0 + s1) + (s2 + s3)) + b.
// The order is fixed, so the vector width never changes a result.
template <std::size_t V>
[[gnu::always_inline]] inline void dense_fixed(const float* w, const float* in, std::size_t inputs,
                                               float* out) {
  constexpr std::size_t row = 8 * V;
  Float8 acc[4][V] = {};
  std::size_t i = 0;
  for (; i + 4 <= inputs; i += 4) {
    for (std::size_t c = 0; c < 4; ++c) {
      const Float8 xi = broadcast(in[i + c]);
      for (std::size_t k = 0; k < V; ++k)
        acc[c][k] += load8(w + (i + c) * row + 8 * k) * xi;
    }
  }
  for (std::size_t c = 0; i < inputs; ++i, ++c) {
    const Float8 xi = broadcast(in[i]);
    for (std::size_t k = 0; k < V; ++k)
      acc[c][k] += load8(w + i * row + 8 * k) * xi;
  }
  const float* bias = w + inputs * row;
  for (std::size_t k = 0; k < V; ++k) {
    const Float8 sum = ((acc[0][k] + acc[1][k]) + (acc[2][k] + acc[3][k])) + load8(bias + 8 * k);
    store8(out + 8 * k, tanh8(sum));
  }
}

// Any padded width, in the same order as dense_fixed.
[[gnu::always_inline]] inline void dense_any(const float* w, const float* in, std::size_t inputs,
                                             std::size_t n, float* out) {
  const float* bias = w + inputs * n;
  for (std::size_t k = 0; k < n; k += 8) {
    Float8 acc[4] = {};
    for (std::size_t i = 0; i < inputs; ++i)
      acc[i % 4] += load8(w + i * n + k) * broadcast(in[i]);
    store8(out + k, tanh8(((acc[0] + acc[1]) + (acc[2] + acc[3])) + load8(bias + k)));
  }
}

[[gnu::always_inline]] inline void dense(const float* w, const float* in, std::size_t inputs,
                                         std::size_t n, float* out) {
  switch (n) {
    case 8:
      return dense_fixed<1>(w, in, inputs, out);
    case 16:
      return dense_fixed<2>(w, in, inputs, out);
    case 24:
      return dense_fixed<3>(w, in, inputs, out);
    case 32:
      return dense_fixed<4>(w, in, inputs, out);
    default:
      return dense_any(w, in, inputs, n, out);
  }
}

struct KernelLayer {
  const float* weights;
  std::size_t inputs;
  std::size_t padded_outputs;
};

// The hot kernel, cloned for AVX2 and baseline x86-64 (chosen at load time). No FMA in either
// clone (the build uses -ffp-contract=off), so both give bit-identical results.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__)
__attribute__((target_clones("avx2", "default")))
#endif
void run_layers(const KernelLayer* layers, std::size_t count, const float* input, float* output) {
  // Not zeroed: every layer writes all of its padded outputs before the next reads them.
  alignas(32) std::array<float, max_layer_width> a;
  alignas(32) std::array<float, max_layer_width> b;
  const float* in = input;
  float* out = a.data();
  for (std::size_t l = 0; l < count; ++l) {
    dense(layers[l].weights, in, layers[l].inputs, layers[l].padded_outputs, out);
    in = out;
    out = (out == a.data()) ? b.data() : a.data();
  }
  output[0] = in[0];
  output[1] = in[1];
}

}  // namespace

float fast_tanh(float x) {
  return tanh8(broadcast(x))[0];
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
  std::array<KernelLayer, 16> stack_layers{};
  std::vector<KernelLayer> heap_layers;  // only for very deep networks
  KernelLayer* kernel = stack_layers.data();
  if (r.layer_count > stack_layers.size()) {
    heap_layers.resize(r.layer_count);
    kernel = heap_layers.data();
  }
  for (std::size_t l = 0; l < r.layer_count; ++l) {
    const Layer& layer = layers_[r.first_layer + l];
    kernel[l] = {storage + layer.storage_offset, layer.inputs, layer.padded_outputs};
  }
  run_layers(kernel, r.layer_count, input, output);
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
