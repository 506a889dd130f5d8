#include <moshape/problems/rover/scenario.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>
#include <moshape/problems/rover/policy.hpp>

namespace moshape::rover {
namespace {

std::string number(double value) {
  std::ostringstream out;
  out << std::setprecision(17) << value;
  return out.str();
}

bool finite_positive(double v) {
  return std::isfinite(v) && v > 0.0;
}

std::string invalid(const std::string& field, const std::string& value, const std::string& rule) {
  return invalid_field("scenario", field, value, rule);
}

std::string whole_in(std::size_t low, std::size_t high) {
  return "a whole number in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
}

static_assert(max_cones <= max_layer_width && max_cones * (max_poi_groups + 1) + 2 + max_cones <
                                                  std::numeric_limits<std::size_t>::max());

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

std::string json_point(Vec2 p) {
  return "[" + number(p.x) + ", " + number(p.y) + "]";
}

std::string json_step(std::size_t step) {
  return step == until_end ? std::string("null") : std::to_string(step);
}

}  // namespace

std::string to_string(MoveMode mode) {
  return mode == MoveMode::rescale ? "rescale" : "clip";
}

MoveMode move_mode_from_string(const std::string& text) {
  if (text == "rescale") return MoveMode::rescale;
  if (text == "clip") return MoveMode::clip;
  throw InvalidArgument("unknown move mode '" + text + "'; expected rescale or clip");
}

std::string to_string(ObservationMode mode) {
  return mode == ObservationMode::density ? "density" : "count";
}

ObservationMode observation_mode_from_string(const std::string& text) {
  if (text == "density") return ObservationMode::density;
  if (text == "count") return ObservationMode::count;
  throw InvalidArgument("unknown observation mode '" + text + "'; expected density or count");
}

std::size_t RoverScenario::input_size(std::size_t rover) const {
  const std::size_t cones = rovers.at(rover).cones;
  // Counts beyond their bounds (an unvalidated scenario) saturate instead of wrapping.
  if (cones > max_cones || poi_groups > max_poi_groups)
    return std::numeric_limits<std::size_t>::max();
  return cones * (poi_groups + 1) + (sensors.own_position ? 2 : 0) +
         (sensors.wall_channels ? cones : 0);
}

bool RoverScenario::objective_includes(std::size_t objective, std::size_t poi) const {
  const ObjectiveSpec& spec = objectives.at(objective);
  if (spec.groups.empty() && spec.pois.empty()) return true;
  if (std::find(spec.pois.begin(), spec.pois.end(), poi) != spec.pois.end()) return true;
  return std::find(spec.groups.begin(), spec.groups.end(), pois.at(poi).group) != spec.groups.end();
}

std::string RoverScenario::validation_error() const {
  if (!finite_positive(width)) return invalid("world.width", number(width), "a finite number > 0");
  if (!finite_positive(height))
    return invalid("world.height", number(height), "a finite number > 0");
  if (steps < 1 || steps > max_episode_steps)
    return invalid("episode.steps", std::to_string(steps), whole_in(1, max_episode_steps));
  if (poi_groups < 1 || poi_groups > max_poi_groups)
    return invalid("poi_groups", std::to_string(poi_groups), whole_in(1, max_poi_groups));
  if (!(wall_settings.backoff > 0.0) || !std::isfinite(wall_settings.backoff)) {
    return invalid("walls.backoff", number(wall_settings.backoff), "a finite number > 0");
  }
  if (!(wall_settings.end_margin >= 0.0) || !std::isfinite(wall_settings.end_margin)) {
    return invalid("walls.end_margin", number(wall_settings.end_margin), "a finite number >= 0");
  }
  if (!finite_positive(sensors.poi_temperature)) {
    return invalid("sensors.poi_temperature", number(sensors.poi_temperature),
                   "a finite number > 0");
  }
  if (!finite_positive(sensors.rover_temperature)) {
    return invalid("sensors.rover_temperature", number(sensors.rover_temperature),
                   "a finite number > 0");
  }
  auto inside = [&](Vec2 p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && p.x >= 0.0 && p.x <= width && p.y >= 0.0 &&
           p.y <= height;
  };
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const std::string field = "walls[" + std::to_string(w) + "]";
    if (!std::isfinite(walls[w].a.x) || !std::isfinite(walls[w].a.y) ||
        !std::isfinite(walls[w].b.x) || !std::isfinite(walls[w].b.y)) {
      return invalid(field, json_point(walls[w].a) + "-" + json_point(walls[w].b),
                     "finite end points");
    }
    if (walls[w].a == walls[w].b) {
      return invalid(field, json_point(walls[w].a) + "-" + json_point(walls[w].b),
                     "two different end points");
    }
  }
  if (pois.empty()) return invalid("pois", "[]", "at least one POI");
  for (std::size_t p = 0; p < pois.size(); ++p) {
    const Poi& poi = pois[p];
    const std::string field = "pois[" + std::to_string(p) + "]";
    if (!inside(poi.location)) {
      return invalid(field + ".location", json_point(poi.location), "a point inside the world");
    }
    if (poi.group >= poi_groups) {
      return invalid(field + ".group", std::to_string(poi.group),
                     "below the number of POI groups (" + std::to_string(poi_groups) + ")");
    }
    if (!finite_positive(poi.radius))
      return invalid(field + ".radius", number(poi.radius), "a finite number > 0");
    if (poi.coupling < 1)
      return invalid(field + ".coupling", std::to_string(poi.coupling), "at least 1");
    if (poi.window_begin > poi.window_end) {
      return invalid(
          field + ".window",
          "[" + std::to_string(poi.window_begin) + ", " + json_step(poi.window_end) + "]",
          "begin <= end");
    }
    if (!std::isfinite(poi.reward))
      return invalid(field + ".reward", number(poi.reward), "a finite number");
  }
  if (rovers.empty()) return invalid("rovers", "[]", "at least one rover");
  for (std::size_t r = 0; r < rovers.size(); ++r) {
    const RoverSpec& rover = rovers[r];
    const std::string field = "rovers[" + std::to_string(r) + "]";
    if (!inside(rover.start))
      return invalid(field + ".start", json_point(rover.start), "a point inside the world");
    for (std::size_t w = 0; w < walls.size(); ++w) {
      if (distance_to_segment(rover.start, walls[w]) <= 2.0 * wall_settings.backoff) {
        return invalid(field + ".start", json_point(rover.start),
                       "a point off walls[" + std::to_string(w) + "]");
      }
    }
    if (!finite_positive(rover.max_step))
      return invalid(field + ".max_step", number(rover.max_step), "a finite number > 0");
    if (!finite_positive(rover.observation_radius)) {
      return invalid(field + ".observation_radius", number(rover.observation_radius),
                     "a finite number > 0");
    }
    if (rover.cones < 1 || rover.cones > max_cones)
      return invalid(field + ".cones", std::to_string(rover.cones), whole_in(1, max_cones));
    if (input_size(r) > max_layer_width) {
      return invalid(
          field + ".cones", std::to_string(rover.cones),
          "a sensor count giving at most " + std::to_string(max_layer_width) + " inputs");
    }
  }
  if (objectives.empty()) return invalid("objectives", "[]", "at least one objective");
  for (std::size_t o = 0; o < objectives.size(); ++o) {
    const ObjectiveSpec& objective = objectives[o];
    const std::string field = "objectives[" + std::to_string(o) + "]";
    for (const std::size_t g : objective.groups) {
      if (g >= poi_groups) {
        return invalid(field + ".groups", std::to_string(g),
                       "groups below " + std::to_string(poi_groups));
      }
    }
    for (const std::size_t p : objective.pois) {
      if (p >= pois.size())
        return invalid(field + ".pois", std::to_string(p),
                       "an index below " + std::to_string(pois.size()));
    }
    if (objective.first_step > objective.last_step) {
      return invalid(
          field + ".steps",
          "[" + std::to_string(objective.first_step) + ", " + json_step(objective.last_step) + "]",
          "first <= last");
    }
  }
  return {};
}

