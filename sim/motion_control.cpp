#include "sim/motion_control.h"

#include <algorithm>
#include <cmath>

namespace susano::sim {

namespace {
// Below this speed [m/s] the robot has no direction of motion to brake along.
constexpr double kStandstillSpeed = 1e-6;
// An acceleration whose square is below this fraction of the smaller limit's square is allowed
// without computing the ellipse; the margin keeps rounding from ever deciding otherwise.
constexpr double kInsideMargin = 1.0 - 1e-9;
}  // namespace

Vec2 limited_linear_acceleration(const Vec2& velocity, const Vec2& target,
                                 const RobotLimits& limits, double dt) {
  Vec2 goal = target;
  if (goal.squaredNorm() > limits.vel_absolute_max * limits.vel_absolute_max) {
    goal *= limits.vel_absolute_max / goal.norm();
  }

  const Vec2 wanted = (goal - velocity) / dt;
  // Well inside the smaller limit the wanted acceleration is allowed whatever the direction:
  // the answer below would be `wanted` too, found without its square roots.
  const double inner = std::min(limits.acc_speedup_absolute_max, limits.acc_brake_absolute_max);
  if (wanted.squaredNorm() < kInsideMargin * inner * inner) return wanted;
  const double speed = velocity.norm();
  if (speed < kStandstillSpeed) {
    const double norm = wanted.norm();
    const double limit = limits.acc_speedup_absolute_max;
    return norm > limit ? Vec2(wanted * (limit / norm)) : wanted;
  }

  // Split into the part along the motion and the part across it.
  const Vec2 along_dir = velocity / speed;
  const double along = wanted.dot(along_dir);
  const Vec2 across = wanted - along * along_dir;
  const double along_limit =
      along < 0.0 ? limits.acc_brake_absolute_max : limits.acc_speedup_absolute_max;
  const double across_limit = limits.acc_speedup_absolute_max;
  // Inside the ellipse of allowed accelerations? Otherwise scale onto its boundary.
  const double ratio = std::hypot(along / along_limit, across.norm() / across_limit);
  if (ratio <= 1.0) return wanted;
  return wanted / ratio;
}

double limited_angular_acceleration(double omega, double target_omega, const RobotLimits& limits,
                                    double dt) {
  const double goal = std::clamp(target_omega, -limits.vel_angular_max, limits.vel_angular_max);
  const double wanted = (goal - omega) / dt;
  // Slowing the current rotation down uses the brake limit.
  const bool braking = omega * wanted < 0.0;
  const double limit = braking ? limits.acc_brake_angular_max : limits.acc_speedup_angular_max;
  return std::clamp(wanted, -limit, limit);
}

Vec2 jerk_limited_linear_acceleration(const Vec2& velocity, const Vec2& previous,
                                      const Vec2& target, const RobotLimits& limits, double dt) {
  Vec2 wanted = limited_linear_acceleration(velocity, target, limits, dt);
  Vec2 goal = target;
  const double goal_speed = goal.norm();
  if (goal_speed > limits.vel_absolute_max) goal *= limits.vel_absolute_max / goal_speed;
  // Ramping the acceleration a down at the jerk limit j takes a^2 / (2 j) of velocity.
  const double landing = std::sqrt(2.0 * limits.jerk_absolute_max * (goal - velocity).norm());
  const double size = wanted.norm();
  if (size > landing) wanted *= landing / size;
  Vec2 change = wanted - previous;
  const double step = limits.jerk_absolute_max * dt;
  const double change_size = change.norm();
  if (change_size > step) change *= step / change_size;
  return previous + change;
}

double jerk_limited_angular_acceleration(double omega, double previous, double target_omega,
                                         const RobotLimits& limits, double dt) {
  double wanted = limited_angular_acceleration(omega, target_omega, limits, dt);
  const double goal = std::clamp(target_omega, -limits.vel_angular_max, limits.vel_angular_max);
  const double landing = std::sqrt(2.0 * limits.jerk_angular_max * std::abs(goal - omega));
  wanted = std::clamp(wanted, -landing, landing);
  const double step = limits.jerk_angular_max * dt;
  return previous + std::clamp(wanted - previous, -step, step);
}

double lag_fraction(double tau, double dt) {
  if (!(tau > 0.0)) return 1.0;
  return 1.0 - std::exp(-dt / tau);
}

}  // namespace susano::sim
