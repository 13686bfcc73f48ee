// How a robot's onboard controller follows a velocity command, as the simulation protocol
// describes it: it accelerates towards the commanded velocity within its RobotLimits. Navigation
// uses it to know the velocity its own commands produce (between ticks and over a latency).
#pragma once

#include "common/geometry.h"
#include "common/robot_specs.h"

namespace susano::ai {

/// The velocity [m/s] reached from `velocity` after `dt` [s] of following `command` [m/s]:
/// the command is capped at vel_absolute_max; the change is limited elliptically, the part
/// along the motion that slows the robot down by acc_brake_absolute_max, the rest by
/// acc_speedup_absolute_max (as Susano's simulated robots do).
Vec2 follow_velocity(const Vec2& velocity, const Vec2& command, const RobotLimits& limits,
                     double dt);

/// The angular velocity [rad/s] reached from `omega` after `dt` [s] of following `command`
/// [rad/s]: capped at vel_angular_max, braking by acc_brake_angular_max, speeding up by
/// acc_speedup_angular_max.
double follow_angular_velocity(double omega, double command, const RobotLimits& limits, double dt);

}  // namespace susano::ai
