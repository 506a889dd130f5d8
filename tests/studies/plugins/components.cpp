// A plug-in adding an algorithm and a problem (MOSHAPE_PLUGIN), as a user would write them
// against an installed moshape: the registry, study and report tests run both from this .so.
//   random-search:restart=R  keeps the non-dominated members (by the shaped objectives) of
//                            everything it evaluated, up to the population size; each offspring
//                            is an archive member mutated by the run's mutation, or with
//                            probability R a fresh sample_initial() genome.
//                            It declares the metric archive_fill (its archive's share of the
//                            population size).
//   two-spheres:variables=N  f1 = |x - 0|^2, f2 = |x - 1|^2 on [-1, 2]^N, minimised.
//   duplicate-share          selection sees the raw objectives; it declares the metric
//                            duplicate_share (the share of a shaped population's rows whose
//                            objectives repeat an earlier row's).

#include <chrono>
#include <limits>
#include <set>

#include <moshape/algorithms/evaluation.hpp>
#include <moshape/core/hypervolume.hpp>
#include <moshape/core/pareto.hpp>
#include <moshape/core/text.hpp>
#include <moshape/runs/registries.hpp>
#include <moshape/shaping/state.hpp>

namespace {

using moshape::Vector;

class RandomSearch final : public moshape::Algorithm {
 public:
  RandomSearch(double restart, moshape::AlgorithmContext context)
      : restart_(restart), context_(std::move(context)) {}

  std::string description() const override {
    return "random-search:population=" + std::to_string(context_.population) +
           ",restart=" + moshape::shortest_text(restart_);
  }

  std::vector<moshape::MetricSpec> metrics() const override {
    return {
        {"archive_fill", "the archive's size over the population size", moshape::Better::higher}};
  }

  moshape::RunResult run(const moshape::Problem& problem, const moshape::Shaper& prototype,
                         const moshape::RunLimits& limits, std::uint64_t seed,
                         const moshape::Observer& observer) const override {
    const auto start = std::chrono::steady_clock::now();
    moshape::Engine engine = moshape::make_engine(seed);
    const moshape::PopulationEvaluator evaluator(problem, context_.threads);
    const std::unique_ptr<moshape::Shaper> shaper = prototype.clone();
    const std::size_t n = context_.population;
    std::vector<Vector> genomes;
    for (std::size_t i = 0; i < n; ++i)
      genomes.push_back(problem.sample_initial(engine));
    moshape::EvaluatedPopulation evaluated = evaluator.evaluate(genomes);
    std::size_t evaluations = n;
    std::size_t generation = 0;
    const auto observe = [&] {
      if (!observer) return;
      moshape::GenerationStats stats;
      stats.generation = generation;
      stats.evaluations = evaluations;
      const std::vector<std::size_t> front = moshape::non_dominated_indices(evaluated.raw);
      moshape::ObjectiveMatrix points(static_cast<Eigen::Index>(front.size()),
                                      evaluated.raw.cols());
      for (std::size_t i = 0; i < front.size(); ++i)
        points.row(static_cast<Eigen::Index>(i)) =
            evaluated.raw.row(static_cast<Eigen::Index>(front[i]));
      stats.front_size = front.size();
      stats.metrics["archive_fill"] = static_cast<double>(genomes.size()) / static_cast<double>(n);
      // An algorithm that implements run() reports the shaping rule's metrics itself.
      for (const auto& [name, value] : shaper->metric_values())
        stats.metrics[name] = value;
      stats.hypervolume = limits.reference_point.size() == 0
                              ? std::numeric_limits<double>::quiet_NaN()
                              : moshape::hypervolume(points, limits.reference_point);
      stats.seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      observer(stats);
    };
    observe();
    while ((limits.generations == 0 || generation < limits.generations) &&
           (limits.evaluations == 0 || evaluations + n <= limits.evaluations)) {
      ++generation;
      std::vector<Vector> offspring;
      for (std::size_t i = 0; i < n; ++i) {
        if (moshape::uniform01(engine) < restart_ || !context_.variation.mutation) {
          offspring.push_back(problem.sample_initial(engine));
        } else {
          Vector child = genomes[moshape::uniform_index(engine, genomes.size())];
          context_.variation.mutation->mutate(child, problem.bounds(), engine);
          offspring.push_back(std::move(child));
        }
      }
      const moshape::EvaluatedPopulation fresh = evaluator.evaluate(offspring);
      evaluations += n;
      // The archive and the offspring, shaped together; the non-dominated ones survive.
      moshape::EvaluatedPopulation merged;
      merged.raw.resize(evaluated.raw.rows() + fresh.raw.rows(), evaluated.raw.cols());
      merged.raw << evaluated.raw, fresh.raw;
      merged.behaviours = evaluated.behaviours;
      merged.behaviours.insert(merged.behaviours.end(), fresh.behaviours.begin(),
                               fresh.behaviours.end());
      std::vector<Vector> all = genomes;
      all.insert(all.end(), offspring.begin(), offspring.end());
      const double progress =
          limits.generations > 0 ? static_cast<double>(generation) / limits.generations : 0.0;
      const moshape::ObjectiveMatrix shaped =
          shaper->shape({merged.raw, merged.behaviours, problem.senses(), generation, progress});
      std::vector<std::size_t> keep = moshape::non_dominated_indices(shaped);
      if (keep.size() > n) keep.resize(n);
      genomes.clear();
      evaluated.behaviours.clear();
      evaluated.raw.resize(static_cast<Eigen::Index>(keep.size()), merged.raw.cols());
      for (std::size_t i = 0; i < keep.size(); ++i) {
        genomes.push_back(all[keep[i]]);
        evaluated.behaviours.push_back(merged.behaviours[keep[i]]);
        evaluated.raw.row(static_cast<Eigen::Index>(i)) =
            merged.raw.row(static_cast<Eigen::Index>(keep[i]));
      }
      observe();
    }
    moshape::RunResult result;
    result.genomes = genomes;
    result.objectives = evaluated.raw;
    result.behaviours = evaluated.behaviours;
    result.evaluations = evaluations;
    result.generations = generation;
    return result;
  }

