#pragma once
/// \file
/// Variation operators: pluggable crossover and mutation of real-valued genomes. An operator is
/// immutable after construction (settings validated there), so one instance can be shared by
/// runs; every random draw comes from the engine the algorithm passes in.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <moshape/core/problem.hpp>
#include <moshape/core/random.hpp>
#include <moshape/core/types.hpp>

namespace moshape {

/// A recombination rule: two parents in, two children out.
class Crossover {
 public:
  virtual ~Crossover() = default;
  /// Canonical text, e.g. "sbx:probability=0.9,eta=20", for logs and run.yaml.
  virtual std::string description() const = 0;
  /// Recombines in place: on entry `first` and `second` are copies of the two parents, on exit
  /// the two children, inside `bounds`.
  virtual void cross(Vector& first, Vector& second, const Bounds& bounds, Engine& engine) const = 0;
};

/// A mutation rule: perturbs one genome within the bounds.
class Mutation {
 public:
  virtual ~Mutation() = default;
  /// Canonical text, e.g. "polynomial:probability=1/n,eta=20", for logs and run.yaml.
  virtual std::string description() const = 0;
  /// Mutates `genome` in place, keeping it inside `bounds`.
  virtual void mutate(Vector& genome, const Bounds& bounds, Engine& engine) const = 0;
  /// `child` = `parent` mutated, exactly as a copy then mutate() (the same draws); a rule may
  /// override it to write the child in one pass instead of copying first.
  virtual void mutate_copy(const Vector& parent, Vector& child, const Bounds& bounds,
                           Engine& engine) const {
    child = parent;
    mutate(child, bounds, engine);
  }
};

/// Simulated binary crossover, bounded form (Deb and Agrawal 1995; Deb's NSGA-II code, pagmo2).
struct SbxSettings {
  double probability = 0.9;  ///< chance that a pair is recombined at all, in [0, 1]
  double eta = 20.0;         ///< distribution index >= 0: larger keeps children nearer the parents
  std::string validation_error() const;  ///< empty when valid
  void validate() const;                 ///< throws InvalidArgument(validation_error())
};

/// SBX on the whole genome.
class SbxCrossover final : public Crossover {
 public:
  explicit SbxCrossover(SbxSettings settings = {});          ///< validates
  const SbxSettings& settings() const { return settings_; }  ///< as validated
  std::string description() const override;
  void cross(Vector& first, Vector& second, const Bounds& bounds, Engine& engine) const override;

 private:
  SbxSettings settings_;
};

/// SBX applied to each block independently: each block is recombined with the SBX probability,
/// so agents' policies mix as units. Blocks must be non-empty, ascending and disjoint.
class BlockSbxCrossover final : public Crossover {
 public:
  /// Validates `settings` and `blocks` (InvalidArgument naming the offending block).
  explicit BlockSbxCrossover(std::vector<IndexRange> blocks, SbxSettings settings = {});
  const std::vector<IndexRange>& blocks() const { return blocks_; }  ///< as given
  std::string description() const override;
  void cross(Vector& first, Vector& second, const Bounds& bounds, Engine& engine) const override;

 private:
  std::vector<IndexRange> blocks_;
  SbxSettings settings_;
};

/// Polynomial mutation, bounded form (Deb and Goyal 1996; Deb's NSGA-II code, pagmo2).
struct PolynomialMutationSettings {
  std::optional<double> probability = std::nullopt;  ///< per variable, in [0, 1]; empty = 1/n
  double eta = 20.0;                                 ///< distribution index >= 0
  std::string validation_error() const;              ///< empty when valid
  void validate() const;                             ///< throws InvalidArgument(validation_error())
};

/// Polynomial mutation of every variable with the settings' probability.
class PolynomialMutation final : public Mutation {
 public:
  explicit PolynomialMutation(PolynomialMutationSettings settings = {});    ///< validates
  const PolynomialMutationSettings& settings() const { return settings_; }  ///< as validated
  std::string description() const override;
  void mutate(Vector& genome, const Bounds& bounds, Engine& engine) const override;

 private:
  PolynomialMutationSettings settings_;
};

/// The paper's policy-genome mutation: each parameter, with probability `rate`, gets uniform
/// noise in [-scale, scale); the result is clamped into the bounds.
struct PolicyMutationSettings {
  double rate = 0.75;                    ///< in [0, 1] (paper, Table 1: 0.75)
  double scale = 0.5;                    ///< finite, >= 0 (paper, Table 1: 0.5)
  std::string validation_error() const;  ///< empty when valid
  void validate() const;                 ///< throws InvalidArgument(validation_error())
};

/// The paper's uniform-noise mutation of policy genomes.
class PolicyMutation final : public Mutation {
 public:
  explicit PolicyMutation(PolicyMutationSettings settings = {});        ///< validates
  const PolicyMutationSettings& settings() const { return settings_; }  ///< as validated
  std::string description() const override;
  void mutate(Vector& genome, const Bounds& bounds, Engine& engine) const override;
  void mutate_copy(const Vector& parent, Vector& child, const Bounds& bounds,
                   Engine& engine) const override;

 private:
  PolicyMutationSettings settings_;
};

/// What an algorithm applies to each pair of selected parents: crossover, then mutation of
/// each child. A null operator is skipped. Default: SBX (0.9, 20) + polynomial mutation (1/n, 20).
struct VariationSettings {
  std::shared_ptr<const Crossover> crossover = std::make_shared<SbxCrossover>();      ///< or null
  std::shared_ptr<const Mutation> mutation = std::make_shared<PolynomialMutation>();  ///< or null
  /// "crossover=<text>;mutation=<text>" ("none" for a null operator).
  std::string description() const;
};

/// Crossover choices for policy genomes.
enum class PolicyCrossover { none, sbx, sbx_per_block };
std::string to_string(PolicyCrossover crossover);  ///< "none", "sbx" or "sbx-per-block"
/// "none", "sbx" or "sbx-per-block"; throws InvalidArgument listing them otherwise.
PolicyCrossover policy_crossover_from_string(const std::string& text);

/// Policy mutation with the chosen crossover; `blocks` is used by sbx_per_block only.
VariationSettings policy_variation(const PolicyMutationSettings& mutation = {},
                                   PolicyCrossover crossover = PolicyCrossover::none,
                                   std::vector<IndexRange> blocks = {},
                                   const SbxSettings& sbx = {});

}  // namespace moshape
