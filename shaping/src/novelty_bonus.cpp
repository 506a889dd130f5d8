// Shaping rule "novelty-bonus" (Lehman & Stanley style): every objective gets `weight` times the
// novelty of the individual's behaviour, its mean distance to the k nearest behaviours among
// the rest of the population and an archive of past behaviours. Behaviours are compared as
// flattened vectors, so a synthetic problem's one-row behaviour (its decision vector) works.
// An elitist algorithm shows its survivors again every generation: with the view's row
// identities, an individual is archived at most once and never counts its own archived copy
// (at distance 0) against itself. Rows without identities (a caller outside a run) are treated
// as new every call.
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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
  std::uint64_t serial = 0;       // the order it was archived in (DistanceCache's columns)
};

double distance(const Descriptor& a, const Descriptor& b) {
  return (a - b).norm();
}

// The distances from `a` to four descriptors at once, each the same to the bit as distance()
// (which is symmetric to the bit: a - b and b - a have the same squares). Eigen sums the squares,
// at SSE2, in packets of two with two accumulators (elements 4t, 4t + 1 in one, 4t + 2, 4t + 3
// in the other), adds them, then a last packet, the two lanes, and an odd last element. Here
// `a` is read once for four distances, and four sums run side by side. Where Eigen would sum
// otherwise (another SIMD width, fewer than four values), each is distance() itself.
void four_distances(const Descriptor& a, const Descriptor* const b[4], double out[4]) {
  const Eigen::Index size = a.size();
#if defined(__SSE2__) && !defined(__AVX__)
  if (size >= 4) {
    const double* x = a.data();
    const double* y[4] = {b[0]->data(), b[1]->data(), b[2]->data(), b[3]->data()};
    const auto square = [](const double* u, const double* v, Eigen::Index at) {
      const __m128d d = _mm_sub_pd(_mm_loadu_pd(u + at), _mm_loadu_pd(v + at));
      return _mm_mul_pd(d, d);
    };
    __m128d first[4];
    __m128d second[4];
    for (int t = 0; t < 4; ++t) {
      first[t] = square(x, y[t], 0);
      second[t] = square(x, y[t], 2);
    }
    const Eigen::Index pairs = (size / 2) * 2;
    const Eigen::Index quads = (size / 4) * 4;
    for (Eigen::Index at = 4; at < quads; at += 4) {
      for (int t = 0; t < 4; ++t) {
        first[t] = _mm_add_pd(first[t], square(x, y[t], at));
        second[t] = _mm_add_pd(second[t], square(x, y[t], at + 2));
      }
    }
    for (int t = 0; t < 4; ++t) {
      __m128d sum = _mm_add_pd(first[t], second[t]);
      if (pairs > quads) sum = _mm_add_pd(sum, square(x, y[t], quads));
      double total = _mm_cvtsd_f64(_mm_add_sd(sum, _mm_unpackhi_pd(sum, sum)));
      for (Eigen::Index at = pairs; at < size; ++at) {
        const double d = x[at] - y[t][at];
        total += d * d;
      }
      out[t] = std::sqrt(total);
    }
    return;
  }
#endif
  for (int t = 0; t < 4; ++t)
    out[t] = distance(a, *b[t]);
}

// The distances one call measured, for the next: an elitist algorithm shows its survivors again,
// and the archive changes by a few entries a call, so most of a call's distances were measured
// by the one before. A distance is a function of its two descriptors alone, so a kept one is the
// same to the bit as measuring it again. Rows are the last call's individuals (by identity, with
// their descriptors, which a reuse checks); columns its archive entries (by serial).
struct DistanceCache {
  std::vector<Descriptor> rows;                           // the last call's descriptors
  std::unordered_map<std::uint64_t, std::size_t> row_of;  // identity -> row (identified rows)
  std::vector<double> population;                         // rows x rows
  std::uint64_t first_serial = 0;                         // serial of column 0
  std::size_t columns = 0;                                // archive entries measured against
  std::vector<double> archive;                            // rows x columns

