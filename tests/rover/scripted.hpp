#pragma once
// Scripted controllers for rover tests: each rover follows its own list of waypoints.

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
    const Vec2 d = route.points[i] - p;
    const double length = std::sqrt(squared_norm(d));
    if (i + 1 == route.points.size() && length < arrive) return {0.0, 0.0};
    return {d.x / length, d.y / length};
  };
}

// The same route for every rover of a two-rover team.
inline Controller team(const Route& route, double arrive = 0.6) {
  return follow({route, route}, arrive);
}

}  // namespace moshape::rover::testing
