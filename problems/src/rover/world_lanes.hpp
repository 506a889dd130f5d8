#pragma once
// The rover world's sensing, moving and rewarding for `lanes::L` episodes at once (one per
// lane, worked on in halves of lanes::H), branch-free where the common case allows. Arrays are
// lane-major: x[r * L + l] is rover r's x in lane l. RoverWorld's one-episode methods run these
// with every lane equal, so there is one implementation of the world's rules.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include <moshape/problems/rover/world.hpp>

#include "lanes.hpp"

namespace moshape::rover::detail {

// Fma: whether the kernel is built for a target with the FMA instruction (else the C library's
// fma, which rounds identically).
struct WorldLanes {
  using D4 = lanes::D4;
  using F4 = lanes::F4;
  using I4 = lanes::I4;
  static constexpr std::size_t L = lanes::L;
  static constexpr std::size_t H = lanes::H;

  // Doubles of scratch observe() needs: two per channel and lane.
  static std::size_t observe_scratch(const RoverWorld& world) {
    return 2 * world.max_input_size() * L;
  }

  // Cone index of each lane's offset (dx, dy), as RoverWorld::cone_of.
  [[gnu::always_inline]] static void cones4(const RoverWorld& world, const D4& dx, const D4& dy,
                                            std::size_t cones, I4& cone) {
    if (cones == 4) {
      // The cones' conditions exclude each other; a zero offset matches none: cone 0.
      const D4 zero{};
      const I4 c1 = (dx <= zero) & (dy > zero);
      const I4 c2 = (dx < zero) & (dy <= zero);
      const I4 c3 = (dx >= zero) & (dy < zero);
      cone = (c1 & 1) | (c2 & 2) | (c3 & 3);
      return;
    }
    for (std::size_t l = 0; l < H; ++l)
      cone[l] = static_cast<std::int64_t>(world.cone_of({dx[l], dy[l]}, cones));
  }

  // Adds one sensed item at offset (dx, dy) from the rover to the sums and counts of channels
  // [base, base + cones) (lane-major, already offset to this half) when within radius2.
  template <bool Fma>
  [[gnu::always_inline]] static void sense4(const RoverWorld& world, const D4& dx, const D4& dy,
                                            std::size_t cones, double radius2, bool density,
                                            double scale, std::size_t base, double* sum,
                                            double* count) {
    const D4 d2 = dx * dx + dy * dy;
    const I4 inside = d2 <= radius2;
    if (lanes::none(inside)) return;
    I4 cone;
    cones4(world, dx, dy, cones, cone);
    D4 value{};
    if (density) {
      value = d2;
      lanes::sqrt4(value);
      value *= scale;
      lanes::exp4<Fma>(value);
    }
    const D4 zero{};
    const D4 one = zero + 1.0;
    for (std::size_t c = 0; c < cones; ++c) {
      const I4 hit = inside & (cone == static_cast<std::int64_t>(c));
      D4 s;
      D4 n;
      lanes::load(s, sum + (base + c) * L);
      lanes::load(n, count + (base + c) * L);
      s += hit ? value : zero;
      n += hit ? one : zero;
      lanes::store(sum + (base + c) * L, s);
      lanes::store(count + (base + c) * L, n);
    }
  }

