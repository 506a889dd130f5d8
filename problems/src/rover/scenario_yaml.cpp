// Reading scenarios from YAML: moshape's own format and the paper authors' format.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>
#include <moshape/problems/rover/scenario.hpp>

namespace moshape::rover {
namespace {

std::string join_names(std::initializer_list<const char*> names) {
  return join(std::vector<std::string>(names.begin(), names.end()));
}

// Error context: which file is read; every message names the key path and the line.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& expected) const {
    const std::size_t line = node.IsDefined() ? static_cast<std::size_t>(node.Mark().line + 1) : 0;
    std::string got;
    if (node.IsDefined() && node.IsScalar()) got = ", got '" + node.Scalar() + "'";
    throw ParseError(source_, line, "key '" + key + "': expected " + expected + got);
  }

  YAML::Node required(const YAML::Node& map, const std::string& name, const std::string& path,
                      const std::string& expected) const {
    const YAML::Node node = map[name];
    if (!node.IsDefined() || node.IsNull()) {
      const std::size_t line = static_cast<std::size_t>(map.Mark().line + 1);
      throw ParseError(source_, line, "key '" + path + "' is missing; expected " + expected);
    }
    return node;
  }

  // Refuses keys outside `allowed` (typos must not silently fall back to defaults).
  void only_keys(const YAML::Node& map, const std::string& path,
                 std::initializer_list<const char*> allowed) const {
    if (!map.IsMap()) fail(map, path, "a mapping");
    for (const auto& entry : map) {
      if (!entry.first.IsScalar()) {
        throw ParseError(source_, static_cast<std::size_t>(entry.first.Mark().line + 1),
                         "a key of '" + (path.empty() ? std::string("(top level)") : path) +
                             "' is not a plain name; expected one of: " + join_names(allowed));
      }
      const std::string key = entry.first.Scalar();
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
        const std::string full = path.empty() ? key : path + "." + key;
        throw ParseError(source_, static_cast<std::size_t>(entry.first.Mark().line + 1),
                         "key '" + full + "' is unknown; expected one of: " + join_names(allowed));
      }
    }
  }

  double real(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "a number");
    try {
      return node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, key, "a number");
    }
  }
  double positive(const YAML::Node& node, const std::string& key) const {
    const double v = real(node, key);
    if (!(v > 0.0) || !std::isfinite(v)) fail(node, key, "a finite number > 0");
    return v;
  }
  // A whole number in [low, high]: every count is bounded here, so none can make a run allocate
  // or loop without end, nor a product of counts wrap.
  std::size_t count(const YAML::Node& node, const std::string& key, std::size_t low,
                    std::size_t high) const {
    const std::string expected =
        "a whole number in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
    if (!node.IsScalar()) fail(node, key, expected);
    std::size_t value = 0;
    try {
      const long long v = node.as<long long>();
      if (v < 0) fail(node, key, expected);
      value = static_cast<std::size_t>(v);
    } catch (const YAML::Exception&) {
      // Python writes whole numbers as 100.0 at times: accept integral reals.
      double v = 0.0;
      try {
        v = node.as<double>();
      } catch (const YAML::Exception&) {
        fail(node, key, expected);
      }
      if (!(v >= 0.0) || v != std::floor(v) || v > static_cast<double>(high))
        fail(node, key, expected);
      value = static_cast<std::size_t>(v);
    }
    if (value < low || value > high) fail(node, key, expected);
    return value;
  }
  bool boolean(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "true or false");
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      fail(node, key, "true or false");
    }
  }
  std::string text(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "a string");
    return node.Scalar();
  }
  Vec2 point(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() != 2) fail(node, key, "a point [x, y]");
    return {real(node[0], key + "[0]"), real(node[1], key + "[1]")};
  }
  std::vector<std::size_t> counts(const YAML::Node& node, const std::string& key,
                                  std::size_t high) const {
    if (!node.IsSequence()) fail(node, key, "a list of whole numbers");
    std::vector<std::size_t> values;
    for (std::size_t i = 0; i < node.size(); ++i)
      values.push_back(count(node[i], key + "[" + std::to_string(i) + "]", 0, high));
    return values;
  }
  std::pair<std::size_t, std::size_t> window(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() != 2) fail(node, key, "a window [first, last] of steps");
    const std::size_t first = count(node[0], key + "[0]", 0, max_whole_number);
    const std::size_t last = count(node[1], key + "[1]", 0, max_whole_number);
    if (first > last) fail(node, key, "a window [first, last] with first <= last");
    return {first, last};
  }
  template <class F>
  auto converted(const YAML::Node& node, const std::string& key, const std::string& expected,
                 F convert) const {
    try {
      return convert(text(node, key));
    } catch (const InvalidArgument&) {
      fail(node, key, expected);
    }
  }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

