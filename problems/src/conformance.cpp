#include <moshape/problems/conformance.hpp>

#include <algorithm>
#include <cmath>

#include <moshape/core/random.hpp>

namespace moshape {
namespace {

bool same(const Evaluation& a, const Evaluation& b) {
  return a.objectives == b.objectives && a.behaviour.rows() == b.behaviour.rows() &&
         a.behaviour.cols() == b.behaviour.cols() && a.behaviour == b.behaviour;
}

void check_evaluations(const Problem& problem, const std::vector<Vector>& genomes,
                       const std::vector<Evaluation>& evaluations,
                       std::vector<std::string>& failures) {
  if (problem.objective_names().size() != problem.objective_count()) {
    failures.push_back(std::to_string(problem.objective_names().size()) + " objective names for " +
                       std::to_string(problem.objective_count()) + " objectives");
  }
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    const Evaluation& e = evaluations[i];
    if (!e.objectives.allFinite()) {
      failures.push_back("sample " + std::to_string(i) + ": an objective is not finite");
    }
    if (e.behaviour.size() == 0 || e.behaviour.cols() != evaluations.front().behaviour.cols()) {
      failures.push_back("sample " + std::to_string(i) +
                         ": the behaviour is empty or has another number of columns than "
                         "sample 0's");
    }
    if (!same(problem.evaluate(genomes[i]), e)) {
      failures.push_back("sample " + std::to_string(i) +
                         ": evaluating it twice gave different results (evaluation must be "
                         "pure)");
    }
  }
  const std::vector<Evaluation> batch = problem.evaluate_batch(genomes);
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    if (!same(batch[i], evaluations[i])) {
      failures.push_back("sample " + std::to_string(i) +
                         ": evaluate_batch() differs from evaluate()");
      break;
    }
  }
}

void check_hooks(const ProblemDomain& domain, const Problem& problem,
                 const std::vector<Vector>& genomes, const std::vector<Evaluation>& evaluations,
                 std::vector<std::string>& failures) {
  if (domain.default_reference_point) {
    const std::vector<double> reference = domain.default_reference_point(problem);
    bool finite = true;
    for (double value : reference)
      finite = finite && std::isfinite(value);
    if (reference.size() != problem.objective_count() || !finite) {
      failures.push_back("default_reference_point: expected " +
                         std::to_string(problem.objective_count()) + " finite values, got " +
                         std::to_string(reference.size()));
    }
  }
  if (domain.agent_blocks) {
    std::size_t end = 0;
    for (const IndexRange& block : domain.agent_blocks(problem)) {
      if (block.begin < end || block.end <= block.begin ||
          block.end > static_cast<std::size_t>(problem.dimension())) {
        failures.push_back("agent_blocks: block [" + std::to_string(block.begin) + ", " +
                           std::to_string(block.end) +
                           ") is empty, overlaps the previous one or leaves the genome");
        break;
      }
      end = block.end;
    }
  }
  if (domain.descriptors) {
    for (const BehaviourDescriptor& d : domain.descriptors(problem)) {
      const auto size = static_cast<Eigen::Index>(d.components.size());
      if (d.name.empty() || size == 0 || d.lower.size() != size || d.upper.size() != size ||
          !d.lower.allFinite() || !d.upper.allFinite() ||
          (d.lower.array() > d.upper.array()).any() || !d.describe) {
        failures.push_back("descriptor '" + d.name +
                           "': expected a name, components, finite bounds lower <= upper of "
                           "their length and a describe function");
        continue;
      }
      for (std::size_t i = 0; i < genomes.size(); ++i) {
        const Vector value = d.describe(genomes[i], evaluations[i]);
        if (value.size() != size || !value.allFinite()) {
          failures.push_back("descriptor '" + d.name + "': sample " + std::to_string(i) +
                             " gives " + std::to_string(value.size()) + " values; expected " +
                             std::to_string(size) + " finite ones");
          break;
        }
      }
    }
  }
  if (domain.extra_outputs) {
    const std::vector<std::size_t> front = {0};
    for (const bool archive : {false, true}) {
      for (const RunFile& file : domain.extra_outputs(problem, {genomes, front, archive})) {
        if (file.name.empty() || file.name.find('/') != std::string::npos) {
          failures.push_back("extra_outputs: file name '" + file.name +
                             "' is empty or holds a directory");
        }
      }
    }
  }
}

}  // namespace

std::vector<std::string> check_problem_conformance(const ProblemDomain& domain,
                                                   const Problem& problem, std::size_t samples,
                                                   std::uint64_t seed) {
  std::vector<std::string> failures;
  const Bounds& bounds = problem.bounds();
  if (!bounds.lower.allFinite() || !bounds.upper.allFinite()) {
    failures.push_back("the bounds are not finite");
  }
  Engine engine = make_engine(seed);
  std::vector<Vector> genomes;
  std::vector<Evaluation> evaluations;
  for (std::size_t i = 0; i < std::max<std::size_t>(samples, 1); ++i) {
    genomes.push_back(problem.sample_initial(engine));  // checked against the bounds there
    evaluations.push_back(problem.evaluate(genomes.back()));
  }
  check_evaluations(problem, genomes, evaluations, failures);
  check_hooks(domain, problem, genomes, evaluations, failures);
  return failures;
}

}  // namespace moshape
