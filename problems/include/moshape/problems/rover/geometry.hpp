#pragma once
/// \file
/// Plane geometry of the rover world: points, wall segments, and moves that walls block.

#include <span>

namespace moshape::rover {

/// A point or a displacement in the world's plane.
struct Vec2 {
  double x = 0.0;  ///< abscissa
  double y = 0.0;  ///< ordinate
  /// Component-wise sum.
  friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  /// Component-wise difference.
  friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  /// Scaling by `s`.
  friend Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  /// Exact equality of both coordinates.
  friend bool operator==(Vec2 a, Vec2 b) = default;
};

/// Scalar product.
inline double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
/// The z component of the 3-D cross product: > 0 when b is counter-clockwise from a.
inline double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
/// Squared length (no square root).
inline double squared_norm(Vec2 a) {
  return dot(a, a);
}

/// A wall: the closed segment from a to b.
struct Segment {
  Vec2 a;  ///< one end
  Vec2 b;  ///< the other end
};

/// Distance from p to the closed segment s.
double distance_to_segment(Vec2 p, const Segment& s);

/// How walls stop moves. A wall is a zero-thickness segment made `end_margin` longer at both
/// ends, so that a move through an endpoint or between two walls meeting at a corner is blocked
/// despite rounding. A blocked move ends `backoff` before the hit point along the move, and
/// always strictly on the side of every wall it started on, so a rover never sits on a wall and
/// can always move away from it.
struct WallSettings {
  double end_margin = 1e-9;  ///< length added at both ends of every wall
  double backoff = 1e-6;     ///< distance a blocked move stops before the hit point
};

/// Fraction t in [0, 1] of the move from `from` to `to` at which it first touches `wall`
/// (extended by the margin), or a value > 1 when it does not.
double first_contact(Vec2 from, Vec2 to, const Segment& wall, double end_margin);

/// Where a rover moving in a straight line from `from` towards `to` ends, given the walls.
Vec2 move_with_walls(Vec2 from, Vec2 to, std::span<const Segment> walls,
                     const WallSettings& settings = {});

}  // namespace moshape::rover
