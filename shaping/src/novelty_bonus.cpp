// Shaping rule "novelty-bonus" (Lehman & Stanley style): every objective gets `weight` times the
// novelty of the individual's behaviour, its mean distance to the k nearest behaviours among
// the rest of the population and an archive of past behaviours. Behaviours are compared as
// flattened vectors, so a synthetic problem's one-row behaviour (its decision vector) works.
// An elitist algorithm shows its survivors again every generation: with the view's row
// identities, an individual is archived at most once and never counts its own archived copy
// (at distance 0) against itself. Rows without identities (a caller outside a run) are treated
// as new every call.
#include <algorithm>
#include <deque>
#include <limits>
#include <numeric>
#include <unordered_set>

#include <moshape/core/errors.hpp>
#include <moshape/shaping/builtin.hpp>
#include <moshape/shaping/state.hpp>

namespace moshape {
namespace {

using Descriptor = Eigen::RowVectorXd;
constexpr std::uint64_t unknown_id = std::numeric_limits<std::uint64_t>::max();

struct ArchivedBehaviour {
  Descriptor descriptor;
  std::uint64_t id = unknown_id;  // the individual it was taken from
};

Descriptor flatten(const SampleMatrix& behaviour) {
  return Eigen::Map<const Descriptor>(behaviour.data(), behaviour.size());
}

class NoveltyBonus final : public Shaper, public ShaperState {
 public:
  NoveltyBonus(std::string spec, int k, double weight, std::size_t archive_size,
               std::size_t archive_add)
      : spec_(std::move(spec)),
        k_(k),
        weight_(weight),
        archive_size_(archive_size),
        archive_add_(archive_add) {}

  std::string spec() const override { return spec_; }

  ObjectiveMatrix shape(const PopulationView& population) override {
    const std::vector<Descriptor> descriptors = descriptors_of(population.behaviours);
    const std::vector<std::uint64_t> ids = ids_of(population);
    const Vector novelty = novelty_of(descriptors, ids);
    remember_most_novel(descriptors, ids, novelty);
    ObjectiveMatrix shaped = population.raw;
    if (weight_ != 0.0) shaped.colwise() -= weight_ * novelty;
    return shaped;
  }

  std::unique_ptr<Shaper> clone() const override { return std::make_unique<NoveltyBonus>(*this); }

  // Novelty is measured against the rest of the population and the archive.
  ShaperScope scope() const override { return {.population = true, .progress = false}; }

  // All it remembers: the archive (behaviours and whose they were, oldest first) and which
  // individuals of the last population were archived.
  void save_state(BinaryWriter& out) const override {
    out.u64(archive_.size());
    for (const ArchivedBehaviour& past : archive_) {
      out.vector(past.descriptor.transpose());
      out.u64(past.id);
    }
    out.u64s(std::vector<std::uint64_t>(archived_.begin(), archived_.end()));
  }
  void restore_state(BinaryReader& in) override {
    std::deque<ArchivedBehaviour> archive;
    const std::uint64_t size = in.u64();
    if (size > archive_size_) {
      in.fail("novelty-bonus archive of " + std::to_string(size) + " behaviours; this rule keeps " +
              std::to_string(archive_size_));
    }
    for (std::uint64_t i = 0; i < size; ++i) {
      ArchivedBehaviour past;
      past.descriptor = in.vector().transpose();
      past.id = in.u64();
      archive.push_back(std::move(past));
    }
    const std::vector<std::uint64_t> archived = in.u64s();
    archive_ = std::move(archive);
    archived_ = std::unordered_set<std::uint64_t>(archived.begin(), archived.end());
  }

 private:
  std::vector<Descriptor> descriptors_of(const std::vector<SampleMatrix>& behaviours) const {
    std::vector<Descriptor> descriptors;
    descriptors.reserve(behaviours.size());
    for (const SampleMatrix& behaviour : behaviours) {
      descriptors.push_back(flatten(behaviour));
      const Eigen::Index size = descriptors.back().size();
      const Eigen::Index expected =
          archive_.empty() ? descriptors.front().size() : archive_.front().descriptor.size();
      if (size != expected) {
        throw InvalidArgument("novelty-bonus: behaviours must all have the same size; got " +
                              std::to_string(size) + " values, expected " +
                              std::to_string(expected));
      }
    }
    return descriptors;
  }

