#pragma once
// Scripted controllers for rover tests: each rover follows its own list of waypoints.

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <moshape/problems/rover/world.hpp>

namespace moshape::rover::testing {

inline std::string scenario_path(const std::string& file) {
  return std::string(MOSHAPE_ROVER_SCENARIOS) + "/" + file;
}

// Heads at full speed to each waypoint in turn (the next one once within `arrive`), holds still
// (zero action) once within `arrive` of the last. A waypoint list may start with `wait` copies
// of the start: the rover holds for that many steps first (see hold_then()).
struct Route {
  std::vector<Vec2> points;
  std::size_t wait_until_step = 0;  // hold before this step
};

// Full speed from `p` towards `target`; holds still (zero action) once within `arrive` of it
// when `hold` is set.
inline Vec2 head_for(Vec2 p, Vec2 target, bool hold, double arrive) {
  const Vec2 d = target - p;
  const double length = std::sqrt(squared_norm(d));
  if (hold && length < arrive) return {0.0, 0.0};
  return {d.x / length, d.y / length};
}

inline Controller follow(std::vector<Route> routes, double arrive = 0.6) {
  auto next = std::make_shared<std::vector<std::size_t>>(routes.size(), 0);
  return [routes = std::move(routes), next, arrive](std::size_t step, std::size_t rover,
                                                    std::span<const Vec2> positions) -> Vec2 {
    const Route& route = routes[rover];
    const Vec2 p = positions[rover];
    std::size_t& i = (*next)[rover];
    if (step < route.wait_until_step || route.points.empty()) return {0.0, 0.0};
    auto distance = [&](Vec2 q) { return std::sqrt(squared_norm(q - p)); };
    while (i + 1 < route.points.size() && distance(route.points[i]) < arrive)
      ++i;
    return head_for(p, route.points[i], i + 1 == route.points.size(), arrive);
  };
}

// The whole team on one route as a convoy: it moves on to the next waypoint only once every
// rover is within `arrive` of the current one (those already there hold still), so that POIs
// needing the whole team pay on the way. `follow` lets each rover move on alone.
inline Controller convoy(Route route, double arrive = 0.6) {
  auto next = std::make_shared<std::size_t>(0);
  return [route = std::move(route), next, arrive](std::size_t step, std::size_t rover,
                                                  std::span<const Vec2> positions) -> Vec2 {
    std::size_t& i = *next;
    if (step < route.wait_until_step || route.points.empty()) return {0.0, 0.0};
    auto all_there = [&](Vec2 q) {
      return std::all_of(positions.begin(), positions.end(),
                         [&](Vec2 p) { return squared_norm(q - p) < arrive * arrive; });
    };
    while (i + 1 < route.points.size() && all_there(route.points[i]))
      ++i;
    return head_for(positions[rover], route.points[i], true, arrive);
  };
}

// The same route for every rover of a team (two rovers unless told).
inline Controller team(const Route& route, double arrive = 0.6, std::size_t rovers = 2) {
  return follow(std::vector<Route>(rovers, route), arrive);
}

}  // namespace moshape::rover::testing