void RoverScenario::validate() const {
  if (auto error = validation_error(); !error.empty()) {
    throw InvalidArgument(source.empty() ? error : source + ": " + error);
  }
}

std::string scenario_geometry_json(const RoverScenario& scenario) {
  std::ostringstream out;
  out << "{\n  \"name\": " << json_string(scenario.name) << ",\n";
  out << "  \"world\": [" << number(scenario.width) << ", " << number(scenario.height) << "],\n";
  out << "  \"steps\": " << scenario.steps << ",\n  \"walls\": [";
  for (std::size_t w = 0; w < scenario.walls.size(); ++w) {
    out << (w ? ", " : "") << "[" << json_point(scenario.walls[w].a) << ", "
        << json_point(scenario.walls[w].b) << "]";
  }
  out << "],\n  \"pois\": [";
  for (std::size_t p = 0; p < scenario.pois.size(); ++p) {
    const Poi& poi = scenario.pois[p];
    out << (p ? "," : "") << "\n    {\"name\": " << json_string(poi.name)
        << ", \"group\": " << poi.group << ", \"location\": " << json_point(poi.location)
        << ", \"radius\": " << number(poi.radius) << ", \"coupling\": " << poi.coupling
        << ", \"reward\": " << number(poi.reward)
        << ", \"repeat\": " << (poi.repeat ? "true" : "false") << ", \"window\": ["
        << poi.window_begin << ", " << json_step(poi.window_end) << "]}";
  }
  out << "\n  ],\n  \"rovers\": [";
  for (std::size_t r = 0; r < scenario.rovers.size(); ++r) {
    const RoverSpec& rover = scenario.rovers[r];
    out << (r ? "," : "") << "\n    {\"start\": " << json_point(rover.start)
        << ", \"max_step\": " << number(rover.max_step)
        << ", \"observation_radius\": " << number(rover.observation_radius)
        << ", \"cones\": " << rover.cones << "}";
  }
  out << "\n  ],\n  \"objectives\": [";
  for (std::size_t o = 0; o < scenario.objectives.size(); ++o) {
    out << (o ? ", " : "") << json_string(scenario.objectives[o].name);
  }
  out << "]\n}\n";
  return out.str();
}

}  // namespace moshape::rover
