#pragma once
/// \file
/// pagmo2's multi-objective algorithms as moshape algorithms, so `moshape run` and studies can
/// compare against them: pagmo-nsga2, pagmo-moead, pagmo-nspso, pagmo-maco and pagmo-ihs, with
/// pagmo2's parameter names and defaults (its string options spelled with '-' for blanks).
/// A run evolves one generation at a time (one pagmo2 `evolve` of gen = 1 on the same
/// algorithm object, so its random engine, and with `memory` its state, carry over), calling
/// the observer after each and stopping by the run's generation and evaluation limits. Only
/// NSPSO with memory (its default here) then equals one long evolve exactly (tested); MACO's
/// memory, NSGA-II and MOEA/D draw differently across evolves, so their runs are sequences of
/// one-generation evolves, which is what the log of every generation needs. The
/// first population comes from the problem's own sample_initial (make_population). Seeds:
/// pagmo2's are 32 bits; the population's is the run seed's high and low halves xor-ed, the
/// algorithm's the low 32 bits of the first draw of make_engine(seed, 1). pagmo-ihs makes one
/// evaluation per iteration: one moshape generation of it is `population` iterations.
/// NSGA-II, NSPSO and MACO evaluate a generation as one batch (pagmo::bfe over the problem's
/// batch_fitness, so the rover runs episodes side by side as a native run does; the results are
/// those of pagmo2's one-at-a-time path); MOEA/D and IHS have no batch path in pagmo2 and
/// evaluate one member at a time.
///
/// They optimise the raw objectives: a shaping rule other than `none` is refused by name (apply
/// one inside pagmo2 with PagmoProblem instead). The behaviour entropy of intermediate
/// generations is not logged (pagmo2 keeps no behaviours); the final population's is, from one
/// extra evaluation of each final member, which the budget does not count.
///
/// libmoshape_pagmo registers them as a plug-in (MOSHAPE_PLUGIN), and builtin_registries() loads
/// it from beside libmoshape_runs when it is there.

#include <moshape/algorithms/registry.hpp>

namespace moshape {

/// Adds pagmo-nsga2, pagmo-moead, pagmo-nspso, pagmo-maco and pagmo-ihs to `registry`.
void register_pagmo_algorithms(AlgorithmRegistry& registry);

}  // namespace moshape