  // Sensor readings of `rover` in lanes [h, h + H): readings[c * L + l] for channel c.
  template <bool Fma>
  [[gnu::always_inline]] static void observe_half(const RoverWorld& world, const double* x,
                                                  const double* y, std::size_t rover, std::size_t h,
                                                  float* readings, double* scratch) {
    const RoverScenario& scenario = world.scenario_;
    const RoverSpec& spec = scenario.rovers[rover];
    const SensorSettings& sensors = scenario.sensors;
    const std::size_t cones = spec.cones;
    const std::size_t groups = scenario.poi_groups;
    const std::size_t rovers = scenario.rovers.size();
    const bool density = sensors.mode == ObservationMode::density;
    const double radius2 = spec.observation_radius * spec.observation_radius;
    const std::size_t channels = (groups + 1) * cones;
    double* sum = scratch + h;
    double* count = scratch + channels * L + h;
    for (std::size_t c = 0; c < channels; ++c) {
      std::fill_n(sum + c * L, H, 0.0);
      std::fill_n(count + c * L, H, 0.0);
    }
    D4 sx;
    D4 sy;
    lanes::load(sx, x + rover * L + h);
    lanes::load(sy, y + rover * L + h);

    const double poi_scale = world.poi_density_scale_;
    for (const Poi& poi : scenario.pois) {
      const D4 dx = poi.location.x - sx;
      const D4 dy = poi.location.y - sy;
      sense4<Fma>(world, dx, dy, cones, radius2, density, poi_scale, poi.group * cones, sum, count);
    }
    const double rover_scale = world.rover_density_scale_;
    for (std::size_t q = 0; q < rovers; ++q) {
      if (q == rover) continue;
      D4 qx;
      D4 qy;
      lanes::load(qx, x + q * L + h);
      lanes::load(qy, y + q * L + h);
      sense4<Fma>(world, qx - sx, qy - sy, cones, radius2, density, rover_scale, groups * cones,
                  sum, count);
    }

    const auto poi_total = static_cast<double>(scenario.pois.size());
    const auto rover_total = static_cast<double>(rovers);
    const D4 zero{};
    const D4 one = zero + 1.0;
    float* out = readings + h;
    for (std::size_t c = 0; c < channels; ++c) {
      D4 s;
      D4 n;
      lanes::load(s, sum + c * L);
      lanes::load(n, count + c * L);
      D4 value;
      if (density) {
        const I4 seen = n > zero;
        const D4 divisor = seen ? n : one;
        value = seen ? s / divisor : zero;
      } else {
        value = n / (c < groups * cones ? poi_total : rover_total);
      }
      F4 reading;
      lanes::narrow(reading, value);
      lanes::store(out + c * L, reading);
    }
    std::size_t next = channels;
    if (sensors.own_position) {
      F4 value;
      lanes::narrow(value, sx);
      lanes::store(out + next++ * L, value);
      lanes::narrow(value, sy);
      lanes::store(out + next++ * L, value);
    }
    if (sensors.wall_channels) {
      const double range = spec.observation_radius;
      for (std::size_t c = 0; c < cones; ++c) {
        const double angle =
            (static_cast<double>(c) + 0.5) * 2.0 * std::numbers::pi / static_cast<double>(cones);
        const Vec2 direction{std::cos(angle), std::sin(angle)};
        for (std::size_t l = 0; l < H; ++l) {
          const double d = world.wall_distance({sx[l], sy[l]}, direction, range);
          out[next * L + l] = static_cast<float>(1.0 - d / range);
        }
        ++next;
      }
    }
  }

  // Sensor readings of `rover` in lanes [0, used) (readings[c * L + l]; `used` a multiple of H,
  // the other lanes' readings are left as they were); `scratch` holds observe_scratch() doubles.
  template <bool Fma>
  [[gnu::always_inline]] static void observe(const RoverWorld& world, const double* x,
                                             const double* y, std::size_t rover, float* readings,
                                             double* scratch, std::size_t used = L) {
    for (std::size_t h = 0; h < used; h += H)
      observe_half<Fma>(world, x, y, rover, h, readings, scratch);
  }

