// The robots' onboard controller: turns a commanded velocity into the acceleration to apply this
// step, within the specs' speed-up and brake limits and maximum speeds. Pure functions.
#pragma once

#include "common/geometry.h"
#include "common/robot_specs.h"

namespace susano::sim {

/// Linear acceleration [m/s^2] that moves `velocity` towards `target` in one step of `dt`,
/// limited elliptically: the part along the current motion that slows the robot down may use
/// the brake limit, the rest the speed-up limit. `target` is first clamped to the maximum speed.
Vec2 limited_linear_acceleration(const Vec2& velocity, const Vec2& target,
                                 const RobotLimits& limits, double dt);

/// Angular acceleration [rad/s^2] that moves `omega` towards `target_omega` in one step, braking
/// with the angular brake limit and speeding up with the angular speed-up limit.
double limited_angular_acceleration(double omega, double target_omega, const RobotLimits& limits,
                                    double dt);

}  // namespace susano::sim
