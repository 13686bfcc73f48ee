// How long a robot needs to reach a point and stop there, with bang-bang (trapezoidal) motion
// under its acceleration, braking and speed limits: the robot side of interception.
#pragma once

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
BangBangLimits bang_bang_limits(const RobotLimits& limits);

/// Time [s] to travel `distance` [m] along an axis and arrive at rest, starting at
/// `initial_speed_along` [m/s] (positive towards the target; both may be negative), with the
/// time-optimal bang-bang profile: brake first when moving away or too fast to stop in time (then
/// come back), otherwise speed up, cruise at max_speed if reached, and brake to stop on the point.
/// A start above max_speed brakes down to it first (the onboard controller caps the speed).
/// 0 when already there at rest; +infinity when a limit is not positive (or not finite) and
/// there is somewhere to go; non-finite inputs count as 0.
double bang_bang_time(double distance, double initial_speed_along, const BangBangLimits& limits);
/// The same with a robot's translational limits.
double bang_bang_time(double distance, double initial_speed_along, const RobotLimits& limits);

/// Time [s] for a robot at `from` [m] moving at `initial_velocity` [m/s] to reach `to` [m] and
/// stop there, by the synchronized-axes method (TIGERs' BangBangTrajectory2D): the limits are
/// split between x and y as cos(a) and sin(a), each axis moves by bang_bang_time, and a is found
/// by bisection so that both axes arrive together (why not the per-axis maximum: docs/ai.md
/// section 7).
double bang_bang_time_2d(const Vec2& from, const Vec2& to, const Vec2& initial_velocity,
                         const RobotLimits& limits);

}  // namespace susano::ai
