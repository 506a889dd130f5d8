// What a shaping rule sees of a run (PopulationView's genomes, row identities and ages) and
// what it can give back to it (published entropies that the logged entropy reuses).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <set>

#include <moshape/algorithms/nsga2.hpp>
#include <moshape/algorithms/spea2.hpp>
#include <moshape/core/entropy.hpp>
#include <moshape/problems/zdt.hpp>

#include "test_support.hpp"

namespace moshape {
namespace {

// One shape() call as the rule saw it.
struct SeenView {
  std::size_t generation;
  std::size_t rows;
  std::size_t genomes;
  std::vector<std::uint64_t> ids;
  std::vector<std::size_t> ages;
};

// Selection sees the raw objectives; every view is recorded into a log its clones share.
class RecordingShaper final : public Shaper {
 public:
  explicit RecordingShaper(std::shared_ptr<std::vector<SeenView>> log) : log_(std::move(log)) {}
  std::string spec() const override { return "recording"; }
  ObjectiveMatrix shape(const PopulationView& view) override {
    log_->push_back({view.generation,
                     static_cast<std::size_t>(view.raw.rows()),
                     view.genomes.size(),
                     {view.ids.begin(), view.ids.end()},
                     {view.ages.begin(), view.ages.end()}});
    return view.raw;
  }
  std::unique_ptr<Shaper> clone() const override { return std::make_unique<RecordingShaper>(log_); }

 private:
  std::shared_ptr<std::vector<SeenView>> log_;
};

RunLimits generations(std::size_t count) {
  RunLimits limits;
  limits.generations = count;
  return limits;
}

const Problem& zdt1() {
  static const Problem problem{ZdtProblem(ZdtFunction::zdt1, 6)};
  return problem;
}

TEST(ShapingView, Nsga2ShowsGenomesIdentitiesAndAges) {
  auto log = std::make_shared<std::vector<SeenView>>();
  Nsga2Settings settings;
  settings.population = 10;
  Nsga2(settings).run(zdt1(), RecordingShaper(log), generations(6), 3);
  ASSERT_EQ(log->size(), 7u);  // generation 0, then one merged population per generation
  const SeenView& first = log->front();
  EXPECT_EQ(first.rows, 10u);
  EXPECT_EQ(first.genomes, 10u);
  EXPECT_EQ(first.ids, (std::vector<std::uint64_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(first.ages, std::vector<std::size_t>(10, 0));
  std::set<std::uint64_t> previous(first.ids.begin(), first.ids.end());
  for (std::size_t g = 1; g < log->size(); ++g) {
    const SeenView& view = (*log)[g];
    ASSERT_EQ(view.rows, 20u);
    EXPECT_EQ(view.genomes, 20u);
    ASSERT_EQ(view.ids.size(), 20u);
    ASSERT_EQ(view.ages.size(), 20u);
    for (std::size_t i = 0; i < 20; ++i) {
      // The first ten are the survivors of the last view, the rest this generation's offspring.
      if (i < 10) {
        EXPECT_TRUE(previous.count(view.ids[i])) << "generation " << g << ", row " << i;
        EXPECT_GE(view.ages[i], 1u);
      } else {
        EXPECT_EQ(view.ids[i], 10 * g + (i - 10)) << "offspring are numbered in order";
        EXPECT_EQ(view.ages[i], 0u);
      }
    }
    previous = std::set<std::uint64_t>(view.ids.begin(), view.ids.end());
  }
  // An individual born in generation b is g - b generations old in generation g.
  const SeenView& last = log->back();
  for (std::size_t i = 0; i < 10; ++i) {
    const std::size_t born = last.ids[i] < 10 ? 0 : (last.ids[i] - 10) / 10 + 1;
    EXPECT_EQ(last.ages[i], 6 - born) << "id " << last.ids[i];
  }
}

TEST(ShapingView, Spea2ShowsTheArchiveAsSurvivors) {
  auto log = std::make_shared<std::vector<SeenView>>();
  Spea2Settings settings;
  settings.population = 8;
  Spea2(settings).run(zdt1(), RecordingShaper(log), generations(4), 5);
  ASSERT_EQ(log->size(), 5u);
  for (std::size_t g = 1; g < log->size(); ++g) {
    const SeenView& view = (*log)[g];
    EXPECT_EQ(view.genomes, view.rows);
    // Candidates are the offspring (new, age 0) then the archive (older).
    for (std::size_t i = 0; i < view.rows; ++i)
      EXPECT_EQ(view.ages[i] == 0, i < 8) << "generation " << g << ", row " << i;
  }
}

// Publishes `value` as every individual's entropy, made with `settings`.
class PublishingShaper final : public Shaper {
 public:
  PublishingShaper(double value, EntropySettings settings) : value_(value) {
    published_.settings = settings;
  }
  std::string spec() const override { return "publishing"; }
  ObjectiveMatrix shape(const PopulationView& view) override {
    published_.values = Vector::Constant(view.raw.rows(), value_);
    return view.raw;
  }
  std::unique_ptr<Shaper> clone() const override {
    return std::make_unique<PublishingShaper>(*this);
  }
  const PublishedEntropies* published_entropies() const override { return &published_; }

 private:
  double value_;
  PublishedEntropies published_;
};

std::vector<double> logged_entropies(const Shaper& shaper) {
  RunLimits limits = generations(3);
  limits.behaviour_entropy = 1;
  std::vector<double> entropies;
  Nsga2Settings settings;
  settings.population = 6;
  // Behaviours of ten identical samples: their true proxy entropy is log(floor).
  Nsga2(settings).run(Problem(testing_support::StalledZdt1{}), shaper, limits, 1,
                      [&](const GenerationStats& g) { entropies.push_back(g.entropy); });
  return entropies;
}

TEST(ShapingView, TheLoggedEntropyReusesPublishedEstimatesOfTheLoggedSettings) {
  // The run takes the rule's word for it: no second estimate is made.
  EXPECT_EQ(logged_entropies(PublishingShaper(42.0, EntropySettings{})),
            std::vector<double>(4, 42.0));
  // Estimates of other settings (k = 3) are not what the log shows, so it estimates its own.
  EntropySettings other;
  other.k = 3;
  const double own = knn_entropy(SampleMatrix::Zero(10, 2));
  EXPECT_EQ(logged_entropies(PublishingShaper(42.0, other)), std::vector<double>(4, own));
}

TEST(ShapingView, ARuleThatSaysNothingClaimsTheWholePopulationAndTheProgress) {
  const ShaperScope scope = testing_support::IdentityShaper().scope();
  EXPECT_TRUE(scope.population);
  EXPECT_TRUE(scope.progress);
  EXPECT_EQ(testing_support::IdentityShaper().published_entropies(), nullptr);
  EXPECT_TRUE(testing_support::IdentityShaper().metrics().empty());
}

}  // namespace
}  // namespace moshape
