// The shaper conformance check finds rules that break what they declare: their scope, their
// metrics, their published entropies.
#include <moshape/shaping/conformance.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace moshape {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

// Selection sees the raw objectives plus what `extra` adds; it claims `scope`.
class Claiming final : public Shaper {
 public:
  enum class Lie { none, population, progress, metric, entropy };
  explicit Claiming(Lie lie) : lie_(lie) {}
  std::string spec() const override { return "claiming"; }
  ObjectiveMatrix shape(const PopulationView& view) override {
    ObjectiveMatrix shaped = view.raw;
    if (lie_ == Lie::population) shaped.array() -= view.raw.mean();  // uses the others
    if (lie_ == Lie::progress) shaped.array() -= view.progress;
    published_.values = Vector::Constant(view.raw.rows(), lie_ == Lie::entropy ? 1.0 : 0.0);
    if (lie_ != Lie::entropy) {
      for (std::size_t i = 0; i < view.behaviours.size(); ++i)
        published_.values[static_cast<Eigen::Index>(i)] = knn_entropy(view.behaviours[i]);
    }
    return shaped;
  }
  std::unique_ptr<Shaper> clone() const override { return std::make_unique<Claiming>(*this); }
  ShaperScope scope() const override { return {.population = false, .progress = false}; }
  std::vector<MetricSpec> metrics() const override {
    return {{"claimed", "a declared value", Better::lower}};
  }
  MetricValues metric_values() const override {
    if (lie_ == Lie::metric) return {{"claimed", 1.0}, {"undeclared", 2.0}};
    return {{"claimed", 1.0}};
  }
  const PublishedEntropies* published_entropies() const override { return &published_; }

 private:
  Lie lie_;
  PublishedEntropies published_;
};

std::vector<std::string> problems_of(Claiming::Lie lie) {
  return check_shaper_conformance(Claiming(lie), make_conformance_population());
}

TEST(ShaperConformance, AnHonestRuleConforms) {
  EXPECT_THAT(problems_of(Claiming::Lie::none), IsEmpty());
}

TEST(ShaperConformance, FindsAScopeTheOutputsBreak) {
  EXPECT_THAT(problems_of(Claiming::Lie::population),
              Contains(HasSubstr("shaper 'claiming' says it needs no population, but individual 0 "
                                 "alone is shaped differently")));
  EXPECT_THAT(problems_of(Claiming::Lie::progress),
              Contains(HasSubstr("says it does not read the run's progress, but its output "
                                 "changes with it")));
}

TEST(ShaperConformance, FindsUndeclaredMetricsAndWrongEntropies) {
  EXPECT_THAT(problems_of(Claiming::Lie::metric),
              Contains("shaper 'claiming' gave a value of metric 'undeclared' it does not "
                       "declare"));
  EXPECT_THAT(problems_of(Claiming::Lie::entropy),
              Contains("shaper 'claiming' published an entropy of individual 0 that "
                       "knn_entropy() does not give"));
}

}  // namespace
}  // namespace moshape
