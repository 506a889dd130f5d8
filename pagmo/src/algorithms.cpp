#include <moshape/pagmo/algorithms.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/ihs.hpp>
#include <pagmo/algorithms/maco.hpp>
#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/nspso.hpp>
#include <pagmo/bfe.hpp>

#include <moshape/core/errors.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/core/random.hpp>
#include <moshape/core/text.hpp>
#include <moshape/pagmo/problem.hpp>
#include <moshape/runs/registries.hpp>

namespace moshape {
namespace {

// pagmo2's option words, spelled with '-' where pagmo2 has a blank.
std::string pagmo_word(std::string word) {
  for (char& c : word) {
    if (c == '-') c = ' ';
  }
  return word;
}

// `uda` evaluating each generation's offspring as one batch: pagmo::bfe's default calls the
// problem's batch_fitness, so the rover runs its episodes side by side as native runs do.
template <class Uda>
pagmo::algorithm batched(Uda uda) {
  uda.set_bfe(pagmo::bfe{});
  return pagmo::algorithm(std::move(uda));
}

// Builds the pagmo2 algorithm of one generation (gen = 1) with its seed.
using MakeUda =
    std::function<pagmo::algorithm(const ParameterValues&, unsigned seed, std::size_t population)>;

// One pagmo2 algorithm as a moshape Algorithm.
class PagmoAlgorithm final : public Algorithm {
 public:
  PagmoAlgorithm(ParameterValues values, AlgorithmContext context, MakeUda make,
                 std::size_t iterations_per_generation)
      : values_(std::move(values)),
        context_(std::move(context)),
        make_(std::move(make)),
        iterations_(iterations_per_generation) {}

  std::string description() const override {
    const std::string spec = values_.canonical_spec();
    const std::size_t colon = spec.find(':');
    const std::string population = "population=" + std::to_string(context_.population);
    return colon == std::string::npos
               ? spec + ":" + population
               : spec.substr(0, colon + 1) + population + "," + spec.substr(colon + 1);
  }

  RunResult run(const Problem& problem, const Shaper& prototype, const RunLimits& limits,
                std::uint64_t seed, const Observer& observer) const override {
    const std::string who = "algorithm '" + values_.name() + "'";
    if (prototype.spec() != "none") {
      throw InvalidArgument(who + ": shaping = '" + prototype.spec() +
                            "' is invalid; expected none (pagmo2's algorithms optimise the raw "
                            "objectives here; shape inside pagmo2 with moshape::PagmoProblem)");
    }
    limits.validate();
    const auto start = std::chrono::steady_clock::now();
    try {
      pagmo::population population =
          make_population(pagmo::problem(PagmoProblem(problem)), context_.population, seed);
      const unsigned algorithm_seed = static_cast<unsigned>(make_engine(seed, 1)());
      pagmo::algorithm algorithm = make_(values_, algorithm_seed, iterations_);
      std::size_t generation = 0;
      std::size_t per_generation = context_.population;  // evaluations, measured after the first
      const auto evaluations = [&] {
        return static_cast<std::size_t>(population.get_problem().get_fevals());
      };
      const auto observe = [&] {
        if (observer) observer(stats(population, generation, evaluations(), limits, start));
      };
      observe();
      while ((limits.generations == 0 || generation < limits.generations) &&
             (limits.evaluations == 0 || evaluations() + per_generation <= limits.evaluations)) {
        const std::size_t before = evaluations();
        population = algorithm.evolve(population);
        ++generation;
        per_generation = std::max<std::size_t>(1, evaluations() - before);
        observe();
      }
      return result(problem, population, generation);
    } catch (const std::invalid_argument& error) {
      throw InvalidArgument(who + ": pagmo2 refused: " + first_line(error.what()));
    } catch (const std::exception& error) {
      if (dynamic_cast<const Error*>(&error) != nullptr) throw;
      throw Error(who + ": pagmo2 failed: " + first_line(error.what()));
    }
  }

