// The seed's free passing lane (TDP Fig. 5): is any robot standing on the ball's line from the
// passer to a receiver?
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "ai/world_state.h"

namespace susano::ai {

/// What counts as on the line.
struct PassingLaneParams {
  /// [m] Room beyond touching for vision and aim errors (Susano's choice).
  double clearance = 0.03;
};

/// How many of `robots` (but `ignore`, when given) block the ball's line from `from` to `to`
/// [m]: their centre within robot_radius + ball_radius + clearance [m] of the segment.
int lane_blockers(const Vec2& from, const Vec2& to, std::span<const TrackedRobot> robots,
                  double robot_radius, double ball_radius, const PassingLaneParams& params = {},
                  std::optional<std::uint32_t> ignore = std::nullopt);

/// The seed's test: no opponent of `world` on the line from the ball to `to` [m].
bool passing_lane_free(const WorldState& world, const Vec2& to,
                       const PassingLaneParams& params = {});

}  // namespace susano::ai
