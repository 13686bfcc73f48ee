// The usual cost of a role: each robot's time to reach the role's position and stop there.
#pragma once

#include <span>

#include "ai/world_state.h"
#include "common/robot_specs.h"

namespace susano::ai {

/// Fills `costs` (robots x targets, row-major, at least that long) with bang_bang_time_2d from
/// each robot's position and velocity to each target [s]. Does nothing when `costs` is short.
void fill_time_costs(std::span<const TrackedRobot> robots, std::span<const Vec2> targets,
                     const RobotLimits& limits, std::span<double> costs);

}  // namespace susano::ai