 private:
  // pagmo2's messages start with a file and function header; the reason is on the last line.
  static std::string first_line(const std::string& text) {
    std::string trimmed = text;
    while (!trimmed.empty() && (trimmed.back() == '\n' || trimmed.back() == ' '))
      trimmed.pop_back();
    const std::size_t at = trimmed.rfind('\n');
    return at == std::string::npos ? trimmed : trimmed.substr(at + 1);
  }

  static ObjectiveMatrix objectives_of(const pagmo::population& population) {
    const auto& f = population.get_f();
    const Eigen::Index m = f.empty() ? 0 : static_cast<Eigen::Index>(f.front().size());
    ObjectiveMatrix raw(static_cast<Eigen::Index>(f.size()), m);
    for (std::size_t i = 0; i < f.size(); ++i)
      for (Eigen::Index j = 0; j < m; ++j)
        raw(static_cast<Eigen::Index>(i), j) = f[i][static_cast<std::size_t>(j)];
    return raw;
  }

  GenerationStats stats(const pagmo::population& population, std::size_t generation,
                        std::size_t evaluations, const RunLimits& limits,
                        std::chrono::steady_clock::time_point start) const {
    const ObjectiveMatrix raw = objectives_of(population);
    GenerationStats stats;
    stats.generation = generation;
    stats.evaluations = evaluations;
    stats.hypervolume = limits.reference_point.size() == 0
                            ? std::numeric_limits<double>::quiet_NaN()
                            : hypervolume(raw, limits.reference_point);
    stats.front_size = distinct_non_dominated(raw).members.size();
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (limits.metrics_every != 0 && generation % limits.metrics_every == 0) {
      for (const ObjectiveMetric& metric : limits.metrics)
        stats.metrics[metric.spec.name] = metric.compute(raw);
    }
    return stats;
  }

  static RunResult result(const Problem& problem, const pagmo::population& population,
                          std::size_t generations) {
    RunResult result;
    result.objectives = objectives_of(population);
    for (const pagmo::vector_double& x : population.get_x()) {
      Vector genome = Eigen::Map<const Vector>(x.data(), static_cast<Eigen::Index>(x.size()));
      result.behaviours.push_back(problem.evaluate(genome).behaviour);  // not counted (above)
      result.genomes.push_back(std::move(genome));
    }
    result.evaluations = static_cast<std::size_t>(population.get_problem().get_fevals());
    result.generations = generations;
    return result;
  }

