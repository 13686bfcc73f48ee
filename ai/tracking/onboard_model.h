// The AI's model of its robots' onboard controllers: the acceleration with which a robot
// follows a commanded velocity, within the speed-up and brake limits of its specs (the part
// along the motion that slows it down may use the brake limit, the rest the speed-up limit).
// The tracker uses it to predict our own robots over the vision delay from what we commanded.
#pragma once

#include <Eigen/Core>

#include "common/robot_specs.h"

namespace susano::ai {

/// Linear acceleration [m/s^2] that takes `velocity` [m/s] towards `target` [m/s] (first
/// clamped to the top speed) over `dt` [s], scaled onto the ellipse of allowed accelerations.
Eigen::Vector2d onboard_acceleration(const Eigen::Vector2d& velocity, const Eigen::Vector2d& target,
                                     const RobotLimits& limits, double dt);

/// Angular acceleration [rad/s^2] that takes `omega` [rad/s] towards `target` [rad/s] (first
/// clamped to the top angular speed) over `dt` [s]: the brake limit when slowing a rotation,
/// else the speed-up limit.
double onboard_angular_acceleration(double omega, double target, const RobotLimits& limits,
                                    double dt);

}  // namespace susano::ai
