// How soon a robot can be somewhere: flat out without stopping (a blocker, an interceptor: the
// opponent model of the shot, pass and threat ratings), or arriving at rest (a receiver, a role).
#pragma once

#include "ai/bang_bang.h"
#include "ai/world_state.h"
#include "common/robot_specs.h"

namespace susano::ai {

/// How another robot is assumed to move.
struct ReachParams {
  /// [s] It keeps its velocity this long before it reacts (TIGERs use about 0.1 s).
  double reaction_time = 0.1;
  /// Its limits; an opponent's are unknown, so ours by default.
  RobotLimits limits;
};

/// [m] Distance covered in `t` [s] from `v0` [m/s] along the way (negative: moving away, which
/// brakes first), speeding up at acc_speedup to max_speed and never braking; 0 for t <= 0.
double reach_distance(double t, double v0, const BangBangLimits& limits);
/// [s] Time to cover `distance` [m] as reach_distance moves (its inverse): 0 for distance <= 0,
/// +infinity when a limit is not positive.
double reach_time(double distance, double v0, const BangBangLimits& limits);

/// [s] Until `robot` has its centre within `within` [m] of `point` [m]: it coasts for
/// reaction_time, then goes flat out along the line (ignoring its speed across it).
double robot_reach_time(const TrackedRobot& robot, const Vec2& point, double within,
                        const ReachParams& params);

/// [s] From `position` [m] at `velocity` [m/s] to rest on `target` [m]: the larger bang-bang time
/// along and across the line; a closed-form lower bound of bang_bang_time_2d.
double arrival_time(const Vec2& position, const Vec2& velocity, const Vec2& target,
                    const RobotLimits& limits);

}  // namespace susano::ai
