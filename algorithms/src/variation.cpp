#include <moshape/algorithms/variation.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <moshape/core/errors.hpp>

#include "messages.hpp"

namespace moshape {

namespace {
constexpr std::size_t policy_mutation_block_draws = 128;  // a multiple of the engine lanes
}  // namespace
namespace {

bool is_probability(double value) {
  return value >= 0.0 && value <= 1.0;
}

std::string distribution_index_error(const std::string& who, double eta) {
  if (std::isfinite(eta) && eta >= 0.0) return {};
  return detail::invalid_field(who, "eta", eta, "a finite value >= 0");
}

// The spread factor of bounded SBX for one side: `gap` is the distance from the nearer parent
// to its bound, `span` = y2 - y1 > 0 (Deb's code).
double sbx_beta_q(double gap, double span, double eta, double u) {
  const double beta = 1.0 + 2.0 * gap / span;
  const double alpha = 2.0 - std::pow(beta, -(eta + 1.0));
  if (u <= 1.0 / alpha) return std::pow(u * alpha, 1.0 / (eta + 1.0));
  return std::pow(1.0 / (2.0 - u * alpha), 1.0 / (eta + 1.0));
}

// SBX of the variables [begin, end): each variable, with probability 1/2, gets the two children
// values spread symmetrically around the parents' mean; which child gets which is a coin flip.
void sbx_variables(Vector& first, Vector& second, const Bounds& bounds, std::size_t begin,
                   std::size_t end, double eta, Engine& engine) {
  for (auto i = static_cast<Eigen::Index>(begin); i < static_cast<Eigen::Index>(end); ++i) {
    if (uniform01(engine) >= 0.5) continue;
    const double lower = bounds.lower[i];
    const double upper = bounds.upper[i];
    if (std::abs(first[i] - second[i]) <= 1e-14 || lower == upper) continue;
    const double y1 = std::min(first[i], second[i]);
    const double y2 = std::max(first[i], second[i]);
    const double u = uniform01(engine);
    const double c1 = 0.5 * ((y1 + y2) - sbx_beta_q(y1 - lower, y2 - y1, eta, u) * (y2 - y1));
    const double c2 = 0.5 * ((y1 + y2) + sbx_beta_q(upper - y2, y2 - y1, eta, u) * (y2 - y1));
    const double low_child = std::clamp(c1, lower, upper);
    const double high_child = std::clamp(c2, lower, upper);
    if (uniform01(engine) < 0.5) {
      first[i] = high_child;
      second[i] = low_child;
    } else {
      first[i] = low_child;
      second[i] = high_child;
    }
  }
}

std::string sbx_text(const SbxSettings& settings) {
  return "probability=" + detail::format_value(settings.probability) +
         ",eta=" + detail::format_value(settings.eta);
}

}  // namespace

std::string SbxSettings::validation_error() const {
  if (!is_probability(probability)) {
    return detail::invalid_field("sbx", "probability", probability, "a value in [0, 1]");
  }
  return distribution_index_error("sbx", eta);
}

void SbxSettings::validate() const {
  if (auto error = validation_error(); !error.empty()) throw InvalidArgument(error);
}

SbxCrossover::SbxCrossover(SbxSettings settings) : settings_(settings) {
  settings_.validate();
}

std::string SbxCrossover::description() const {
  return "sbx:" + sbx_text(settings_);
}

void SbxCrossover::cross(Vector& first, Vector& second, const Bounds& bounds,
                         Engine& engine) const {
  if (uniform01(engine) >= settings_.probability) return;
  sbx_variables(first, second, bounds, 0, static_cast<std::size_t>(first.size()), settings_.eta,
                engine);
}

BlockSbxCrossover::BlockSbxCrossover(std::vector<IndexRange> blocks, SbxSettings settings)
    : blocks_(std::move(blocks)), settings_(settings) {
  settings_.validate();
  if (blocks_.empty()) {
    throw InvalidArgument("sbx-per-block: blocks is empty; expected at least one block");
  }
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const IndexRange& block = blocks_[b];
    const std::string text =
        "[" + std::to_string(block.begin) + ", " + std::to_string(block.end) + ")";
    if (block.begin >= block.end) {
      throw InvalidArgument("sbx-per-block: block " + std::to_string(b) + " = " + text +
                            " is invalid; expected begin < end");
    }
    if (b > 0 && block.begin < blocks_[b - 1].end) {
      throw InvalidArgument("sbx-per-block: block " + std::to_string(b) + " = " + text +
                            " is invalid; expected blocks ascending and disjoint");
    }
  }
}

std::string BlockSbxCrossover::description() const {
  std::string text = "sbx-per-block:" + sbx_text(settings_) + ",blocks=";
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    text +=
        (b ? " " : "") + std::to_string(blocks_[b].begin) + "-" + std::to_string(blocks_[b].end);
  }
  return text;
}

