#pragma once
/// \file
/// moshape's algorithms inside pagmo2: MoshapeAlgorithm is a pagmo2 user-defined algorithm
/// (UDA) that evolves a pagmo::population with a moshape algorithm that steps (NSGA-II, SPEA2
/// with archive = population) and any shaping rule, through the stepping interface: each evolve
/// starts an Optimizer from the evaluated population pagmo hands over, steps it `generations`
/// times and writes the population back, so islands of an archipelago migrate between moshape
/// runs. Behaviours: a moshape problem's own (PagmoProblem, unshaped: its members are evaluated
/// once more at the hand-over to get them, counted in pagmo's fevals), else the decision vector
/// as a one-row behaviour (any other pagmo2 problem; its fitness is used as given). Variation
/// is the algorithm's default (SBX and polynomial mutation).

#include <cstdint>
#include <string>

#include <pagmo/population.hpp>
#include <pagmo/threading.hpp>

namespace moshape {

/// A moshape algorithm and shaping rule as a pagmo2 UDA (see the top of this file).
class MoshapeAlgorithm {
 public:
  /// Default: nsga2 without shaping, one generation per evolve, seed 0 (pagmo2 needs UDAs to
  /// be default-constructible).
  MoshapeAlgorithm() = default;
  /// `algorithm` and `shaping` are spec strings of the built-in registries ("nsga2:survival=
  /// pruning-crowding", "entropy-bonus:beta=0.05,k=5"); checked here (InvalidArgument names
  /// the bad one). Each evolve runs `generations` generations (>= 1).
  MoshapeAlgorithm(std::string algorithm, std::string shaping, unsigned generations, unsigned seed);

  /// Evolves `population` (its size is the algorithm's population). Throws InvalidArgument
  /// for a problem with constraints, a shaped PagmoProblem, or a size the algorithm refuses.
  pagmo::population evolve(pagmo::population population) const;
  void set_seed(unsigned seed);  ///< the next evolve's seed; later ones count up from it
  std::string get_name() const;  ///< "moshape <algorithm> + <shaping>"
  /// Every copy evolves independently: thread islands may run copies side by side.
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::basic; }

 private:
  std::string algorithm_ = "nsga2";
  std::string shaping_ = "none";
  unsigned generations_ = 1;
  std::uint64_t seed_ = 0;
  mutable std::uint64_t evolves_ = 0;  // evolves so far: each takes seed_ + evolves_
};

}  // namespace moshape