  // Moves `rover` in lanes [h, h + H) by its action (actions[o * L + l], o = 0, 1; each
  // coordinate in [-1, 1]): scaled per the move mode, clamped into the world, stopped by walls.
  [[gnu::always_inline]] static void move_half(const RoverWorld& world, std::size_t rover,
                                               std::size_t h, const double* actions, double* x,
                                               double* y) {
    const RoverScenario& scenario = world.scenario_;
    D4 ax;
    D4 ay;
    lanes::load(ax, actions + h);
    lanes::load(ay, actions + L + h);
    lanes::clamp4(ax, -1.0, 1.0);
    lanes::clamp4(ay, -1.0, 1.0);
    D4 length = ax * ax + ay * ay;
    lanes::sqrt4(length);
    const D4 zero{};
    const I4 moving = length != zero;
    const D4 safe = moving ? length : zero + 1.0;
    D4 step;
    lanes::splat(step, scenario.rovers[rover].max_step);
    // Rescale: every move has length max_step; clip: only moves longer than 1 are shortened.
    const D4 scale =
        (scenario.move_mode == MoveMode::rescale) ? step / safe : (safe > 1.0 ? step / safe : step);
    D4 fx;
    D4 fy;
    lanes::load(fx, x + rover * L + h);
    lanes::load(fy, y + rover * L + h);
    D4 tx = fx + scale * ax;
    D4 ty = fy + scale * ay;
    lanes::clamp4(tx, 0.0, scenario.width);
    lanes::clamp4(ty, 0.0, scenario.height);
    D4 nx = moving ? tx : fx;
    D4 ny = moving ? ty : fy;
    if (!scenario.walls.empty()) stop_at_walls(world, moving, fx, fy, tx, ty, nx, ny);
    lanes::store(x + rover * L + h, nx);
    lanes::store(y + rover * L + h, ny);
  }

  // first_contact for every lane: the fraction t in [0, 1] of the move (fx, fy) -> (tx, ty) at
  // which it touches `wall`, else 2; `exact` is cleared in the lanes whose move runs along the
  // wall's line (those take the scalar path).
  [[gnu::always_inline]] static void first_contact4(const Segment& wall, double end_margin,
                                                    const D4& fx, const D4& fy, const D4& tx,
                                                    const D4& ty, D4& hit, I4& exact) {
    const D4 zero{};
    const D4 none = zero + 2.0;
    const double ex = wall.b.x - wall.a.x;
    const double ey = wall.b.y - wall.a.y;
    const D4 side_from = ex * (fy - wall.a.y) - ey * (fx - wall.a.x);
    const D4 side_to = ex * (ty - wall.a.y) - ey * (tx - wall.a.x);
    const I4 one_side =
        ((side_from > zero) & (side_to > zero)) | ((side_from < zero) & (side_to < zero));
    const D4 dx = tx - fx;
    const D4 dy = ty - fy;
    const double length2 = ex * ex + ey * ey;
    const I4 still = (dx * dx + dy * dy) == zero;
    // The common case: no lane's move reaches the wall's line (nor runs along it).
    if (length2 == 0.0 || lanes::none(~(one_side | still))) {
      hit = none;
      return;
    }
    const double margin = end_margin / std::sqrt(length2);
    const I4 along = (side_from == zero) & (side_to == zero);
    exact &= ~(along & ~one_side & ~still);
    const I4 open = one_side | still | along | (side_from == zero);
    const D4 denominator = side_from - side_to;
    const D4 t = side_from / (open ? zero + 1.0 : denominator);
    const D4 u = (((fx + t * dx) - wall.a.x) * ex + ((fy + t * dy) - wall.a.y) * ey) / length2;
    const I4 on_segment = (u >= -margin) & (u <= 1.0 + margin);
    hit = (open | ~on_segment) ? none : t;
  }