void BlockSbxCrossover::cross(Vector& first, Vector& second, const Bounds& bounds,
                              Engine& engine) const {
  const auto size = static_cast<std::size_t>(first.size());
  if (blocks_.back().end > size) {
    throw InvalidArgument("sbx-per-block: block [" + std::to_string(blocks_.back().begin) + ", " +
                          std::to_string(blocks_.back().end) + ") exceeds the genome's " +
                          std::to_string(size) + " variables");
  }
  for (const IndexRange& block : blocks_) {
    if (uniform01(engine) >= settings_.probability) continue;
    sbx_variables(first, second, bounds, block.begin, block.end, settings_.eta, engine);
  }
}

std::string PolynomialMutationSettings::validation_error() const {
  if (probability && !is_probability(*probability)) {
    return detail::invalid_field("polynomial mutation", "probability", *probability,
                                 "a value in [0, 1] (or unset for 1/n)");
  }
  return distribution_index_error("polynomial mutation", eta);
}

void PolynomialMutationSettings::validate() const {
  if (auto error = validation_error(); !error.empty()) throw InvalidArgument(error);
}

PolynomialMutation::PolynomialMutation(PolynomialMutationSettings settings) : settings_(settings) {
  settings_.validate();
}

std::string PolynomialMutation::description() const {
  return "polynomial:probability=" +
         (settings_.probability ? detail::format_value(*settings_.probability) : "1/n") +
         ",eta=" + detail::format_value(settings_.eta);
}

void PolynomialMutation::mutate(Vector& genome, const Bounds& bounds, Engine& engine) const {
  const double probability =
      settings_.probability.value_or(1.0 / static_cast<double>(genome.size()));
  const double power = 1.0 / (settings_.eta + 1.0);
  for (Eigen::Index i = 0; i < genome.size(); ++i) {
    if (uniform01(engine) >= probability) continue;
    const double lower = bounds.lower[i];
    const double upper = bounds.upper[i];
    if (lower == upper) continue;
    const double y = genome[i];
    const double u = uniform01(engine);
    double delta = 0.0;
    // The perturbation's distribution is bent so that it never leaves the bounds (Deb's code).
    if (u < 0.5) {
      const double xy = 1.0 - (y - lower) / (upper - lower);
      const double value = 2.0 * u + (1.0 - 2.0 * u) * std::pow(xy, settings_.eta + 1.0);
      delta = std::pow(value, power) - 1.0;
    } else {
      const double xy = 1.0 - (upper - y) / (upper - lower);
      const double value = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * std::pow(xy, settings_.eta + 1.0);
      delta = 1.0 - std::pow(value, power);
    }
    genome[i] = std::clamp(y + delta * (upper - lower), lower, upper);
  }
}

std::string PolicyMutationSettings::validation_error() const {
  if (!is_probability(rate)) {
    return detail::invalid_field("policy mutation", "rate", rate, "a value in [0, 1]");
  }
  if (!(std::isfinite(scale) && scale >= 0.0)) {
    return detail::invalid_field("policy mutation", "scale", scale, "a finite value >= 0");
  }
  return {};
}

void PolicyMutationSettings::validate() const {
  if (auto error = validation_error(); !error.empty()) throw InvalidArgument(error);
}

PolicyMutation::PolicyMutation(PolicyMutationSettings settings) : settings_(settings) {
  settings_.validate();
}

std::string PolicyMutation::description() const {
  return "policy:rate=" + detail::format_value(settings_.rate) +
         ",scale=" + detail::format_value(settings_.scale);
}

// One uniform per parameter: u < rate decides the mutation, and given that, u / rate is uniform
// on [0, 1), so the same uniform also gives the noise (u / rate) * 2 * scale - scale. Each 64-bit
// draw gives two such uniforms (32 bits each: noise steps of scale / 2^31 / rate, far below
// anything selection can tell apart), a quarter of the draws of the textbook two-draw loop.
// The uniforms are drawn into a block first, from eight streams side by side (one engine's
// serial state update was the bottleneck), then the block is applied by a branch-free loop the
// compiler vectorises: the 75% coin flip would mispredict as a branch.
// The noise is capped at scale, which rounding of u * (2 * scale / rate) could exceed by an ulp.
namespace {

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__)
#define MOSHAPE_VARIATION_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define MOSHAPE_VARIATION_CLONES
#endif

