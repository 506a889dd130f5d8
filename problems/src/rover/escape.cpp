// Escape from a rover scenario's local optimum: far POIs, per-POI payments of a path, the escape
// of a trial's front and the Wilson interval of the rate (escape.hpp).
#include <moshape/problems/rover/escape.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <moshape/core/errors.hpp>
#include <moshape/problems/rover/world.hpp>

namespace moshape {
namespace {

// One world per POI whose only objective is that POI over the whole episode, so that
// RoverWorld::reward (the library's own rule) gives each POI's payments on its own.
class PoiPayments {
 public:
  explicit PoiPayments(const rover::RoverScenario& scenario) : steps_(scenario.steps) {
    scenario.validate();
    for (std::size_t p = 0; p < scenario.pois.size(); ++p) {
      rover::RoverScenario single = scenario;
      rover::ObjectiveSpec objective;
      objective.name = "poi-" + std::to_string(p);
      objective.pois = {p};
      single.objectives = {objective};
      worlds_.emplace_back(std::move(single));
    }
    rovers_ = scenario.rovers.size();
  }

  std::vector<double> of(const SampleMatrix& positions) const {
    if (positions.rows() != static_cast<Eigen::Index>(steps_ + 1) ||
        positions.cols() != static_cast<Eigen::Index>(2 * rovers_)) {
      throw InvalidArgument("poi_payouts: positions are " + std::to_string(positions.rows()) +
                            " x " + std::to_string(positions.cols()) + "; expected " +
                            std::to_string(steps_ + 1) + " x " + std::to_string(2 * rovers_) +
                            " (steps + 1 rows, x and y of every rover)");
    }
    std::vector<double> payouts(worlds_.size(), 0.0);
    std::vector<rover::Vec2> at(rovers_);
    for (std::size_t p = 0; p < worlds_.size(); ++p) {
      std::vector<std::uint8_t> paid(worlds_[p].scenario().pois.size(), 0);
      double total = 0.0;
      for (std::size_t t = 0; t < steps_; ++t) {
        for (std::size_t r = 0; r < rovers_; ++r) {
          at[r] = {
              positions(static_cast<Eigen::Index>(t + 1), static_cast<Eigen::Index>(2 * r)),
              positions(static_cast<Eigen::Index>(t + 1), static_cast<Eigen::Index>(2 * r + 1))};
        }
        worlds_[p].reward(at, t, paid.data(), &total);
      }
      payouts[p] = total;
    }
    return payouts;
  }

 private:
  std::size_t steps_ = 0;
  std::size_t rovers_ = 0;
  std::vector<rover::RoverWorld> worlds_;
};

}  // namespace

bool is_far_poi(const rover::Poi& poi) {
  return poi.name.rfind("far", 0) == 0;
}

std::vector<std::size_t> far_pois(const rover::RoverScenario& scenario) {
  std::vector<std::size_t> far;
  for (std::size_t p = 0; p < scenario.pois.size(); ++p) {
    if (is_far_poi(scenario.pois[p])) far.push_back(p);
  }
  return far;
}

std::vector<double> poi_payouts(const rover::RoverScenario& scenario,
                                const SampleMatrix& positions) {
  return PoiPayments(scenario).of(positions);
}

std::vector<MemberPath> read_trajectories(const std::string& path, std::size_t rovers) {
  std::ifstream in(path);
  if (!in) throw InvalidArgument(path + ": cannot open file for reading");
  std::string line;
  if (!std::getline(in, line) || line != "member,step,rover,x,y") {
    throw ParseError(path, 1, "expected the header 'member,step,rover,x,y'");
  }
  std::vector<MemberPath> paths;
  std::vector<std::vector<double>> rows;  // of the current member: per step, 2R values
  std::size_t number = 1;
  auto finish = [&] {
    if (paths.empty()) return;
    MemberPath& last = paths.back();
    last.positions.resize(static_cast<Eigen::Index>(rows.size()),
                          static_cast<Eigen::Index>(2 * rovers));
    for (std::size_t t = 0; t < rows.size(); ++t)
      for (std::size_t c = 0; c < 2 * rovers; ++c)
        last.positions(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(c)) = rows[t][c];
    rows.clear();
  };
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::istringstream fields(line);
    std::string field;
    double values[5];
    for (int i = 0; i < 5; ++i) {
      if (!std::getline(fields, field, ',')) {
        throw ParseError(path, number, "expected 5 fields: member,step,rover,x,y");
      }
      try {
        std::size_t used = 0;
        values[i] = std::stod(field, &used);
        if (used != field.size()) throw std::invalid_argument(field);
      } catch (const std::exception&) {
        throw ParseError(path, number, "expected a number, got '" + field + "'");
      }
    }
    const auto member = static_cast<std::size_t>(values[0]);
    const auto step = static_cast<std::size_t>(values[1]);
    const auto rover = static_cast<std::size_t>(values[2]);
    if (paths.empty() || paths.back().member != member) {
      finish();
      paths.push_back({member, {}});
    }
    if (rover >= rovers) {
      throw ParseError(
          path, number,
          "rover " + std::to_string(rover) + " of a " + std::to_string(rovers) + "-rover scenario");
    }
    if (step == rows.size() && rover == 0) rows.emplace_back(2 * rovers, 0.0);
    if (step + 1 != rows.size()) {
      throw ParseError(
          path, number,
          "steps of member " + std::to_string(member) + " are not listed in order 0, 1, ...");
    }
    rows[step][2 * rover] = values[3];
    rows[step][2 * rover + 1] = values[4];
  }
  finish();
  return paths;
}

