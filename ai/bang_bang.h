// How long a robot needs to reach a point and stop there, with bang-bang (trapezoidal) motion
// under its acceleration, braking and speed limits: the robot side of interception.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/geometry.h"
#include "common/robot_specs.h"

namespace susano::ai {

/// Limits of one axis of motion: a robot's RobotLimits, or a share of them for one axis.
struct BangBangLimits {
  double acc_speedup = 3.0;  // [m/s^2] acceleration while speeding up
  double acc_brake = 6.0;    // [m/s^2] deceleration while braking
  double max_speed = 3.0;    // [m/s]
};

/// The translational limits of `limits` (acc_speedup_absolute_max, acc_brake_absolute_max,
/// vel_absolute_max).
inline BangBangLimits bang_bang_limits(const RobotLimits& limits) {
  return {limits.acc_speedup_absolute_max, limits.acc_brake_absolute_max, limits.vel_absolute_max};
}

/// Time [s] to travel `distance` [m] along an axis and arrive at rest, starting at
/// `initial_speed_along` [m/s] (positive towards the target; both may be negative), with the
/// time-optimal bang-bang profile: brake first when moving away or too fast to stop in time (then
/// come back), otherwise speed up, cruise at max_speed if reached, and brake to stop on the point.
/// A start above max_speed brakes down to it first (the onboard controller caps the speed).
/// 0 when already there at rest; +infinity when a limit is not positive (or not finite) and
/// there is somewhere to go; non-finite inputs count as 0.
double bang_bang_time(double distance, double initial_speed_along, const BangBangLimits& limits);
/// Time [s] to cover `s` >= 0 [m] from `v0` >= 0 [m/s] (towards the target) with usable limits
/// (all positive and finite): the closed form at the core of bang_bang_time, inline because the
/// split searches of two-axis motion call it thousands of times a tick. Symbols: a_u speed-up,
/// a_b braking, v_m max speed.
inline double bang_bang_time_ahead(double s, double v0, const BangBangLimits& l) {
  const double a_u = l.acc_speedup;
  const double a_b = l.acc_brake;
  const double v_m = l.max_speed;
  // From speed 0 <= w <= v_m with the stopping distance within d: speed up to the peak speed,
  // cruise if the peak is capped, brake. Triangle: (v_p^2 - w^2) / (2 a_u) + v_p^2 / (2 a_b) = d.
  const auto speed_up_then_brake = [&](double d, double w) {
    const double v_peak = std::sqrt((2.0 * a_u * a_b * d + a_b * w * w) / (a_u + a_b));
    if (v_peak <= v_m) return (v_peak - w) / a_u + v_peak / a_b;
    // Trapezoid: speed up to v_m, cruise, brake.
    const double d_up = (v_m * v_m - w * w) / (2.0 * a_u);
    const double d_brake = v_m * v_m / (2.0 * a_b);
    return (v_m - w) / a_u + v_m / a_b + std::max(0.0, d - d_up - d_brake) / v_m;
  };
  const double d_stop = v0 * v0 / (2.0 * a_b);
  if (d_stop >= s) {
    // Too fast to stop in time: brake at once, overshoot by d_stop - s, come back from rest.
    const double back = d_stop - s;
    return v0 / a_b + (back > 0.0 ? speed_up_then_brake(back, 0.0) : 0.0);
  }
  if (v0 > v_m) {
    // Above the speed cap: brake to v_m, cruise, brake to rest on the point. Stopping from v0
    // fits in s, so stopping from v_m after the slow-down fits in the rest.
    const double d_slow = (v0 * v0 - v_m * v_m) / (2.0 * a_b);
    const double d_brake = v_m * v_m / (2.0 * a_b);
    return (v0 - v_m) / a_b + std::max(0.0, s - d_slow - d_brake) / v_m + v_m / a_b;
  }
  return speed_up_then_brake(s, v0);
}
/// One axis of bang_bang_time with its inputs normalised once (non-finite ones as 0, the target
/// ahead), for the split searches that evaluate it under many shares of the limits:
/// BangBangAxis(d, v).time(l) is bang_bang_time(d, v, l), bit for bit.
class BangBangAxis {
 public:
  BangBangAxis(double distance, double initial_speed_along)
      : s_(std::isfinite(distance) ? distance : 0.0),
        v_(std::isfinite(initial_speed_along) ? initial_speed_along : 0.0) {
    if (s_ < 0.0) {
      s_ = -s_;
      v_ = -v_;
    }
  }
  /// With kFiniteLimits the limits are known to be finite (a share of usable ones), so that
  /// only their signs need a test.
  template <bool kFiniteLimits = false>
  double time(const BangBangLimits& l) const {
    if (s_ == 0.0 && v_ == 0.0) return 0.0;
    const bool ok = kFiniteLimits ? l.acc_speedup > 0.0 && l.acc_brake > 0.0 && l.max_speed > 0.0
                                  : usable(l);
    if (!ok) return std::numeric_limits<double>::infinity();
    if (v_ < 0.0) {
      // Moving away: brake to rest first, which adds the braking distance to the way back.
      const double t_brake = -v_ / l.acc_brake;
      return t_brake + bang_bang_time_ahead(s_ + v_ * v_ / (2.0 * l.acc_brake), 0.0, l);
    }
    return bang_bang_time_ahead(s_, v_, l);
  }
  /// True when every limit is positive and finite.
  static bool usable(const BangBangLimits& l) {
    const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
    return positive(l.acc_speedup) && positive(l.acc_brake) && positive(l.max_speed);
  }