std::string indexed(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

// ---- moshape's format ----

void read_world(const Reader& in, const YAML::Node& node, RoverScenario& s) {
  in.only_keys(node, "world", {"size", "moves", "wall_backoff", "wall_end_margin"});
  const YAML::Node size = in.required(node, "size", "world.size", "[width, height]");
  const Vec2 wh = in.point(size, "world.size");
  if (!(wh.x > 0.0) || !(wh.y > 0.0)) in.fail(size, "world.size", "[width, height] both > 0");
  s.width = wh.x;
  s.height = wh.y;
  if (node["moves"]) {
    s.move_mode =
        in.converted(node["moves"], "world.moves", "rescale or clip", move_mode_from_string);
  }
  if (node["wall_backoff"])
    s.wall_settings.backoff = in.positive(node["wall_backoff"], "world.wall_backoff");
  if (node["wall_end_margin"]) {
    s.wall_settings.end_margin = in.real(node["wall_end_margin"], "world.wall_end_margin");
    if (s.wall_settings.end_margin < 0.0)
      in.fail(node["wall_end_margin"], "world.wall_end_margin", "a number >= 0");
  }
}

void read_sensors(const Reader& in, const YAML::Node& node, RoverScenario& s, bool& groups_given) {
  in.only_keys(
      node, "sensors",
      {"mode", "poi_temperature", "rover_temperature", "own_position", "wall_channels", "groups"});
  SensorSettings& sensors = s.sensors;
  if (node["mode"]) {
    sensors.mode = in.converted(node["mode"], "sensors.mode", "density or count",
                                observation_mode_from_string);
  }
  if (node["poi_temperature"])
    sensors.poi_temperature = in.positive(node["poi_temperature"], "sensors.poi_temperature");
  if (node["rover_temperature"]) {
    sensors.rover_temperature = in.positive(node["rover_temperature"], "sensors.rover_temperature");
  }
  if (node["own_position"])
    sensors.own_position = in.boolean(node["own_position"], "sensors.own_position");
  if (node["wall_channels"])
    sensors.wall_channels = in.boolean(node["wall_channels"], "sensors.wall_channels");
  if (node["groups"]) {
    s.poi_groups = in.count(node["groups"], "sensors.groups", 1, max_poi_groups);
    groups_given = true;
  }
}

void read_walls(const Reader& in, const YAML::Node& node, RoverScenario& s) {
  if (!node.IsSequence())
    in.fail(node, "walls", "a list of segments [[x, y], [x, y]] or {points: [...]}");
  for (std::size_t w = 0; w < node.size(); ++w) {
    const std::string key = indexed("walls", w);
    const YAML::Node wall = node[w];
    YAML::Node points = wall;
    if (wall.IsMap()) {
      in.only_keys(wall, key, {"points"});
      points = in.required(wall, "points", key + ".points", "a polyline of at least 2 points");
    }
    if (!points.IsSequence() || points.size() < 2) {
      in.fail(points, key, "a segment [[x, y], [x, y]] or {points: [[x, y], ...]} (a polyline)");
    }
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      s.walls.push_back(
          {in.point(points[i], indexed(key, i)), in.point(points[i + 1], indexed(key, i + 1))});
    }
  }
}

void read_pois(const Reader& in, const YAML::Node& node, RoverScenario& s) {
  if (!node.IsSequence() || node.size() == 0) in.fail(node, "pois", "a non-empty list of POIs");
  for (std::size_t p = 0; p < node.size(); ++p) {
    const std::string key = indexed("pois", p);
    const YAML::Node item = node[p];
    in.only_keys(item, key,
                 {"name", "group", "location", "radius", "coupling", "window", "reward", "repeat"});
    Poi poi;
    poi.name = item["name"] ? in.text(item["name"], key + ".name") : "poi" + std::to_string(p);
    if (item["group"]) poi.group = in.count(item["group"], key + ".group", 0, max_poi_groups - 1);
    poi.location = in.point(in.required(item, "location", key + ".location", "a point [x, y]"),
                            key + ".location");
    if (item["radius"]) poi.radius = in.positive(item["radius"], key + ".radius");
    if (item["coupling"]) {
      poi.coupling = in.count(item["coupling"], key + ".coupling", 1, max_whole_number);
    }
    if (item["window"])
      std::tie(poi.window_begin, poi.window_end) = in.window(item["window"], key + ".window");
    if (item["reward"]) poi.reward = in.real(item["reward"], key + ".reward");
    if (item["repeat"]) poi.repeat = in.boolean(item["repeat"], key + ".repeat");
    s.pois.push_back(poi);
  }
}