  // The last call's row of individual `id` with descriptor `descriptor`, or npos.
  std::size_t row(std::uint64_t id, const Descriptor& descriptor) const {
    if (id == unknown_id) return npos;
    const auto found = row_of.find(id);
    if (found == row_of.end() || rows[found->second] != descriptor) return npos;
    return found->second;
  }
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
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
      past.serial = i;
      archive.push_back(std::move(past));
    }
    const std::vector<std::uint64_t> archived = in.u64s();
    archive_ = std::move(archive);
    archived_ = std::unordered_set<std::uint64_t>(archived.begin(), archived.end());
    next_serial_ = size;
    cache_ = DistanceCache{};  // measurements are not state: the next call makes them again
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

  // This call's distances (DistanceCache): those the last call measured are kept, the others
  // measured now.
  DistanceCache measure(const std::vector<Descriptor>& descriptors,
                        const std::vector<std::uint64_t>& ids) const {
    const std::size_t n = descriptors.size();
    const std::size_t a = archive_.size();
    const std::uint64_t first_serial = archive_.empty() ? 0 : archive_.front().serial;
    // Where each individual and each archive entry was in the last call's measurements.
    std::vector<std::size_t> before(n);
    for (std::size_t i = 0; i < n; ++i)
      before[i] = cache_.row(ids[i], descriptors[i]);
    std::vector<std::size_t> column_before(a, DistanceCache::npos);
    for (std::size_t c = 0; c < a; ++c) {
      const std::uint64_t serial = archive_[c].serial;
      if (serial >= cache_.first_serial && serial - cache_.first_serial < cache_.columns)
        column_before[c] = static_cast<std::size_t>(serial - cache_.first_serial);
    }
    DistanceCache now;
    now.rows = descriptors;
    for (std::size_t i = 0; i < n; ++i) {
      if (ids[i] != unknown_id) now.row_of.emplace(ids[i], i);
    }
    now.population.assign(n * n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        const bool kept = before[i] != DistanceCache::npos && before[j] != DistanceCache::npos;
        const double d = kept ? cache_.population[before[i] * cache_.rows.size() + before[j]]
                              : distance(descriptors[i], descriptors[j]);
        now.population[i * n + j] = d;
        now.population[j * n + i] = d;
      }
    }
    now.first_serial = first_serial;
    now.columns = a;
    now.archive.resize(n * a);
    // Rows measured last call need only the new archive entries; the others need all, measured
    // four rows at a time so each entry is read from memory once per four rows, not per row.
    std::vector<std::size_t> fresh;
    for (std::size_t i = 0; i < n; ++i) {
      if (before[i] == DistanceCache::npos) {
        fresh.push_back(i);
        continue;
      }
      for (std::size_t c = 0; c < a; ++c) {
        now.archive[i * a + c] = column_before[c] != DistanceCache::npos
                                     ? cache_.archive[before[i] * cache_.columns + column_before[c]]
                                     : distance(descriptors[i], archive_[c].descriptor);
      }
    }
    std::size_t f = 0;
    for (; f + 4 <= fresh.size(); f += 4) {
      const Descriptor* const rows[4] = {&descriptors[fresh[f]], &descriptors[fresh[f + 1]],
                                         &descriptors[fresh[f + 2]], &descriptors[fresh[f + 3]]};
      double four[4];
      for (std::size_t c = 0; c < a; ++c) {
        four_distances(archive_[c].descriptor, rows, four);
        for (std::size_t t = 0; t < 4; ++t)
          now.archive[fresh[f + t] * a + c] = four[t];
      }
    }
    for (; f < fresh.size(); ++f) {
      for (std::size_t c = 0; c < a; ++c)
        now.archive[fresh[f] * a + c] = distance(descriptors[fresh[f]], archive_[c].descriptor);
    }
    return now;
  }

  // Mean distance to the k nearest other behaviours (population, and the archive but for the
  // individual's own archived copy); fewer when the pool holds fewer than k. Each row's
  // distances are listed in one fixed order (the population, then the archive), whichever were
  // measured now and whichever kept from the last call, so the k nearest are summed alike.
  Vector novelty_of(const std::vector<Descriptor>& descriptors,
                    const std::vector<std::uint64_t>& ids) {
    cache_ = measure(descriptors, ids);
    const std::size_t n = descriptors.size();
    const std::size_t a = archive_.size();
    Vector novelty = Vector::Zero(static_cast<Eigen::Index>(n));
    std::vector<double> distances;
    for (std::size_t i = 0; i < n; ++i) {
      distances.clear();
      for (std::size_t j = 0; j < n; ++j) {
        if (j != i) distances.push_back(cache_.population[i * n + j]);
      }
      for (std::size_t c = 0; c < a; ++c) {
        if (ids[i] != unknown_id && archive_[c].id == ids[i]) continue;
        distances.push_back(cache_.archive[i * a + c]);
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
      archive_.push_back({descriptors[row], ids[row], next_serial_++});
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
  std::uint64_t next_serial_ = 0;               // ArchivedBehaviour::serial of the next entry
  DistanceCache cache_;                         // the last call's distances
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