// One block of policy mutation: parameter i's uniform is the high half of bits[i] for
// i < draws, else the low half of bits[i - draws]. Vectorised loops, cloned for AVX2 (without
// FMA, so both clones compute identically).
MOSHAPE_VARIATION_CLONES
void mutate_block(const double* from, double* to, const double* __restrict lo,
                  const double* __restrict hi, const std::uint64_t* __restrict bits,
                  std::size_t count, std::size_t draws, double rate, double width, double scale) {
  double u[2 * policy_mutation_block_draws];
  // A 32-bit integer v as a double, exactly: the bits of 2^52 + v, minus 2^52.
  for (std::size_t j = 0; j < draws; ++j) {
    u[j] = (std::bit_cast<double>((bits[j] >> 32) | 0x4330000000000000ULL) - 0x1.0p52) * 0x1.0p-32;
    u[draws + j] =
        (std::bit_cast<double>((bits[j] & 0xffffffffU) | 0x4330000000000000ULL) - 0x1.0p52) *
        0x1.0p-32;
  }
  // `from` may be `to` (in place); each element is read before it is written.
  for (std::size_t i = 0; i < count; ++i) {
    // Times 0 or 1 exactly; an unmutated x + 0 is x, and the clamp leaves it in its bounds.
    const double mutated = static_cast<double>(u[i] < rate);
    const double noise = mutated * std::min(u[i] * width - scale, scale);
    to[i] = std::min(std::max(from[i] + noise, lo[i]), hi[i]);
  }
}

// Parameters of `from` mutated into `to` (the same vector for in-place).
void policy_mutate(const PolicyMutationSettings& settings, const double* from, double* to,
                   std::size_t size, const Bounds& bounds, Engine& engine) {
  const double rate = settings.rate;
  const double scale = settings.scale;
  // Finite even for a tiny rate, so that an unmutated parameter always gets 0 * finite = 0.
  const double width =
      rate > 0.0 ? std::min(2.0 * scale / rate, std::numeric_limits<double>::max()) : 0.0;
  // Every parameter needs one uniform, so the bits come from eight streams at once; each 64-bit
  // draw gives two 32-bit uniforms (finer than any mutation scale needs).
  Xoshiro256ppLanes streams(engine);
  constexpr std::size_t block = 2 * policy_mutation_block_draws;
  std::uint64_t bits[policy_mutation_block_draws];
  for (std::size_t begin = 0; begin < size; begin += block) {
    const std::size_t count = std::min(block, size - begin);
    // Whole groups of draws, two uniforms each.
    constexpr std::size_t group = Xoshiro256ppLanes::lanes;
    const std::size_t draws = (count + 2 * group - 1) / (2 * group) * group;
    streams.generate(bits, draws);
    mutate_block(from + begin, to + begin, bounds.lower.data() + begin, bounds.upper.data() + begin,
                 bits, count, draws, rate, width, scale);
  }
}

}  // namespace

void PolicyMutation::mutate(Vector& genome, const Bounds& bounds, Engine& engine) const {
  policy_mutate(settings_, genome.data(), genome.data(), static_cast<std::size_t>(genome.size()),
                bounds, engine);
}

void PolicyMutation::mutate_copy(const Vector& parent, Vector& child, const Bounds& bounds,
                                 Engine& engine) const {
  child.resize(parent.size());
  policy_mutate(settings_, parent.data(), child.data(), static_cast<std::size_t>(parent.size()),
                bounds, engine);
}

std::string VariationSettings::description() const {
  return "crossover=" + (crossover ? crossover->description() : std::string("none")) +
         ";mutation=" + (mutation ? mutation->description() : std::string("none"));
}

std::string to_string(PolicyCrossover crossover) {
  switch (crossover) {
    case PolicyCrossover::none:
      return "none";
    case PolicyCrossover::sbx:
      return "sbx";
    case PolicyCrossover::sbx_per_block:
      return "sbx-per-block";
  }
  return "none";
}

PolicyCrossover policy_crossover_from_string(const std::string& text) {
  for (const auto crossover :
       {PolicyCrossover::none, PolicyCrossover::sbx, PolicyCrossover::sbx_per_block}) {
    if (text == to_string(crossover)) return crossover;
  }
  throw InvalidArgument("unknown policy crossover '" + text +
                        "'; expected one of: none, sbx, sbx-per-block");
}

VariationSettings policy_variation(const PolicyMutationSettings& mutation,
                                   PolicyCrossover crossover, std::vector<IndexRange> blocks,
                                   const SbxSettings& sbx) {
  VariationSettings variation;
  variation.mutation = std::make_shared<PolicyMutation>(mutation);
  switch (crossover) {
    case PolicyCrossover::none:
      variation.crossover = nullptr;
      break;
    case PolicyCrossover::sbx:
      variation.crossover = std::make_shared<SbxCrossover>(sbx);
      break;
    case PolicyCrossover::sbx_per_block:
      variation.crossover = std::make_shared<BlockSbxCrossover>(std::move(blocks), sbx);
      break;
  }
  return variation;
}

}  // namespace moshape
