#pragma once
/// \file
/// Rover policies: one multilayer perceptron per rover (tanh hidden layers, tanh output of 2),
/// and the layout of the team's genome (all rovers' parameters, rover after rover).
///
/// Genome layout of one rover, layer after layer: the weights in PyTorch's order (row = output
/// unit, column = input), then the biases. The network itself runs in float over lane-interleaved
/// copies of the parameters (see PolicyNetworks), in a fixed evaluation order with exactly rounded
/// operations only (fused multiply-adds are the FMA instruction or the C library's fmaf, both
/// correctly rounded), so results are the same for every instruction set the kernel is built for.

#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <moshape/core/random.hpp>
#include <moshape/core/types.hpp>

namespace moshape::rover {

/// Widest hidden layer the kernel supports (its stack buffers are this large).
inline constexpr std::size_t max_layer_width = 256;

/// The shape and initialisation of every rover's policy network (Table 1 defaults).
struct PolicySettings {
  std::vector<std::size_t> hidden = {16, 16};  ///< widths in [1, max_layer_width]; may be empty
  double weight_init_limit = 0.2;              ///< initial weights uniform in [-limit, limit)
  double bias_init_limit = 0.2;                ///< initial biases uniform in [-limit, limit)
  /// Box of every genome parameter. Wide so that policy mutation is never clamped in practice.
  double genome_limit = 1e6;

  std::string validation_error() const;  ///< empty when valid
  void validate() const;                 ///< throws InvalidArgument(validation_error())
};

/// Layer sizes of one rover's network: input, hidden..., 2.
struct NetworkShape {
  std::vector<std::size_t> sizes;       ///< units per layer, input first, 2 last
  std::size_t parameter_count() const;  ///< genome entries of this network
};

/// The shape of a network with `inputs` inputs and the hidden layers of `settings`.
NetworkShape network_shape(std::size_t inputs, const PolicySettings& settings);

/// Episodes a batch runs side by side (one per vector lane of the kernels: one AVX-512 register
/// of floats, two AVX2 ones).
inline constexpr std::size_t policy_lanes = 8;

/// One layer of a rover's network: where its parameters start in the team's genome (weights
/// [outputs][inputs], then biases), and its sizes.
struct PolicyLayer {
  std::size_t genome_offset = 0;  ///< index of its first weight in the team's genome
  std::size_t inputs = 0;         ///< units of the layer below
  std::size_t outputs = 0;        ///< units of this layer
};

/// The networks of a team, and the kernel's storage: `policy_lanes` teams' parameters in float,
/// interleaved (parameter k of lane l at k * policy_lanes + l), so one vector instruction works
/// on the same parameter of every lane. Every lane computes in the same fixed order, so a lane's
/// outputs do not depend on what the other lanes hold.
class PolicyNetworks {
 public:
  PolicyNetworks() = default;
  /// One network per rover, in genome order.
  explicit PolicyNetworks(std::vector<NetworkShape> shapes);

  std::size_t genome_size() const { return genome_size_; }  ///< parameters of the whole team
  std::size_t rovers() const { return rovers_.size(); }     ///< networks (one per rover)
  /// [begin, end) of each rover's parameters in the genome.
  std::vector<std::pair<std::size_t, std::size_t>> genome_blocks() const;
  /// The layers of rover `rover`'s network, input to output.
  std::span<const PolicyLayer> layers(std::size_t rover) const;
  /// Floats of kernel storage that load() fills (policy_lanes teams).
  std::size_t storage_size() const { return genome_size_ * policy_lanes; }

  /// Copies `genome` (genome_size() values) into lane `lane` of `storage`.
  void load(const double* genome, std::size_t lane, float* storage) const;
  /// Rover `rover`'s network in every lane: input c of lane l is input[c * policy_lanes + l];
  /// output o (0, 1; in [-1, 1]) of lane l goes to output[o * policy_lanes + l].
  void forward(std::size_t rover, const float* storage, const float* input, float* output) const;

 private:
  struct Rover {
    std::size_t first_layer = 0;
    std::size_t layer_count = 0;
    std::size_t genome_begin = 0;
    std::size_t genome_end = 0;
  };
  std::vector<PolicyLayer> layers_;
  std::vector<Rover> rovers_;
  std::size_t genome_size_ = 0;
};

/// The float tanh approximation the kernel uses (Eigen's rational approximation for FMA targets;
/// |error| about 1e-7, exactly 0 at 0, odd, within [-1, 1]).
float fast_tanh(float x);

/// A genome drawn as Table 1 initialises policies: weights and biases uniform in ±limit.
Vector sample_policy_genome(const std::vector<NetworkShape>& shapes, const PolicySettings& settings,
                            Engine& engine);

}  // namespace moshape::rover
