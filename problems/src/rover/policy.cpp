#include <moshape/problems/rover/policy.hpp>

#include <algorithm>
#include <cmath>

#include <moshape/core/errors.hpp>

#include "lanes.hpp"

namespace moshape::rover {

float fast_tanh(float x) {
  lanes::F8 v[1];
  lanes::splat(v[0], x);
  lanes::tanh_n<1, false>(v);
  return v[0][0];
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
      layers_.push_back({genome_size_, shape.sizes[l], shape.sizes[l + 1]});
      genome_size_ += (shape.sizes[l] + 1) * shape.sizes[l + 1];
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

std::span<const PolicyLayer> PolicyNetworks::layers(std::size_t rover) const {
  const Rover& r = rovers_.at(rover);
  return {layers_.data() + r.first_layer, r.layer_count};
}

// One lane at a time (tests, tools); the episode kernel fills all lanes with
// lanes::load_genomes, which stores the same floats.
void PolicyNetworks::load(const double* genome, std::size_t lane, float* storage) const {
  for (std::size_t k = 0; k < genome_size_; ++k)
    storage[k * policy_lanes + lane] = static_cast<float>(genome[k]);
}

void PolicyNetworks::forward(std::size_t rover, const float* storage, const float* input,
                             float* output) const {
  const std::span<const PolicyLayer> net = layers(rover);
  lanes::forward<false>(storage, net.data(), net.size(), input, output);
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
