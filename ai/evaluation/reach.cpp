// Reach distance and time in closed form: a brake phase when moving away, a speed-up phase up to
// the speed cap, a cruise. Symbols: s distance, v0 initial speed, a speed-up, a_b braking, v_m cap.
#include "ai/evaluation/reach.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace susano::ai {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Below this [m] a target counts as reached (no line to project on).
constexpr double kMinDistance = 1e-9;

bool usable(const BangBangLimits& l) {
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  return positive(l.acc_speedup) && positive(l.acc_brake) && positive(l.max_speed);
}

double finite_or_zero(double x) {
  return std::isfinite(x) ? x : 0.0;
}

/// From 0 <= v0 <= v_m: s(t) = v0 t + a t^2 / 2 until v_m, then v_m t.
double forward_distance(double t, double v0, const BangBangLimits& l) {
  const double t_up = (l.max_speed - v0) / l.acc_speedup;
  if (t <= t_up) return v0 * t + 0.5 * l.acc_speedup * t * t;
  const double d_up = (l.max_speed * l.max_speed - v0 * v0) / (2.0 * l.acc_speedup);
  return d_up + l.max_speed * (t - t_up);
}

/// Inverse of forward_distance for s >= 0.
double forward_time(double s, double v0, const BangBangLimits& l) {
  const double d_up = (l.max_speed * l.max_speed - v0 * v0) / (2.0 * l.acc_speedup);
  if (s <= d_up) return (std::sqrt(v0 * v0 + 2.0 * l.acc_speedup * s) - v0) / l.acc_speedup;
  return (l.max_speed - v0) / l.acc_speedup + (s - d_up) / l.max_speed;
}

}  // namespace

double reach_distance(double t, double v0, const BangBangLimits& limits) {
  const double time = finite_or_zero(t);
  if (time <= 0.0 || !usable(limits)) return 0.0;
  double v = finite_or_zero(v0);
  if (v < 0.0) {
    // Moving away: brake to rest (covering -v^2 / (2 a_b)), then forward from rest.
    const double t_brake = -v / limits.acc_brake;
    if (time <= t_brake) return v * time + 0.5 * limits.acc_brake * time * time;
    return -v * v / (2.0 * limits.acc_brake) + forward_distance(time - t_brake, 0.0, limits);
  }
  v = std::min(v, limits.max_speed);  // the onboard controller caps the speed
  return forward_distance(time, v, limits);
}

double reach_time(double distance, double v0, const BangBangLimits& limits) {
  const double s = finite_or_zero(distance);
  if (s <= 0.0) return 0.0;
  if (!usable(limits)) return kInfinity;
  double v = finite_or_zero(v0);
  if (v < 0.0) {
    const double t_brake = -v / limits.acc_brake;
    return t_brake + forward_time(s + v * v / (2.0 * limits.acc_brake), 0.0, limits);
  }
  v = std::min(v, limits.max_speed);
  return forward_time(s, v, limits);
}

double arrival_time(const Vec2& position, const Vec2& velocity, const Vec2& target,
                    const RobotLimits& limits) {
  const Vec2 d = target - position;
  const double distance = d.norm();
  // The limits converted once for both axes (the roles' cost matrix calls this every tick for
  // every robot and role).
  const BangBangLimits l = bang_bang_limits(limits);
  if (!(distance > kMinDistance)) return BangBangAxis(0.0, velocity.norm()).time(l);
  const Vec2 u = d / distance;
  const double along = BangBangAxis(distance, velocity.dot(u)).time(l);
  const double across = BangBangAxis(0.0, cross(u, velocity)).time(l);
  return std::max(along, across);
}

double robot_reach_time(const TrackedRobot& robot, const Vec2& point, double within,
                        const ReachParams& params) {
  const Vec2 to_point = point - robot.position;
  if (to_point.squaredNorm() <= within * within) return 0.0;
  const double reaction = std::max(0.0, finite_or_zero(params.reaction_time));
  const Vec2 coasted = robot.position + robot.velocity * reaction;
  const Vec2 rest = point - coasted;
  const double distance = rest.norm();
  if (distance <= within) return reaction;
  const double along = robot.velocity.dot(rest) / distance;
  return reaction + reach_time(distance - within, along, bang_bang_limits(params.limits));
}

}  // namespace susano::ai
