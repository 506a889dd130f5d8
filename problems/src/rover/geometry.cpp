#include <moshape/problems/rover/geometry.hpp>

#include <algorithm>
#include <cmath>

namespace moshape::rover {

double distance_to_segment(Vec2 p, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double length2 = squared_norm(e);
  const double u = length2 > 0.0 ? std::clamp(dot(p - s.a, e) / length2, 0.0, 1.0) : 0.0;
  return std::sqrt(squared_norm(p - (s.a + u * e)));
}

double first_contact(Vec2 from, Vec2 to, const Segment& wall, double end_margin) {
  constexpr double no_contact = 2.0;
  const Vec2 e = wall.b - wall.a;
  const double side_from = cross(e, from - wall.a);
  const double side_to = cross(e, to - wall.a);
  // Staying strictly on one side of the wall's line is never blocked (grazing is free); this
  // is the common case, so it is decided first.
  if ((side_from > 0.0 && side_to > 0.0) || (side_from < 0.0 && side_to < 0.0)) return no_contact;
  const Vec2 d = to - from;
  const double length2 = squared_norm(e);
  if (length2 == 0.0 || squared_norm(d) == 0.0) return no_contact;
  const double margin = end_margin / std::sqrt(length2);  // in units of the wall's parameter u
  if (side_from == 0.0 && side_to == 0.0) {
    // Moving along the wall's line: blocked where the move enters the (extended) segment.
    const double u0 = dot(from - wall.a, e) / length2;
    const double u1 = dot(to - wall.a, e) / length2;
    const double lo = -margin;
    const double hi = 1.0 + margin;
    if (u0 >= lo && u0 <= hi) return 0.0;
    if ((u0 < lo && u1 < lo) || (u0 > hi && u1 > hi)) return no_contact;
    const double entry = u0 < lo ? lo : hi;
    return (entry - u0) / (u1 - u0);
  }
  if (side_from == 0.0) return no_contact;  // on the line beyond the ends, moving off it
  const double t = side_from / (side_from - side_to);
  const double u = dot(from + t * d - wall.a, e) / length2;
  return (u >= -margin && u <= 1.0 + margin) ? t : no_contact;
}

Vec2 move_with_walls(Vec2 from, Vec2 to, std::span<const Segment> walls,
                     const WallSettings& settings) {
  double hit = 2.0;
  for (const Segment& wall : walls)
    hit = std::min(hit, first_contact(from, to, wall, settings.end_margin));
  if (hit > 1.0) return to;
  const Vec2 d = to - from;
  double t = hit - settings.backoff / std::sqrt(squared_norm(d));
  // Rounding can leave the back-off point on (or across) a wall: halve until the shortened
  // move touches nothing. t = 0 (no move) always qualifies.
  for (int attempt = 0; attempt < 64 && t > 0.0; ++attempt) {
    const Vec2 stop = from + t * d;
    bool clear = true;
    for (const Segment& wall : walls) {
      if (first_contact(from, stop, wall, settings.end_margin) <= 1.0) {
        clear = false;
        break;
      }
    }
    if (clear) return stop;
    t *= 0.5;
  }
  return from;
}

}  // namespace moshape::rover