void read_rovers(const Reader& in, const YAML::Node& node, RoverScenario& s) {
  if (!node.IsSequence() || node.size() == 0) in.fail(node, "rovers", "a non-empty list of rovers");
  for (std::size_t r = 0; r < node.size(); ++r) {
    const std::string key = indexed("rovers", r);
    const YAML::Node item = node[r];
    in.only_keys(item, key, {"start", "max_step", "observation_radius", "cones"});
    RoverSpec rover;
    rover.start =
        in.point(in.required(item, "start", key + ".start", "a point [x, y]"), key + ".start");
    if (item["max_step"]) rover.max_step = in.positive(item["max_step"], key + ".max_step");
    if (item["observation_radius"]) {
      rover.observation_radius =
          in.positive(item["observation_radius"], key + ".observation_radius");
    }
    if (item["cones"]) {
      rover.cones = in.count(item["cones"], key + ".cones", 1, max_cones);
    }
    s.rovers.push_back(rover);
  }
}

// "all", "first-half", "second-half" or [first, last].
std::pair<std::size_t, std::size_t> read_steps(const Reader& in, const YAML::Node& node,
                                               const std::string& key, std::size_t steps) {
  if (node.IsSequence()) return in.window(node, key);
  const std::string name = in.text(node, key);
  const std::size_t half = steps / 2;
  if (name == "all") return {0, until_end};
  if (name == "first-half") return {0, half == 0 ? 0 : half - 1};
  if (name == "second-half") return {half, until_end};
  in.fail(node, key, "all, first-half, second-half or a window [first, last]");
}

void read_objectives(const Reader& in, const YAML::Node& node, RoverScenario& s) {
  if (!node.IsSequence() || node.size() == 0)
    in.fail(node, "objectives", "a non-empty list of objectives");
  for (std::size_t o = 0; o < node.size(); ++o) {
    const std::string key = indexed("objectives", o);
    const YAML::Node item = node[o];
    in.only_keys(item, key, {"name", "groups", "pois", "steps"});
    ObjectiveSpec objective;
    objective.name =
        item["name"] ? in.text(item["name"], key + ".name") : "objective" + std::to_string(o);
    if (item["groups"])
      objective.groups = in.counts(item["groups"], key + ".groups", max_poi_groups - 1);
    if (item["pois"]) {
      const YAML::Node pois = item["pois"];
      if (!pois.IsSequence()) in.fail(pois, key + ".pois", "a list of POI names or indices");
      for (std::size_t i = 0; i < pois.size(); ++i) {
        const std::string name = in.text(pois[i], indexed(key + ".pois", i));
        const auto found = std::find_if(s.pois.begin(), s.pois.end(),
                                        [&](const Poi& p) { return p.name == name; });
        if (found != s.pois.end()) {
          objective.pois.push_back(static_cast<std::size_t>(found - s.pois.begin()));
        } else {
          const std::size_t index =
              in.count(pois[i], indexed(key + ".pois", i), 0, max_whole_number);
          if (index >= s.pois.size())
            in.fail(pois[i], indexed(key + ".pois", i), "a POI name or index");
          objective.pois.push_back(index);
        }
      }
    }
    if (item["steps"]) {
      std::tie(objective.first_step, objective.last_step) =
          read_steps(in, item["steps"], key + ".steps", s.steps);
    }
    s.objectives.push_back(objective);
  }
}

