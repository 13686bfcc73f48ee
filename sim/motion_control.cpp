#include "sim/motion_control.h"

#include <algorithm>
#include <cmath>

namespace susano::sim {

namespace {
// Below this speed [m/s] the robot has no direction of motion to brake along.
constexpr double kStandstillSpeed = 1e-6;
}  // namespace

Vec2 limited_linear_acceleration(const Vec2& velocity, const Vec2& target,
                                 const RobotLimits& limits, double dt) {
  Vec2 goal = target;
  const double goal_speed = goal.norm();
  if (goal_speed > limits.vel_absolute_max) goal *= limits.vel_absolute_max / goal_speed;

  const Vec2 wanted = (goal - velocity) / dt;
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

}  // namespace susano::sim
