// Escape rate: far POIs, per-POI payments recomputed by the rover library's reward rule, a
// trial's front read from trajectories.csv, and the Wilson interval.
#include <moshape/problems/rover/escape.hpp>
#include <moshape/statistics/statistics.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <moshape/core/errors.hpp>
#include <moshape/problems/rover/rover.hpp>
#include <moshape/reports/process.hpp>
#include <moshape/reports/report.hpp>
#include <moshape/runs/registries.hpp>
#include <moshape/runs/single_run.hpp>
#include <moshape/studies/study.hpp>

#include "studies/study_test_support.hpp"

#include "rover/scripted.hpp"

namespace moshape {
namespace {

namespace fs = std::filesystem;
using rover::testing::Route;
using rover::testing::scenario_path;
using rover::testing::team;

rover::RoverScenario exp1() {
  return rover::load_rover_scenario(scenario_path("exp1-wall.yaml"));
}

// The objectives as the per-POI payments add up: every POI into every objective holding it (the
// scenarios here have whole-episode objectives).
Vector objectives_from(const rover::RoverScenario& scenario, const std::vector<double>& paid) {
  Vector total = Vector::Zero(static_cast<Eigen::Index>(scenario.objectives.size()));
  for (std::size_t o = 0; o < scenario.objectives.size(); ++o)
    for (std::size_t p = 0; p < scenario.pois.size(); ++p)
      if (scenario.objective_includes(o, p)) total[static_cast<Eigen::Index>(o)] += paid[p];
  return total;
}

TEST(Escape, FarPoisAreThoseNamedFar) {
  EXPECT_THAT(far_pois(exp1()), ::testing::ElementsAre(2, 3));
  for (const char* file : {"exp1-wall-short.yaml", "exp1-wall-medium.yaml", "exp1-wall-long.yaml"})
    EXPECT_THAT(far_pois(rover::load_rover_scenario(scenario_path(file))),
                ::testing::ElementsAre(2, 3))
        << file;
  EXPECT_TRUE(far_pois(rover::load_rover_scenario(scenario_path("exp2-temporal.yaml"))).empty());
  rover::Poi poi;
  poi.name = "farther";
  EXPECT_TRUE(is_far_poi(poi));
  poi.name = "near-far";
  EXPECT_FALSE(is_far_poi(poi));
}

TEST(Escape, PoiPayoutsAddUpToTheEpisodesObjectives) {
  const rover::RoverScenario scenario = exp1();
  const rover::RoverWorld world(scenario);
  const std::vector<std::pair<Route, std::vector<bool>>> cases = {
      {Route{{{3, 12.5}}}, {true, false, false, false}},
      {Route{{{3, 7.5}}}, {false, true, false, false}},
      {Route{{{9.5, 19.2}, {10.5, 19.2}, {15, 12.5}}}, {false, false, true, false}},
      {Route{{{9.5, 0.8}, {10.5, 0.8}, {15, 7.5}}}, {false, false, false, true}},
      {Route{{{15, 12.5}}}, {false, false, false, false}},
  };
  for (const auto& [route, positive] : cases) {
    const rover::Rollout rollout = rover::simulate(world, team(route));
    const std::vector<double> paid = poi_payouts(scenario, rollout.positions);
    ASSERT_EQ(paid.size(), 4u);
    EXPECT_EQ(objectives_from(scenario, paid), rollout.objectives);
    for (std::size_t p = 0; p < 4; ++p)
      EXPECT_EQ(paid[p] > 0, positive[p]) << "POI " << p;
  }
  // A one-rover visit pays nothing: coupling 2.
  const rover::Rollout alone =
      rover::simulate(world, rover::testing::follow({Route{{{3, 12.5}}}, Route{{{3, 7.5}}}}));
  EXPECT_EQ(poi_payouts(scenario, alone.positions), std::vector<double>(4, 0.0));
  EXPECT_THAT([&] { poi_payouts(scenario, SampleMatrix::Zero(3, 4)); },
              ::testing::ThrowsMessage<InvalidArgument>(::testing::HasSubstr("expected 26 x 4")));
}

TEST(Escape, OneTimePoisAndWindowsFollowTheLibrary) {
  // Experiment 2: one-time POIs (each pays once), objectives over windows.
  const rover::RoverScenario scenario =
      rover::load_rover_scenario(scenario_path("exp2-temporal.yaml"));
  const rover::RoverWorld world(scenario);
  auto at = [&](const std::string& name) {
    for (const rover::Poi& poi : scenario.pois)
      if (poi.name == name) return poi.location;
    throw std::runtime_error(name);
  };
  const rover::Rollout rollout = rover::simulate(
      world, rover::testing::follow({Route{{at("inner-0"), at("inner-1"), at("outer-3")}},
                                     Route{{at("inner-3"), at("inner-2"), at("outer-3")}}}));
  const std::vector<double> paid = poi_payouts(scenario, rollout.positions);
  double total = 0;
  for (std::size_t p = 0; p < paid.size(); ++p) {
    EXPECT_TRUE(paid[p] == 0 || paid[p] == scenario.pois[p].reward) << scenario.pois[p].name;
    total += paid[p];
  }
  EXPECT_EQ(total, rollout.objectives[1]);  // the whole-episode objective
}

fs::path trial_directory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("moshape_escape_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_trajectories(const fs::path& dir, const std::vector<SampleMatrix>& paths) {
  std::ofstream out(dir / "trajectories.csv");
  out << std::setprecision(17) << "member,step,rover,x,y\n";
  for (std::size_t m = 0; m < paths.size(); ++m)
    for (Eigen::Index t = 0; t < paths[m].rows(); ++t)
      for (Eigen::Index r = 0; r < paths[m].cols() / 2; ++r)
        out << 2 * m << ',' << t << ',' << r << ',' << paths[m](t, 2 * r) << ','
            << paths[m](t, 2 * r + 1) << '\n';
}

TEST(Escape, ATrialEscapesWhenOneFrontMemberIsPaidByAFarPoi) {
  const rover::RoverScenario scenario = exp1();
  const rover::RoverWorld world(scenario);
  const SampleMatrix near = rover::simulate(world, team(Route{{{3, 12.5}}})).positions;
  const SampleMatrix far =
      rover::simulate(world, team(Route{{{9.5, 0.8}, {10.5, 0.8}, {15, 7.5}}})).positions;
  const fs::path stuck = trial_directory("stuck");
  write_trajectories(stuck, {near, near});
  const TrialEscape a = trial_escape(stuck.string(), scenario);
  EXPECT_EQ(a.members, 2u);
  EXPECT_EQ(a.escaped_members, 0u);
  EXPECT_FALSE(a.escaped());
  const fs::path escaped = trial_directory("escaped");
  write_trajectories(escaped, {near, far, near});
  const TrialEscape b = trial_escape(escaped.string(), scenario);
  EXPECT_EQ(b.members, 3u);
  EXPECT_EQ(b.escaped_members, 1u);
  EXPECT_TRUE(b.escaped());
  const std::vector<MemberPath> read =
      read_trajectories((escaped / "trajectories.csv").string(), 2);
  ASSERT_EQ(read.size(), 3u);
  EXPECT_EQ(read[1].member, 2u);
  EXPECT_EQ(read[1].positions, far);  // 17 digits: exact
  fs::remove_all(stuck);
  fs::remove_all(escaped);
}

TEST(Escape, EverythingATrialKeptIsJudgedFromFarPoisCsv) {
  const rover::RoverScenario scenario = exp1();
  const rover::RoverWorld world(scenario);
  const SampleMatrix near = rover::simulate(world, team(Route{{{3, 12.5}}})).positions;
  const SampleMatrix far =
      rover::simulate(world, team(Route{{{9.5, 0.8}, {10.5, 0.8}, {15, 7.5}}})).positions;
  const std::string csv = kept_far_pois_csv(scenario, {near, far, near}, {true, false, true});
  EXPECT_EQ(csv, "member,in_front,far_paid\n0,1,0\n1,0,1\n2,1,0\n");
  const fs::path dir = trial_directory("kept");
  std::ofstream(dir / "far-pois.csv") << csv;
  const TrialEscape kept = kept_escape(dir.string());
  EXPECT_EQ(kept.members, 3u);
  EXPECT_EQ(kept.escaped_members, 1u);  // kept, though not on the front
  std::ofstream(dir / "far-pois.csv") << "member,in_front,far_paid\n0,1,2\n";
  EXPECT_THAT([&] { kept_escape(dir.string()); },
              ::testing::ThrowsMessage<ParseError>(::testing::HasSubstr(
                  "far-pois.csv:2: expected member,in_front,far_paid with 0 or 1 flags")));
  fs::remove(dir / "far-pois.csv");
  EXPECT_THAT([&] { kept_escape(dir.string()); },
              ::testing::ThrowsMessage<InvalidArgument>(::testing::HasSubstr("cannot open")));
  fs::remove_all(dir);
}

TEST(Escape, RoverRunsRecordEveryKeptMemberAgainstTheFarPois) {
  for (const std::string& algorithm :
       {std::string("nsga2"), std::string("mome:cells=8,cvt_samples=400")}) {
    RunConfig config = RunConfig::rover_defaults(scenario_path("exp1-wall-short.yaml"));
    config.algorithm = algorithm;
    config.population = 8;
    config.generations = 4;
    const fs::path dir = trial_directory("run-" + algorithm.substr(0, 4));
    fs::remove_all(dir);
    const SingleRunOutcome outcome =
        run_into_directory(resolve_run(config, builtin_registries()), dir.string());
    const std::string csv = testing_support::slurp(dir / "far-pois.csv");
    const auto rows = static_cast<Eigen::Index>(std::count(csv.begin(), csv.end(), '\n')) - 1;
    EXPECT_EQ(rows, outcome.result.objectives.rows()) << algorithm;  // all it kept
    const TrialEscape front = trial_escape(
        dir.string(), rover::load_rover_scenario(scenario_path("exp1-wall-short.yaml")));
    std::size_t in_front = 0, front_far = 0;
    std::istringstream lines(csv);
    std::string line;
    std::getline(lines, line);
    while (std::getline(lines, line)) {
      in_front += line[line.size() - 3] == '1' ? 1 : 0;
      front_far += line[line.size() - 3] == '1' && line.back() == '1' ? 1 : 0;
    }
    EXPECT_EQ(in_front, front.members) << algorithm;
    EXPECT_EQ(front_far, front.escaped_members) << algorithm;
    EXPECT_LE(front.escaped_members, kept_escape(dir.string()).escaped_members);
    // An archive's every member has its path recorded, and far-pois.csv agrees with them.
    const bool archive = outcome.result.archive.has_value();
    EXPECT_EQ(fs::exists(dir / "archive-trajectories.csv"), archive) << algorithm;
    if (archive) {
      const rover::RoverScenario scenario =
          rover::load_rover_scenario(scenario_path("exp1-wall-short.yaml"));
      const std::vector<MemberPath> paths =
          read_trajectories((dir / "archive-trajectories.csv").string(), 2);
      ASSERT_EQ(static_cast<Eigen::Index>(paths.size()), outcome.result.objectives.rows());
      std::size_t far_paid = 0;
      for (std::size_t i = 0; i < paths.size(); ++i) {
        EXPECT_EQ(paths[i].member, i);
        const std::vector<double> paid = poi_payouts(scenario, paths[i].positions);
        bool any = false;
        for (const std::size_t p : far_pois(scenario))
          any = any || paid[p] > 0.0;
        far_paid += any ? 1 : 0;
      }
      EXPECT_EQ(far_paid, kept_escape(dir.string()).escaped_members);
      // scripts/archive-cells.py reads the same counts from archive.csv and far-pois.csv.
      const fs::path script =
          fs::path(MOSHAPE_ROVER_SCENARIOS) / ".." / ".." / ".." / "scripts" / "archive-cells.py";
      const ProcessResult cells =
          run_process({"/usr/bin/python3", script.string(), dir.string()}, dir / "cells.out");
      ASSERT_TRUE(cells.succeeded()) << cells.errors;
      EXPECT_THAT(testing_support::slurp(dir / "cells.out"),
                  ::testing::HasSubstr(dir.string() + "," + std::to_string(paths.size()) + ","));
      EXPECT_THAT(testing_support::slurp(dir / "cells.out"),
                  ::testing::HasSubstr(",8," + std::to_string(far_paid) + ","));
    }
    fs::remove_all(dir);
  }
}

TEST(Escape, MalformedTrajectoriesNameTheFileAndLine) {
  const fs::path dir = trial_directory("malformed");
  const std::string path = (dir / "trajectories.csv").string();
  std::ofstream(path) << "member,step,rover,x,y\n0,0,0,5,9.5\n0,0,1,5,x\n";
  EXPECT_THAT([&] { read_trajectories(path, 2); },
              ::testing::ThrowsMessage<ParseError>(
                  ::testing::HasSubstr(path + ":3: expected a number, got 'x'")));
  std::ofstream(path) << "member,step,rover,x,y\n0,1,0,5,9.5\n";
  EXPECT_THAT([&] { read_trajectories(path, 2); },
              ::testing::ThrowsMessage<ParseError>(::testing::HasSubstr(path + ":2: steps")));
  std::ofstream(path) << "member,step,rover,x,y\n0,0,0,5,9.5\n0,0,1,5,10.5\n";
  EXPECT_THAT([&] { trial_escape(dir.string(), exp1()); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  ::testing::HasSubstr("member 0 has 1 steps; expected 26")));
  EXPECT_THAT([&] { read_trajectories((dir / "none.csv").string(), 2); },
              ::testing::ThrowsMessage<InvalidArgument>(::testing::HasSubstr("cannot open")));
  fs::remove_all(dir);
}

using testing_support::slurp;

TEST(Escape, TheReportHasAnEscapeTableForScenariosWithFarPoisOnly) {
  const fs::path dir = trial_directory("report");
  const fs::path spec = dir / "spec.yaml";
  std::ofstream(spec) << "name: escape\n"
                         "problems:\n"
                         "  - name: wall\n"
                         "    scenario: "
                      << scenario_path("exp1-wall-short.yaml")
                      << "\n"
                         "  - name: temporal\n"
                         "    scenario: "
                      << scenario_path("exp2-temporal.yaml")
                      << "\n"
                         "algorithms:\n"
                         "  - {algorithm: nsga2, name: keep}\n"
                         "  - {algorithm: nsga2, name: last, duplicates: last}\n"
                         "budget: {generations: 3}\n"
                         "seeds: 1..3\n"
                         "settings: {population: 8}\n";
  StudyOptions options;
  options.jobs = 2;
  std::ostringstream ignored;
  run_study(spec.string(), (dir / "study").string(), options, ignored);
  const ReportOutcome outcome = write_report((dir / "study").string());
  const std::string md = slurp(outcome.report);
  // One table: the wall scenario has far POIs, exp2-temporal has none.
  const auto first = md.find("### Escape from the local optimum");
  ASSERT_NE(first, std::string::npos);
  EXPECT_EQ(md.find("### Escape from the local optimum", first + 1), std::string::npos);
  EXPECT_LT(first, md.find("## temporal"));
  EXPECT_THAT(md, ::testing::HasSubstr("(far-a, far-b: the POIs whose name starts with `far`)"));
  // After 3 generations from a random start nobody is behind the wall: 0 of 3, [0, 0.561].
  EXPECT_THAT(md, ::testing::HasSubstr("| keep none | 3 | 0 | 0 | [0, 0.561] | 0 of "));
  EXPECT_THAT(md, ::testing::HasSubstr("| last none | 3 | 0 | 0 | [0, 0.561] | 0 of "));
  // ...and by everything each trial kept: its 8 members, 24 over the 3 trials.
  EXPECT_THAT(md, ::testing::HasSubstr("| 0 | 0 | [0, 0.561] | 0 of 24 |\n"));
  EXPECT_THAT(md, ::testing::HasSubstr("kept: escaped | kept: escape rate"));
  const std::string stats = slurp(outcome.stats);
  EXPECT_THAT(stats, ::testing::HasSubstr("\nwall,keep none,,escape_trials,3,\n"));
  EXPECT_THAT(stats, ::testing::HasSubstr("\nwall,last none,,escape_rate,0,\n"));
  EXPECT_THAT(stats, ::testing::HasSubstr("\nwall,last none,,escape_kept_trials,3,\n"));
  EXPECT_THAT(stats, ::testing::HasSubstr(
                         "\nwall,keep none,,escape_wilson_low,0,\"Wilson score, 95 %\"\n"));
  EXPECT_EQ(stats.find("temporal,keep none,,escape"), std::string::npos);
  // The run setting reached the trials: their run.yaml says so.
  const Study study = read_study((dir / "study").string());
  for (const StudyConfiguration& c : study.configurations) {
    EXPECT_THAT(c.settings.algorithm,
                ::testing::HasSubstr(c.algorithm == "last" ? "duplicates=last" : "duplicates=keep"))
        << c.variant;
  }
  // With no escape anywhere, the summary says what the hypervolume differences are then...
  const std::string before_wall = "Every front stays with the near POIs, before the wall";
  EXPECT_THAT(md, ::testing::HasSubstr("counting all it kept)). " + before_wall));
  // ...and not once one kept member of one trial is paid by a far POI.
  const fs::path trial = dir / "study" / "trials" / study.configurations[0].id / "seed-1";
  std::string kept = slurp(trial / "far-pois.csv");
  kept[kept.size() - 2] = '1';
  std::ofstream(trial / "far-pois.csv") << kept;
  const std::string again = slurp(write_report((dir / "study").string()).report);
  EXPECT_THAT(again, ::testing::HasSubstr("keep none 0 of 3 (1 counting all it kept)"));
  EXPECT_THAT(again, ::testing::Not(::testing::HasSubstr(before_wall)));
  fs::remove_all(dir);
}

TEST(Escape, WilsonIntervalMatchesTheClosedForm) {
  // Reference: (k + z^2/2 +- z sqrt(k (n - k) / n + z^2 / 4)) / (n + z^2), z = 1.959963984540054,
  // computed in Python.
  struct Case {
    std::size_t k, n;
    double low, high;
  };
  for (const Case& c : {Case{0, 20, 0.0, 0.16112515805281938},
                        Case{10, 20, 0.29929800819821234, 0.7007019918017876},
                        Case{20, 20, 0.8388748419471806, 1.0},
                        Case{3, 20, 0.052368745896216616, 0.36041886474075696},
                        Case{1, 7, 0.025679624344743596, 0.5131278292743189}}) {
    const Proportion p = wilson_interval(c.k, c.n);
    EXPECT_EQ(p.successes, c.k);
    EXPECT_EQ(p.trials, c.n);
    EXPECT_DOUBLE_EQ(p.rate, static_cast<double>(c.k) / static_cast<double>(c.n));
    EXPECT_NEAR(p.low, c.low, 1e-12) << c.k << "/" << c.n;
    EXPECT_NEAR(p.high, c.high, 1e-12) << c.k << "/" << c.n;
  }
  EXPECT_LT(wilson_interval(3, 20, 0.99).low, wilson_interval(3, 20).low);
  const Proportion none = wilson_interval(0, 0);
  EXPECT_TRUE(std::isnan(none.rate) && std::isnan(none.low) && std::isnan(none.high));
  EXPECT_THROW(wilson_interval(3, 2), InvalidArgument);
  EXPECT_THROW(wilson_interval(1, 2, 1.0), InvalidArgument);
}

}  // namespace
}  // namespace moshape