 private:
  double restart_;
  moshape::AlgorithmContext context_;
};

class DuplicateShare final : public moshape::Shaper, public moshape::StatelessShaper {
 public:
  std::string spec() const override { return "duplicate-share"; }
  moshape::ObjectiveMatrix shape(const moshape::PopulationView& view) override {
    std::set<std::vector<double>> seen;
    std::size_t repeated = 0;
    for (Eigen::Index i = 0; i < view.raw.rows(); ++i) {
      const std::vector<double> row(view.raw.row(i).begin(), view.raw.row(i).end());
      if (!seen.insert(row).second) ++repeated;
    }
    share_ = view.raw.rows() == 0
                 ? 0.0
                 : static_cast<double>(repeated) / static_cast<double>(view.raw.rows());
    return view.raw;
  }
  std::unique_ptr<moshape::Shaper> clone() const override {
    return std::make_unique<DuplicateShare>(*this);
  }
  moshape::ShaperScope scope() const override { return {.population = true, .progress = false}; }
  std::vector<moshape::MetricSpec> metrics() const override {
    return {{"duplicate_share", "share of the shaped rows repeating an earlier row's objectives",
             moshape::Better::lower}};
  }
  moshape::MetricValues metric_values() const override { return {{"duplicate_share", share_}}; }

 private:
  double share_ = std::numeric_limits<double>::quiet_NaN();
};

struct TwoSpheres {
  int variables = 3;
  moshape::Bounds bounds() const {
    return {Vector::Constant(variables, -1.0), Vector::Constant(variables, 2.0)};
  }
  std::vector<moshape::Sense> senses() const {
    return {moshape::Sense::minimise, moshape::Sense::minimise};
  }
  std::string name() const { return "two-spheres"; }
  moshape::Evaluation evaluate(const Vector& x) const {
    moshape::Evaluation evaluation;
    evaluation.objectives = Vector(2);
    evaluation.objectives << x.squaredNorm(), (x.array() - 1.0).matrix().squaredNorm();
    evaluation.behaviour = x.transpose();
    return evaluation;
  }
};

// [tutorial:register]
void register_components(moshape::Registries& registries) {
  registries.algorithms.add(
      {"random-search",
       "archive of non-dominated samples; offspring mutate archive members",
       {moshape::real_parameter("restart", "0.1", "chance an offspring is a fresh sample", 0, 1)},
       [](const moshape::ParameterValues& values, const moshape::AlgorithmContext& context) {
         return std::make_unique<RandomSearch>(values.real("restart"), context);
       },
       false,
       {}});
  moshape::ProblemDomain spheres;
  spheres.name = "two-spheres";
  spheres.summary = "two shifted spheres, minimised";
  spheres.parameters = {moshape::integer_parameter("variables", "3", "decision variables", 1, 50)};
  spheres.make = [](const moshape::ProblemSource& source) -> moshape::Problem {
    return TwoSpheres{source.parameters.integer("variables")};
  };
  spheres.default_reference_point = [](const moshape::Problem& problem) {
    return std::vector<double>(problem.objective_count(), 4.0 * problem.dimension());
  };
  registries.problems.add(std::move(spheres));
  registries.shapers.add(
      {"duplicate-share",
       "the raw objectives; declares the metric duplicate_share",
       {},
       [](const moshape::ShaperParameters&) { return std::make_unique<DuplicateShare>(); }});
}

}  // namespace

MOSHAPE_PLUGIN(register_components)
// [tutorial:register]