TrialEscape trial_escape(const std::string& trial_directory, const rover::RoverScenario& scenario) {
  const std::vector<std::size_t> far = far_pois(scenario);
  const PoiPayments payments(scenario);
  TrialEscape escape;
  const std::string path = (std::filesystem::path(trial_directory) / "trajectories.csv").string();
  for (const MemberPath& member : read_trajectories(path, scenario.rovers.size())) {
    if (member.positions.rows() != static_cast<Eigen::Index>(scenario.steps + 1)) {
      throw InvalidArgument(path + ": member " + std::to_string(member.member) + " has " +
                            std::to_string(member.positions.rows()) + " steps; expected " +
                            std::to_string(scenario.steps + 1) + " (the scenario's steps + 1)");
    }
    const std::vector<double> paid = payments.of(member.positions);
    ++escape.members;
    for (std::size_t p : far) {
      if (paid[p] > 0) {
        ++escape.escaped_members;
        break;
      }
    }
  }
  return escape;
}

std::string kept_far_pois_csv(const rover::RoverScenario& scenario,
                              const std::vector<SampleMatrix>& kept_positions,
                              const std::vector<bool>& in_front) {
  const PoiPayments payments(scenario);
  const std::vector<std::size_t> far = far_pois(scenario);
  std::ostringstream out;
  out << "member,in_front,far_paid\n";
  for (std::size_t member = 0; member < kept_positions.size(); ++member) {
    const std::vector<double> paid = payments.of(kept_positions[member]);
    const bool far_paid =
        std::any_of(far.begin(), far.end(), [&](std::size_t p) { return paid[p] > 0; });
    out << member << ',' << (in_front[member] ? 1 : 0) << ',' << (far_paid ? 1 : 0) << '\n';
  }
  return out.str();
}

TrialEscape kept_escape(const std::string& trial_directory) {
  const std::string path = (std::filesystem::path(trial_directory) / "far-pois.csv").string();
  std::ifstream in(path);
  if (!in) {
    throw InvalidArgument(path +
                          ": cannot open file for reading (trials run before moshape "
                          "recorded what they kept have none)");
  }
  std::string line;
  if (!std::getline(in, line) || line != "member,in_front,far_paid") {
    throw ParseError(path, 1, "expected the header 'member,in_front,far_paid'");
  }
  TrialEscape escape;
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    std::istringstream fields(line);
    std::string member, in_front, far_paid, extra;
    if (!std::getline(fields, member, ',') || !std::getline(fields, in_front, ',') ||
        !std::getline(fields, far_paid, ',') || std::getline(fields, extra, ',') ||
        (in_front != "0" && in_front != "1") || (far_paid != "0" && far_paid != "1")) {
      throw ParseError(path, number,
                       "expected member,in_front,far_paid with 0 or 1 flags, got '" + line + "'");
    }
    ++escape.members;
    escape.escaped_members += far_paid == "1" ? 1 : 0;
  }
  return escape;
}

}  // namespace moshape