RoverScenario read_moshape(const Reader& in, const YAML::Node& root) {
  in.only_keys(
      root, "",
      {"format", "name", "world", "episode", "sensors", "walls", "pois", "rovers", "objectives"});
  RoverScenario s;
  if (root["format"] && in.text(root["format"], "format") != "moshape-rover") {
    in.fail(root["format"], "format", "moshape-rover");
  }
  if (root["name"]) s.name = in.text(root["name"], "name");
  read_world(in, in.required(root, "world", "world", "a mapping with size: [width, height]"), s);
  if (const YAML::Node episode = root["episode"]) {
    in.only_keys(episode, "episode", {"steps"});
    s.steps = in.count(in.required(episode, "steps", "episode.steps", "a whole number >= 1"),
                       "episode.steps", 1, max_episode_steps);
  }
  bool groups_given = false;
  if (root["sensors"]) read_sensors(in, root["sensors"], s, groups_given);
  if (root["walls"]) read_walls(in, root["walls"], s);
  read_pois(in, in.required(root, "pois", "pois", "a non-empty list of POIs"), s);
  if (!groups_given) {
    s.poi_groups = 1;
    for (const Poi& poi : s.pois)
      s.poi_groups = std::max(s.poi_groups, poi.group + 1);
  }
  read_rovers(in, in.required(root, "rovers", "rovers", "a non-empty list of rovers"), s);
  if (root["objectives"]) {
    read_objectives(in, root["objectives"], s);
  } else {
    for (std::size_t g = 0; g < s.poi_groups; ++g)
      s.objectives.push_back({"group" + std::to_string(g), {g}, {}, 0, until_end});
  }
  return s;
}

// ---- the authors' format (Meta / Environment / Agents); unknown keys are ignored ----

