// The onboard velocity controller of the simulation protocol's robots, one step at a time.
#include "ai/navigation/robot_model.h"

#include <algorithm>
#include <cmath>

namespace susano::ai {

namespace {
// Below this speed [m/s] the robot has no direction of motion to brake along.
constexpr double kStandstillSpeed = 1e-6;
}  // namespace

Vec2 follow_velocity(const Vec2& velocity, const Vec2& command, const RobotLimits& limits,
                     double dt) {
  if (!(dt > 0.0)) return velocity;
  Vec2 goal = command;
  const double goal_speed = goal.norm();
  if (goal_speed > limits.vel_absolute_max && goal_speed > 0.0) {
    goal *= limits.vel_absolute_max / goal_speed;
  }
  const Vec2 change = goal - velocity;
  const double speed = velocity.norm();
  if (speed < kStandstillSpeed) {
    const double n = change.norm();
    const double max = limits.acc_speedup_absolute_max * dt;
    return n > max ? Vec2(velocity + change * (max / n)) : goal;
  }
  const Vec2 along_dir = velocity / speed;
  const double along = change.dot(along_dir);
  const Vec2 across = change - along * along_dir;
  const double along_limit =
      (along < 0.0 ? limits.acc_brake_absolute_max : limits.acc_speedup_absolute_max) * dt;
  const double across_limit = limits.acc_speedup_absolute_max * dt;
  // sqrt of the sum of squares, not std::hypot: the terms are far from overflow, and hypot
  // costs several times as much.
  const double along_ratio = along / along_limit;
  const double across_ratio = across.norm() / across_limit;
  const double ratio = std::sqrt(along_ratio * along_ratio + across_ratio * across_ratio);
  return ratio <= 1.0 ? goal : Vec2(velocity + change / ratio);
}

double follow_angular_velocity(double omega, double command, const RobotLimits& limits, double dt) {
  if (!(dt > 0.0)) return omega;
  const double goal = std::clamp(command, -limits.vel_angular_max, limits.vel_angular_max);
  const double change = goal - omega;
  const bool braking = omega * change < 0.0;
  const double max = (braking ? limits.acc_brake_angular_max : limits.acc_speedup_angular_max) * dt;
  return omega + std::clamp(change, -max, max);
}

}  // namespace susano::ai
