// Shaping rule "entropy-bonus" (the paper's): every objective gets beta times the kNN entropy
// of the individual's behaviour, in the objective's own sense, so more diverse behaviour always
// looks better to selection. Internally objectives are minimised, so the bonus is subtracted.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <utility>

#include <moshape/shaping/builtin.hpp>
#include <moshape/shaping/entropy_parameters.hpp>
#include <moshape/shaping/state.hpp>

namespace moshape {
namespace {

enum class BetaSchedule { constant, linear };

// Entropies of the behaviours of the previous shape() call, keyed by exact content. Survivors
// of an elitist algorithm come back every generation with unchanged behaviours, so about half
// of a generation's estimates are looked up instead of recomputed. The estimate is a
// deterministic function of the samples, so a hit returns exactly the recomputed value; keys
// compare every byte (a hash only picks the bucket). Only the last call's behaviours are kept,
// so the size is bounded by the population.
class EntropyCache {
 public:
  Vector entropies(const std::vector<SampleMatrix>& behaviours, const EntropySettings& settings,
                   EntropyWorkspace& workspace) {
    Vector out(static_cast<Eigen::Index>(behaviours.size()));
    std::unordered_multimap<std::uint64_t, Entry> next;
    next.reserve(behaviours.size());
    for (std::size_t i = 0; i < behaviours.size(); ++i) {
      const SampleMatrix& samples = behaviours[i];
      const std::uint64_t key = hash(samples);
      double value = 0.0;
      if (!find(next, key, samples, value)) {
        auto [first, last] = previous_.equal_range(key);
        auto hit = std::find_if(first, last,
                                [&](const auto& e) { return same(e.second.samples, samples); });
        if (hit != last) {
          value = hit->second.entropy;
          next.insert(previous_.extract(hit));  // moves the node: no copy, no allocation
        } else {
          value = workspace.estimate(samples, settings);
          next.emplace(key, Entry{samples, value});
        }
      }
      out[static_cast<Eigen::Index>(i)] = value;
    }
    previous_ = std::move(next);
    return out;
  }

 private:
  struct Entry {
    SampleMatrix samples;
    double entropy;
  };
  using Map = std::unordered_multimap<std::uint64_t, Entry>;

  static bool same(const SampleMatrix& a, const SampleMatrix& b) {
    return a.rows() == b.rows() && a.cols() == b.cols() &&
           std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) ==
               0;
  }
  static bool find(const Map& map, std::uint64_t key, const SampleMatrix& samples, double& value) {
    auto [first, last] = map.equal_range(key);
    for (auto it = first; it != last; ++it) {
      if (same(it->second.samples, samples)) {
        value = it->second.entropy;
        return true;
      }
    }
    return false;
  }
  // Picks the bucket only (every hit compares all bytes): a multiply-xorshift mix over the shape
  // and the raw bits of sixteen coordinates spread over the matrix, including the last, where
  // trajectories that start alike have parted.
  static std::uint64_t hash(const SampleMatrix& samples) {
    constexpr std::uint64_t multiplier = 0xff51afd7ed558ccdULL;
    constexpr std::size_t picks = 16;
    std::uint64_t h = 0x9e3779b97f4a7c15ULL ^ static_cast<std::uint64_t>(samples.rows());
    h = (h ^ static_cast<std::uint64_t>(samples.cols())) * multiplier;
    const double* data = samples.data();
    const auto size = static_cast<std::size_t>(samples.size());
    for (std::size_t p = 0; p < picks && size > 0; ++p) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, data + (size - 1) - p * (size - 1) / (picks - 1), sizeof bits);
      h = (h ^ bits) * multiplier;
      h ^= h >> 29;
    }
    return h ^ (h >> 32);
  }

  Map previous_;
};

class EntropyBonus final : public Shaper, public StatelessShaper {
 public:
  EntropyBonus(std::string spec, double beta, BetaSchedule schedule, EntropySettings settings)
      : spec_(std::move(spec)), beta_(beta), schedule_(schedule), settings_(settings) {
    published_.settings = settings_;
  }

  std::string spec() const override { return spec_; }

  ObjectiveMatrix shape(const PopulationView& population) override {
    const double beta =
        schedule_ == BetaSchedule::linear ? beta_ * (1.0 - population.progress) : beta_;
    // beta = 0 must equal "none" exactly, even where an entropy would be infinite.
    published_.values.resize(0);
    if (beta == 0.0) return population.raw;
    published_.values = cache_.entropies(population.behaviours, settings_, workspace_);
    ObjectiveMatrix shaped = population.raw;
    shaped.colwise() -= beta * published_.values;
    return shaped;
  }

  // The cache is copied with the rest of the state; it never changes an output.
  std::unique_ptr<Shaper> clone() const override { return std::make_unique<EntropyBonus>(*this); }

  // An individual's bonus is its own behaviour's entropy; a schedule also reads the progress.
  ShaperScope scope() const override {
    return {.population = false, .progress = schedule_ == BetaSchedule::linear};
  }
  // Null when the last call estimated nothing (beta was 0).
  const PublishedEntropies* published_entropies() const override {
    return published_.values.size() == 0 ? nullptr : &published_;
  }

 private:
  std::string spec_;
  double beta_;
  BetaSchedule schedule_;
  EntropySettings settings_;
  EntropyWorkspace workspace_;
  EntropyCache cache_;
  PublishedEntropies published_;  // of the last shape() call
};

}  // namespace

void register_entropy_bonus(ShaperRegistry& registry) {
  std::vector<ParameterSpec> parameters = {
      real_parameter("beta", "0.05", "weight of the entropy bonus", 0),
      choice_parameter("schedule", "constant",
                       "beta over the run: constant, or linear decay to 0 at the end",
                       {"constant", "linear"}),
  };
  for (ParameterSpec& p : entropy_parameter_specs())
    parameters.push_back(std::move(p));
  registry.add(
      {"entropy-bonus", "the paper's rule: every objective + beta * kNN entropy of the behaviour",
       std::move(parameters), [](const ShaperParameters& p) {
         const BetaSchedule schedule =
             p.choice("schedule") == "linear" ? BetaSchedule::linear : BetaSchedule::constant;
         return std::make_unique<EntropyBonus>(p.canonical_spec(), p.real("beta"), schedule,
                                               entropy_settings_from(p));
       }});
}

}  // namespace moshape