RoverScenario read_authors(const Reader& in, const YAML::Node& root) {
  RoverScenario s;
  const YAML::Node meta = in.required(root, "Meta", "Meta", "a mapping with num_objs");
  const YAML::Node env = in.required(root, "Environment", "Environment", "a mapping");
  const YAML::Node agents = in.required(root, "Agents", "Agents", "a mapping");
  if (!meta.IsMap()) in.fail(meta, "Meta", "a mapping with num_objs");
  if (!env.IsMap()) in.fail(env, "Environment", "a mapping");
  if (!agents.IsMap()) in.fail(agents, "Agents", "a mapping");
  const std::size_t objectives =
      in.count(in.required(meta, "num_objs", "Meta.num_objs", "a whole number >= 1"),
               "Meta.num_objs", 1, max_poi_groups);
  s.poi_groups = objectives;

  const YAML::Node dims =
      in.required(env, "dimensions", "Environment.dimensions", "[width, height]");
  const Vec2 wh = in.point(dims, "Environment.dimensions");
  s.width = wh.x;
  s.height = wh.y;
  s.steps = in.count(in.required(env, "ep_length", "Environment.ep_length", "a whole number >= 1"),
                     "Environment.ep_length", 1, max_episode_steps);
  bool final_only = false;
  if (env["global_reward_mode"]) {
    const std::string mode = in.text(env["global_reward_mode"], "Environment.global_reward_mode");
    if (mode != "Aggregated" && mode != "Final")
      in.fail(env["global_reward_mode"], "Environment.global_reward_mode", "Aggregated or Final");
    final_only = mode == "Final";
  }
  if (env["observation_mode"]) {
    s.sensors.mode = in.converted(env["observation_mode"], "Environment.observation_mode",
                                  "density or count", observation_mode_from_string);
  }
  if (env["poi_obs_temp"])
    s.sensors.poi_temperature = in.positive(env["poi_obs_temp"], "Environment.poi_obs_temp");
  if (env["agent_obs_temp"])
    s.sensors.rover_temperature = in.positive(env["agent_obs_temp"], "Environment.agent_obs_temp");
  if (env["include_location_in_obs"]) {
    s.sensors.own_position =
        in.boolean(env["include_location_in_obs"], "Environment.include_location_in_obs");
  }
  const YAML::Node pois = in.required(env, "pois", "Environment.pois", "a non-empty list of POIs");
  if (!pois.IsSequence() || pois.size() == 0)
    in.fail(pois, "Environment.pois", "a non-empty list of POIs");
  for (std::size_t p = 0; p < pois.size(); ++p) {
    const std::string key = indexed("Environment.pois", p);
    const YAML::Node item = pois[p];
    if (!item.IsMap()) in.fail(item, key, "a mapping");
    Poi poi;
    poi.name = "poi" + std::to_string(p);
    poi.group = in.count(in.required(item, "obj", key + ".obj", "an objective index"), key + ".obj",
                         0, max_poi_groups - 1);
    if (poi.group >= objectives)
      in.fail(item["obj"], key + ".obj", "an objective index below Meta.num_objs");
    poi.location = in.point(in.required(item, "location", key + ".location", "a point [x, y]"),
                            key + ".location");
    poi.radius =
        in.positive(in.required(item, "radius", key + ".radius", "a number > 0"), key + ".radius");
    poi.coupling = in.count(in.required(item, "coupling", key + ".coupling", "a whole number >= 1"),
                            key + ".coupling", 1, max_whole_number);
    if (item["obs_window"])
      std::tie(poi.window_begin, poi.window_end) =
          in.window(item["obs_window"], key + ".obs_window");
    poi.reward = in.real(in.required(item, "reward", key + ".reward", "a number"), key + ".reward");
    if (item["repeat"]) poi.repeat = in.boolean(item["repeat"], key + ".repeat");
    s.pois.push_back(poi);
  }
  const YAML::Node starts =
      in.required(agents, "starting_locs", "Agents.starting_locs", "a list of points");
  if (!starts.IsSequence() || starts.size() == 0)
    in.fail(starts, "Agents.starting_locs", "a non-empty list of points");
  const std::size_t rovers = starts.size();
  auto per_rover = [&](const char* name, auto read) {
    const YAML::Node list = agents[name];
    const std::string key = std::string("Agents.") + name;
    using T = decltype(read(list, key));
    std::vector<T> values;
    if (!list.IsDefined()) return values;
    if (!list.IsSequence() || list.size() != rovers) {
      in.fail(list, key, "a list with one value per rover (" + std::to_string(rovers) + ")");
    }
    for (std::size_t r = 0; r < rovers; ++r)
      values.push_back(read(list[r], indexed(key, r)));
    return values;
  };
  const auto positive = [&](const YAML::Node& n, const std::string& k) {
    return in.positive(n, k);
  };
  const auto cones_of = [&](const YAML::Node& n, const std::string& k) {
    return in.count(n, k, 1, max_cones);
  };
  const auto cones = per_rover("num_sensors", cones_of);
  const auto radii = per_rover("observation_radii", positive);
  const auto steps = per_rover("max_step_sizes", positive);
  for (std::size_t r = 0; r < rovers; ++r) {
    RoverSpec rover;
    rover.start = in.point(starts[r], indexed("Agents.starting_locs", r));
    if (!cones.empty()) rover.cones = cones[r];
    if (!radii.empty()) rover.observation_radius = radii[r];
    if (!steps.empty()) rover.max_step = steps[r];
    s.rovers.push_back(rover);
  }
  for (std::size_t o = 0; o < objectives; ++o) {
    ObjectiveSpec objective{"objective" + std::to_string(o), {o}, {}, 0, until_end};
    if (final_only) objective.first_step = objective.last_step = s.steps - 1;
    s.objectives.push_back(objective);
  }
  return s;
}

}  // namespace

RoverScenario parse_rover_scenario(const std::string& text, const std::string& source) {
  const Reader in(source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw ParseError(source, static_cast<std::size_t>(error.mark.line + 1),
                     "not valid YAML: " + error.msg);
  }
  if (!root.IsMap())
    throw ParseError(
        source, 1, "expected a mapping: a moshape scenario or the Meta/Environment/Agents format");
  RoverScenario scenario;
  const bool authors = root["Meta"] || root["Environment"] || root["Agents"];
  try {
    scenario = authors ? read_authors(in, root) : read_moshape(in, root);
  } catch (const YAML::Exception& error) {
    // The readers check each node's kind first; this keeps the error taxonomy if one slips by.
    throw ParseError(source, static_cast<std::size_t>(error.mark.line + 1), error.msg);
  }
  scenario.source = source;
  if (authors && scenario.name == "rover") {
    const auto slash = source.find_last_of('/');
    scenario.name = source.substr(slash == std::string::npos ? 0 : slash + 1);
  }
  if (auto error = scenario.validation_error(); !error.empty())
    throw InvalidArgument(source + ": " + error);
  return scenario;
}

RoverScenario load_rover_scenario(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InvalidArgument(path + ": cannot open file for reading");
  std::stringstream text;
  text << file.rdbuf();
  return parse_rover_scenario(text.str(), path);
}

}  // namespace moshape::rover
