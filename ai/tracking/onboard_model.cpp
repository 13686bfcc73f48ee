#include "ai/tracking/onboard_model.h"

#include <algorithm>
#include <cmath>

#include "ai/tracking/acceleration_estimator.h"

namespace susano::ai {

Eigen::Vector2d onboard_acceleration(const Eigen::Vector2d& velocity, const Eigen::Vector2d& target,
                                     const RobotLimits& limits, double dt) {
  Eigen::Vector2d goal = target;
  const double goal_speed = goal.norm();
  if (goal_speed > limits.vel_absolute_max) goal *= limits.vel_absolute_max / goal_speed;
  return clamp_acceleration(velocity, (goal - velocity) / dt, limits);
}

double onboard_angular_acceleration(double omega, double target, const RobotLimits& limits,
                                    double dt) {
  const double goal = std::clamp(target, -limits.vel_angular_max, limits.vel_angular_max);
  const double wanted = (goal - omega) / dt;
  const bool braking = omega * wanted < 0.0;
  const double limit = braking ? limits.acc_brake_angular_max : limits.acc_speedup_angular_max;
  return std::clamp(wanted, -limit, limit);
}

}  // namespace susano::ai
