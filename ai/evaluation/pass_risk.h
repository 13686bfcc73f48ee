// The risk that a pass is intercepted: each robot's reach time to the ball's real path against
// the ball's time there, over the stretches a chipped ball is low enough to touch (TIGERs).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>

#include "ai/evaluation/pass_path.h"
#include "ai/evaluation/reach.h"
#include "ai/world_state.h"

namespace susano::ai {

/// Most robots one risk considers (both teams' ids fit).
inline constexpr int kMaxRiskRobots = 32;

/// How interceptions are judged. Rationale and sources: docs/ai/evaluation.md.
struct PassRiskParams {
  /// How the interceptors move (a reaction time, limits).
  ReachParams reach;
  /// [s] Risk 1 for a robot on the path no later than the ball, falling linearly to 0 for one
  /// this much later (Susano's choice).
  double time_scale = 0.2;
  /// Points tried on each touchable stretch from a robot's nearest point to its end.
  int samples = 3;
};

/// The most dangerous interceptor of a pass.
struct PassRisk {
  double risk = 0.0;  // [0, 1]
  /// [s] Ball time minus the robot's reach time at its best point (positive: it is first);
  /// -infinity when no robot comes near.
  double margin = -std::numeric_limits<double>::infinity();
  int robot = -1;             // index into the robots given, -1: none in reach
  Vec2 point = Vec2::Zero();  // [m] where it gets the ball
};

/// The risk that one of the first kMaxRiskRobots `robots` (but `ignore`) gets its centre within
/// `within` [m] (robot radius + ball radius) of `path` in time. Allocation-free.
PassRisk pass_risk(const PassPath& path, std::span<const TrackedRobot> robots, double within,
                   const PassRiskParams& params = {},
                   std::optional<std::uint32_t> ignore = std::nullopt);

}  // namespace susano::ai