  // move_with_walls for every moving lane, exactly: the earliest contact, the back-off, and a
  // check that the stop touches nothing; a lane where any of that needs more (a move along a
  // wall, a back-off that still touches, a halving) takes the scalar function.
  [[gnu::always_inline]] static void stop_at_walls(const RoverWorld& world, const I4& moving,
                                                   const D4& fx, const D4& fy, const D4& tx,
                                                   const D4& ty, D4& nx, D4& ny) {
    const RoverScenario& scenario = world.scenario_;
    const WallSettings& settings = scenario.wall_settings;
    const D4 zero{};
    I4 exact = moving;
    D4 hit = zero + 2.0;
    for (const Segment& wall : scenario.walls) {
      D4 contact;
      first_contact4(wall, settings.end_margin, fx, fy, tx, ty, contact, exact);
      hit = contact < hit ? contact : hit;  // std::min(hit, contact)
    }
    const I4 blocked = moving & (hit <= 1.0);
    if (!lanes::none(blocked & exact)) {
      const D4 dx = tx - fx;
      const D4 dy = ty - fy;
      D4 length = dx * dx + dy * dy;
      lanes::sqrt4(length);
      const D4 safe = blocked ? length : zero + 1.0;
      const D4 t = hit - settings.backoff / safe;
      const D4 sx = fx + t * dx;
      const D4 sy = fy + t * dy;
      I4 clear = moving | ~moving;  // every lane
      I4 exact_stop = exact;
      for (const Segment& wall : scenario.walls) {
        D4 contact;
        first_contact4(wall, settings.end_margin, fx, fy, sx, sy, contact, exact_stop);
        clear &= contact > 1.0;
      }
      // t <= 0: the scalar loop never runs and the rover stays where it was.
      const I4 stays = t <= zero;
      nx = blocked ? (stays ? fx : sx) : nx;
      ny = blocked ? (stays ? fy : sy) : ny;
      exact = blocked ? (exact & (stays | (clear & exact_stop))) : exact;
    }
    for (std::size_t l = 0; l < H; ++l) {
      if (!moving[l] || exact[l]) continue;
      const Vec2 end =
          move_with_walls({fx[l], fy[l]}, {tx[l], ty[l]}, scenario.walls, scenario.wall_settings);
      nx[l] = end.x;
      ny[l] = end.y;
    }
  }

  // Moves `rover` in lanes [0, used) (a multiple of H).
  [[gnu::always_inline]] static void move(const RoverWorld& world, std::size_t rover,
                                          const double* actions, double* x, double* y,
                                          std::size_t used = L) {
    for (std::size_t h = 0; h < used; h += H)
      move_half(world, rover, h, actions, x, y);
  }

  // Adds what the POIs pay at `step` for the positions of lanes [h, h + H) to
  // objectives[o * L + l]; paid[p * L + l] (zero at the episode's start) records one-time
  // payouts.
  [[gnu::always_inline]] static void reward_half(const RoverWorld& world, const double* x,
                                                 const double* y, std::size_t step, std::size_t h,
                                                 std::int64_t* paid, double* objectives) {
    const RoverScenario& scenario = world.scenario_;
    const std::size_t rovers = scenario.rovers.size();
    const D4 zero{};
    const D4 one = zero + 1.0;
    for (std::size_t p = 0; p < scenario.pois.size(); ++p) {
      const Poi& poi = scenario.pois[p];
      if (step < poi.window_begin || step > poi.window_end) continue;
      I4 done;
      lanes::load(done, paid + p * L + h);
      D4 observers{};
      for (std::size_t r = 0; r < rovers; ++r) {
        D4 px;
        D4 py;
        lanes::load(px, x + r * L + h);
        lanes::load(py, y + r * L + h);
        const D4 dx = px - poi.location.x;
        const D4 dy = py - poi.location.y;
        observers += (dx * dx + dy * dy < world.poi_radius2_[p]) ? one : zero;
      }
      I4 pays = observers >= static_cast<double>(poi.coupling);
      if (!poi.repeat) pays &= ~done;
      lanes::store(paid + p * L + h, I4(done | pays));
      if (lanes::none(pays)) continue;
      D4 amount;
      lanes::splat(amount, poi.reward);
      amount = pays ? amount : zero;
      for (std::size_t k = world.poi_objective_offsets_[p]; k < world.poi_objective_offsets_[p + 1];
           ++k) {
        const std::size_t o = world.poi_objectives_[k];
        const ObjectiveSpec& objective = scenario.objectives[o];
        if (step < objective.first_step || step > objective.last_step) continue;
        D4 total;
        lanes::load(total, objectives + o * L + h);
        total += amount;
        lanes::store(objectives + o * L + h, total);
      }
    }
  }

  // Rewards of lanes [0, used) (a multiple of H).
  [[gnu::always_inline]] static void reward(const RoverWorld& world, const double* x,
                                            const double* y, std::size_t step, std::int64_t* paid,
                                            double* objectives, std::size_t used = L) {
    for (std::size_t h = 0; h < used; h += H)
      reward_half(world, x, y, step, h, paid, objectives);
  }
};

}  // namespace moshape::rover::detail
