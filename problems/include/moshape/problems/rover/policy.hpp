#pragma once
// Rover policies: one multilayer perceptron per rover (tanh hidden layers, tanh output of 2),
// and the layout of the team's genome (all rovers' parameters, rover after rover).
//
// Genome layout of one rover, layer after layer: the weights in PyTorch's order (row = output
// unit, column = input), then the biases. The network itself runs in float over a padded,
// input-major copy of the parameters (see PolicyNetworks), with a fixed evaluation order and no
// fused multiply-add, so results are the same for every instruction set the kernel is built for.

#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <moshape/core/random.hpp>
#include <moshape/core/types.hpp>

namespace moshape::rover {

// Widest hidden layer the kernel supports (its stack buffers are this large).
inline constexpr std::size_t max_layer_width = 256;

struct PolicySettings {
  std::vector<std::size_t> hidden = {16, 16};  // widths in [1, max_layer_width]; may be empty
  double weight_init_limit = 0.2;              // initial weights uniform in [-limit, limit)
  double bias_init_limit = 0.2;                // initial biases uniform in [-limit, limit)
  // Box of every genome parameter. Wide so that policy mutation is never clamped in practice.
  double genome_limit = 1e6;

  std::string validation_error() const;  // empty when valid
  void validate() const;                 // throws InvalidArgument(validation_error())
};

// Layer sizes of one rover's network: input, hidden..., 2.
struct NetworkShape {
  std::vector<std::size_t> sizes;
  std::size_t parameter_count() const;  // genome entries of this network
};

NetworkShape network_shape(std::size_t inputs, const PolicySettings& settings);

namespace detail {
// One layer as the kernel reads it: where its weights start in the storage, inputs, padded
// outputs (a multiple of 8).
struct PolicyKernelLayer {
  std::size_t offset = 0;
  std::size_t inputs = 0;
  std::size_t padded_outputs = 0;
};
}  // namespace detail

// The networks of a team in the kernel's layout. Built once per genome; then forward() is
// allocation-free.
class PolicyNetworks {
 public:
  PolicyNetworks() = default;
  explicit PolicyNetworks(std::vector<NetworkShape> shapes);

  std::size_t genome_size() const { return genome_size_; }
  std::size_t rovers() const { return rovers_.size(); }
  // [begin, end) of each rover's parameters in the genome.
  std::vector<std::pair<std::size_t, std::size_t>> genome_blocks() const;
  // Floats of kernel storage that load() fills.
  std::size_t storage_size() const { return storage_size_; }

  // Copies `genome` (genome_size() values) into `storage` (storage_size() floats).
  void load(const double* genome, float* storage) const;
  // Output (2 values in [-1, 1]) of rover `rover`'s network for `input`.
  void forward(std::size_t rover, const float* storage, const float* input, float* output) const;
  // Every rover's output at once: rover r reads input + r * input_stride and writes
  // output[2r], output[2r + 1]. Bit-identical to forward() for each rover; faster, because
  // pairs of networks of the same depth run side by side.
  void forward_team(const float* storage, const float* input, std::size_t input_stride,
                    float* output) const;

 private:
  struct Layer {
    std::size_t inputs = 0;
    std::size_t outputs = 0;         // real units
    std::size_t padded_outputs = 0;  // multiple of 8: the kernel's row length
    std::size_t storage_offset = 0;  // weights [inputs][padded_outputs], then biases
    std::size_t genome_offset = 0;   // weights [outputs][inputs], then biases
  };
  struct Rover {
    std::size_t first_layer = 0;
    std::size_t layer_count = 0;
    std::size_t genome_begin = 0;
    std::size_t genome_end = 0;
  };
  std::vector<Layer> layers_;
  std::vector<detail::PolicyKernelLayer> kernel_;  // one per layer, as layers_
  std::vector<Rover> rovers_;
  std::size_t genome_size_ = 0;
  std::size_t storage_size_ = 0;
};

// The float tanh approximation the kernel uses (Eigen's rational approximation; |error| about
// 1e-7, exactly 0 at 0, odd, within [-1, 1]).
float fast_tanh(float x);

// A genome drawn as Table 1 initialises policies: weights and biases uniform in ±limit.
Vector sample_policy_genome(const std::vector<NetworkShape>& shapes, const PolicySettings& settings,
                            Engine& engine);

}  // namespace moshape::rover
