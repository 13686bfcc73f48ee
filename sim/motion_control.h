// The robots' onboard controller: turns a commanded velocity into the acceleration to apply this
// step, within the specs' speed-up and brake limits and maximum speeds, optionally their jerk
// limits; and the lag of wheels that follow a setpoint. Pure functions.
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

/// As limited_linear_acceleration, and changing from the `previous` step's acceleration by at
/// most jerk_absolute_max * dt; near the target its size falls as sqrt(2 j |dv|) (dv: the
/// velocity still to gain), so that the jerk-limited ramp ends on the target instead of past it.
Vec2 jerk_limited_linear_acceleration(const Vec2& velocity, const Vec2& previous,
                                      const Vec2& target, const RobotLimits& limits, double dt);

/// The same for the rotation, with jerk_angular_max [rad/s^3].
double jerk_limited_angular_acceleration(double omega, double previous, double target_omega,
                                         const RobotLimits& limits, double dt);

/// Part [0-1] of a velocity error that a first-order lag of time constant `tau` [s] removes in
/// `dt` [s]: 1 - exp(-dt / tau), and 1 for tau = 0 (no lag).
double lag_fraction(double tau, double dt);

}  // namespace susano::sim