 private:
  double s_;  // [m] distance, >= 0
  double v_;  // [m/s] initial speed towards the target
};

/// The same with a robot's translational limits.
inline double bang_bang_time(double distance, double initial_speed_along,
                             const RobotLimits& limits) {
  return BangBangAxis(distance, initial_speed_along).time(bang_bang_limits(limits));
}

/// Time [s] for a robot at `from` [m] moving at `initial_velocity` [m/s] to reach `to` [m] and
/// stop there, by the synchronized-axes method (TIGERs' BangBangTrajectory2D): the limits are
/// split between x and y as cos(a) and sin(a), each axis moves by bang_bang_time, and a is found
/// by bisection so that both axes arrive together (why not the per-axis maximum: docs/ai.md
/// section 7).
double bang_bang_time_2d(const Vec2& from, const Vec2& to, const Vec2& initial_velocity,
                         const RobotLimits& limits);

/// The best split of two-axis motion found by a split search: the smallest arrival time seen
/// and the share at which it was seen.
struct ShareSplit {
  double time = std::numeric_limits<double>::infinity();  // [s] max(t_x, t_y)
  double share = 0.0;                                      // c, the share of the limits for x
};

/// The split search of two-axis bang-bang motion. The share c = cos(a) of the limits goes to x
/// and sqrt(1 - c^2) = sin(a) to y; `times(c, t_x, t_y)` gives both axes' times. g(c) = t_x - t_y
/// falls with c, from +infinity at 0 to -infinity at 1, and max(t_x, t_y) is smallest at the
/// crossing: from `first` (inside (0, 1)), bisection until both ends of the bracket are finite,
/// then regula falsi (Illinois) on them, until |g| <= `tolerance` [s] or `max_iterations`.
template <typename Times>
ShareSplit best_share_split(double first, int max_iterations, double tolerance, Times times) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = 0.0, g_lo = kInf;   // g > 0: x needs more
  double hi = 1.0, g_hi = -kInf;  // g < 0: y needs more
  double c = first;
  ShareSplit best{kInf, first};
  int kept_side = 0;  // Illinois: which end stayed the last time
  for (int i = 0; i < max_iterations; ++i) {
    double tx = 0.0, ty = 0.0;
    times(c, tx, ty);
    const double t = std::max(tx, ty);
    if (t < best.time) best = {t, c};
    const double g = tx - ty;
    if (std::abs(g) <= tolerance || std::isnan(g)) break;
    if (g > 0.0) {
      lo = c;
      g_lo = g;
      if (kept_side == 1) g_hi *= 0.5;
      kept_side = 1;
    } else {
      hi = c;
      g_hi = g;
      if (kept_side == -1) g_lo *= 0.5;
      kept_side = -1;
    }
    c = std::isfinite(g_lo) && std::isfinite(g_hi) ? lo + (hi - lo) * g_lo / (g_lo - g_hi)
                                                    : 0.5 * (lo + hi);
    if (!(c > lo && c < hi)) c = 0.5 * (lo + hi);
  }
  return best;
}

}  // namespace susano::ai