  static std::vector<std::uint64_t> ids_of(const PopulationView& population) {
    if (population.ids.size() == population.behaviours.size())
      return {population.ids.begin(), population.ids.end()};
    return std::vector<std::uint64_t>(population.behaviours.size(), unknown_id);
  }

  // Mean distance to the k nearest other behaviours (population, and the archive but for the
  // individual's own archived copy); fewer when the pool holds fewer than k.
  Vector novelty_of(const std::vector<Descriptor>& descriptors,
                    const std::vector<std::uint64_t>& ids) const {
    const std::size_t n = descriptors.size();
    Vector novelty = Vector::Zero(static_cast<Eigen::Index>(n));
    std::vector<double> distances;
    for (std::size_t i = 0; i < n; ++i) {
      distances.clear();
      for (std::size_t j = 0; j < n; ++j) {
        if (j != i) distances.push_back((descriptors[i] - descriptors[j]).norm());
      }
      for (const ArchivedBehaviour& past : archive_) {
        if (ids[i] != unknown_id && past.id == ids[i]) continue;
        distances.push_back((descriptors[i] - past.descriptor).norm());
      }
      const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(k_), distances.size());
      if (k == 0) continue;
      std::nth_element(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(k - 1),
                       distances.end());
      novelty[static_cast<Eigen::Index>(i)] =
          std::accumulate(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(k),
                          0.0) /
          static_cast<double>(k);
    }
    return novelty;
  }

  // The archive keeps the most novel behaviours of each call among individuals not archived
  // before (ties broken by index, so the result is deterministic), dropping the oldest when
  // full. Only identities still in the population are remembered as archived: one that left
  // it never comes back.
  void remember_most_novel(const std::vector<Descriptor>& descriptors,
                           const std::vector<std::uint64_t>& ids, const Vector& novelty) {
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < descriptors.size(); ++i) {
      if (ids[i] == unknown_id || !archived_.count(ids[i])) order.push_back(i);
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return novelty[static_cast<Eigen::Index>(a)] > novelty[static_cast<Eigen::Index>(b)];
    });
    const std::size_t count = std::min(archive_add_, order.size());
    const bool identified =
        std::any_of(ids.begin(), ids.end(), [](std::uint64_t id) { return id != unknown_id; });
    if (identified) {  // a view without identities (a refinement's probe) forgets nothing
      std::unordered_set<std::uint64_t> still_here;
      for (const std::uint64_t id : ids) {
        if (archived_.count(id)) still_here.insert(id);
      }
      archived_ = std::move(still_here);
    }
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t row = order[i];
      archive_.push_back({descriptors[row], ids[row]});
      if (ids[row] != unknown_id) archived_.insert(ids[row]);
      if (archive_.size() > archive_size_) archive_.pop_front();
    }
  }

  std::string spec_;
  int k_;
  double weight_;
  std::size_t archive_size_;
  std::size_t archive_add_;
  std::deque<ArchivedBehaviour> archive_;
  std::unordered_set<std::uint64_t> archived_;  // of the last population's identities
};

}  // namespace

void register_novelty_bonus(ShaperRegistry& registry) {
  registry.add(
      {"novelty-bonus",
       "every objective + weight * mean distance to the k nearest behaviours (population and "
       "archive)",
       {
           integer_parameter("k", "15", "number of nearest behaviours averaged", 1),
           real_parameter("weight", "0.1", "weight of the novelty bonus", 0),
           integer_parameter("archive", "500",
                             "most behaviours the archive keeps (oldest first out)", 0),
           integer_parameter("add", "2", "most novel behaviours archived per generation", 0),
       },
       [](const ShaperParameters& p) {
         return std::make_unique<NoveltyBonus>(p.canonical_spec(), p.integer("k"), p.real("weight"),
                                               static_cast<std::size_t>(p.integer("archive")),
                                               static_cast<std::size_t>(p.integer("add")));
       }});
}

}  // namespace moshape
