#include <moshape/algorithms/algorithm.hpp>

#include <moshape/core/errors.hpp>

namespace moshape {

RunResult Algorithm::run(const Problem& problem, const Shaper& prototype, const RunLimits& limits,
                         std::uint64_t seed, const Observer& observer) const {
  const std::unique_ptr<Optimizer> optimizer = start(problem, prototype, limits, seed);
  if (observer) observer(optimizer->stats());
  while (!optimizer->done()) {
    optimizer->step();
    if (observer) observer(optimizer->stats());
  }
  return optimizer->result();
}

std::unique_ptr<Optimizer> Algorithm::start(const Problem&, const Shaper&, const RunLimits&,
                                            std::uint64_t, const InitialPopulation&) const {
  throw InvalidArgument("algorithm '" + description() +
                        "' cannot be driven a generation at a time: it implements only run(), "
                        "so it cannot start from a given population, be saved or resume");
}

std::unique_ptr<Optimizer> Algorithm::restore(const Problem& problem, const Shaper& prototype,
                                              const RunLimits& limits, std::istream&,
                                              const std::string&) const {
  return start(problem, prototype, limits, 0);  // throws the same refusal
}

}  // namespace moshape
