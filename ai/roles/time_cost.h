// The usual cost of a role: each robot's time to reach the role's position and stop there.
#pragma once

#include <span>

#include "ai/world_state.h"
#include "common/robot_specs.h"

namespace susano::ai {

/// How a robot's time to a target is estimated.
enum class TimeCostModel {
  /// arrival_time (along and across the line, closed forms): about 30 ns a pair.
  kStraightLine,
  /// bang_bang_time_2d (the synchronized axes): exact for the motion model, about 1 us a pair.
  kSynchronized,
};

/// [s] A robot's time from `position` [m] at `velocity` [m/s] to `target` [m], at rest there.
double time_cost(const Vec2& position, const Vec2& velocity, const Vec2& target,
                 const RobotLimits& limits, TimeCostModel model = TimeCostModel::kStraightLine);

/// Fills `costs` (robots x targets, row-major, at least that long) with time_cost from each
/// robot to each target [s]. Does nothing when `costs` is short.
void fill_time_costs(std::span<const TrackedRobot> robots, std::span<const Vec2> targets,
                     const RobotLimits& limits, std::span<double> costs,
                     TimeCostModel model = TimeCostModel::kStraightLine);

}  // namespace susano::ai