  ParameterValues values_;
  AlgorithmContext context_;
  MakeUda make_;
  std::size_t iterations_;
};

// Refuses a population the pagmo2 algorithm cannot take, before any trial runs.
void require(bool ok, const ParameterValues& values, std::size_t population,
             const std::string& rule) {
  if (!ok) {
    throw InvalidArgument(values.owner() + ": population = " + std::to_string(population) +
                          " is invalid; expected " + rule);
  }
}

// The sizes pagmo2's "grid" weights give for `objectives`: C(H + M - 1, M - 1) for H >= 1.
bool grid_size(std::size_t population, std::size_t objectives) {
  if (objectives < 2) return true;
  for (std::size_t h = 1;; ++h) {
    double count = 1.0;
    for (std::size_t k = 1; k < objectives; ++k)
      count = count * static_cast<double>(h + k) / static_cast<double>(k);
    if (count >= static_cast<double>(population))
      return std::abs(count - static_cast<double>(population)) < 0.5;
  }
}

AlgorithmType pagmo_type(std::string name, std::string summary, std::vector<ParameterSpec> params,
                         MakeUda make,
                         std::function<void(const ParameterValues&, const AlgorithmContext&)> check,
                         bool iterations_are_evaluations = false) {
  AlgorithmType type;
  type.name = std::move(name);
  type.summary = std::move(summary);
  type.parameters = std::move(params);
  type.make = [make, check, iterations_are_evaluations](const ParameterValues& values,
                                                        const AlgorithmContext& context) {
    check(values, context);
    return std::make_unique<PagmoAlgorithm>(values, context, make,
                                            iterations_are_evaluations ? context.population : 1);
  };
  return type;
}

}  // namespace

void register_pagmo_algorithms(AlgorithmRegistry& registry) {
  registry.add(pagmo_type(
      "pagmo-nsga2", "pagmo2's NSGA-II (SBX and polynomial mutation); population a multiple of 4",
      {real_parameter("cr", "0.95", "crossover probability", 0, 1),
       real_parameter("eta_c", "10", "distribution index of the crossover", 1, 100),
       real_parameter("m", "0.01", "mutation probability", 0, 1),
       real_parameter("eta_m", "50", "distribution index of the mutation", 1, 100)},
      [](const ParameterValues& v, unsigned seed, std::size_t) {
        return batched(
            pagmo::nsga2(1u, v.real("cr"), v.real("eta_c"), v.real("m"), v.real("eta_m"), seed));
      },
      [](const ParameterValues& v, const AlgorithmContext& c) {
        require(c.population >= 8 && c.population % 4 == 0, v, c.population,
                "a multiple of 4 of at least 8 (pagmo2's NSGA-II)");
      }));
  registry.add(pagmo_type(
      "pagmo-moead", "pagmo2's MOEA/D-DE (decomposition, differential evolution)",
      {choice_parameter("weight_generation", "grid", "how the weight vectors are made",
                        {"grid", "low-discrepancy", "random"}),
       choice_parameter("decomposition", "tchebycheff", "decomposition method",
                        {"tchebycheff", "weighted", "bi"}),
       integer_parameter("neighbours", "20", "size of the weight's neighbourhood", 2),
       real_parameter("CR", "1", "crossover parameter of the DE operator", 0, 1),
       real_parameter("F", "0.5", "scale factor of the DE operator", 0, 1),
       real_parameter("eta_m", "20", "distribution index of the polynomial mutation", 0, 100),
       real_parameter("realb", "0.9", "chance the mating pool is the neighbourhood", 0, 1),
       integer_parameter("limit", "2", "most replacements per child", 1),
       choice_parameter("preserve_diversity", "true", "MOEA/D-DE's diversity rules",
                        {"true", "false"})},
      [](const ParameterValues& v, unsigned seed, std::size_t) {
        return pagmo::algorithm(
            pagmo::moead(1u, pagmo_word(v.text("weight_generation")), v.text("decomposition"),
                         static_cast<pagmo::population::size_type>(v.integer("neighbours")),
                         v.real("CR"), v.real("F"), v.real("eta_m"), v.real("realb"),
                         static_cast<unsigned>(v.integer("limit")),
                         v.text("preserve_diversity") == "true", seed));
      },
      [](const ParameterValues& v, const AlgorithmContext& c) {
        require(c.population > static_cast<std::size_t>(v.integer("neighbours")), v, c.population,
                "more than neighbours = " + std::to_string(v.integer("neighbours")));
        if (v.text("weight_generation") == "grid") {
          require(grid_size(c.population, c.objectives), v, c.population,
                  "a size pagmo2's grid weights give for " + std::to_string(c.objectives) +
                      " objectives (C(H + M - 1, M - 1); or weight_generation=low-discrepancy)");
        }
      }));
  registry.add(pagmo_type(
      "pagmo-nspso", "pagmo2's non-dominated sorting particle swarm",
      {real_parameter("omega", "0.6", "particles' inertia", 0, 1),
       real_parameter("c1", "2", "magnitude of the force towards the particle's best", 0),
       real_parameter("c2", "2", "magnitude of the force towards the leader", 0),
       real_parameter("chi", "1", "velocity scaling", 0),
       real_parameter("v_coeff", "0.5", "velocity limit as a share of the bounds", 0, 1),
       integer_parameter("leader_selection_range", "60", "percent of the front leaders come from",
                         1, 100),
       choice_parameter("diversity_mechanism", "crowding-distance", "how leaders are chosen",
                        {"crowding-distance", "niche-count", "max-min"}),
       choice_parameter("memory", "true", "keep the swarm's velocities across generations",
                        {"true", "false"})},
      [](const ParameterValues& v, unsigned seed, std::size_t) {
        return batched(pagmo::nspso(
            1u, v.real("omega"), v.real("c1"), v.real("c2"), v.real("chi"), v.real("v_coeff"),
            static_cast<unsigned>(v.integer("leader_selection_range")),
            pagmo_word(v.text("diversity_mechanism")), v.text("memory") == "true", seed));
      },
      [](const ParameterValues& v, const AlgorithmContext& c) {
        require(c.population >= 2, v, c.population, "at least 2");
      }));
  registry.add(pagmo_type(
      "pagmo-maco", "pagmo2's multi-objective hypervolume-based ant colony",
      {integer_parameter("ker", "63", "solutions kept in the archive (at most the population)", 1),
       real_parameter("q", "1", "convergence speed", 0),
       integer_parameter("threshold", "1", "generation from which focus applies", 1),
       integer_parameter("n_gen_mark", "7", "regulates the convergence of the std", 1),
       integer_parameter("evalstop", "100000", "stagnation limit in evaluations", 1),
       real_parameter("focus", "0", "focus on the best solution", 0),
       choice_parameter("memory", "true", "keep the archive across generations",
                        {"true", "false"})},
      [](const ParameterValues& v, unsigned seed, std::size_t) {
        return batched(pagmo::maco(1u, static_cast<unsigned>(v.integer("ker")), v.real("q"),
                                   static_cast<unsigned>(v.integer("threshold")),
                                   static_cast<unsigned>(v.integer("n_gen_mark")),
                                   static_cast<unsigned>(v.integer("evalstop")), v.real("focus"),
                                   v.text("memory") == "true", seed));
      },
      [](const ParameterValues& v, const AlgorithmContext& c) {
        require(c.population >= static_cast<std::size_t>(v.integer("ker")), v, c.population,
                "at least ker = " + std::to_string(v.integer("ker")));
      }));
  registry.add(pagmo_type(
      "pagmo-ihs", "pagmo2's improved harmony search (one evaluation per iteration)",
      {real_parameter("phmcr", "0.85", "chance of drawing from the harmony memory", 0, 1),
       real_parameter("ppar_min", "0.35", "least pitch adjustment rate", 0, 1),
       real_parameter("ppar_max", "0.99", "largest pitch adjustment rate", 0, 1),
       real_parameter("bw_min", "1e-05", "least distance bandwidth", 0),
       real_parameter("bw_max", "1", "largest distance bandwidth", 0)},
      [](const ParameterValues& v, unsigned seed, std::size_t iterations) {
        return pagmo::algorithm(pagmo::ihs(static_cast<unsigned>(iterations), v.real("phmcr"),
                                           v.real("ppar_min"), v.real("ppar_max"), v.real("bw_min"),
                                           v.real("bw_max"), seed));
      },
      [](const ParameterValues& v, const AlgorithmContext& c) {
        require(c.population >= 1, v, c.population, "at least 1");
        if (v.real("ppar_min") > v.real("ppar_max") || v.real("bw_min") > v.real("bw_max")) {
          throw InvalidArgument(v.owner() +
                                ": ppar_min <= ppar_max and bw_min <= bw_max are "
                                "expected");
        }
      },
      true));
}

}  // namespace moshape

namespace {

void register_pagmo(moshape::Registries& registries) {
  moshape::register_pagmo_algorithms(registries.algorithms);
}

}  // namespace

MOSHAPE_PLUGIN(register_pagmo)
