// A shot at the opponent's goal from a point: the open part of the goal past both teams' robots
// (opponents grown by how far they get while the ball travels), the best target, and its rating.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>

#include "ai/evaluation/open_angles.h"
#include "ai/evaluation/reach.h"
#include "ai/world_state.h"
#include "common/ball_model.h"

namespace susano::ai {

/// How shots are judged. Rationale and sources: docs/ai/evaluation.md.
struct ShotParams {
  /// [m] Aim this far inside each post: the ball's radius and 2 cm of aim error (Susano's choice).
  double post_margin = 0.04;
  /// [m/s] Kick speed for the ball's travel time: under the rules' 6.5 m/s limit (Susano's choice).
  double shot_speed = 6.0;
  /// Opponents are grown by the distance they can cover before the ball passes them (TIGERs).
  bool inflate_by_reach = true;
  /// [m] Most an opponent is grown by (Susano's choice).
  double max_inflation = 1.0;
  /// How opponents move (reaction time, limits) for the growth and the keeper's reach.
  ReachParams opponent_reach;
  /// Our own robots (but the shooter) block too, as they stand.
  bool our_robots_block = true;
  /// [rad] An open angle this wide rates 1: about 0.3 rad is nearly always a goal (TIGERs,
  /// Thunderbots).
  double good_open_angle = 0.3;
  /// [m] Up to this distance to the target the distance does not lower the rating...
  double full_rating_distance = 2.0;
  /// [m] ...falling linearly to 0 here: the ball slows and the keeper has time (Susano's choice).
  double zero_rating_distance = 8.0;
  /// [s] Keeper term: 0.5 when their keeper reaches the shot line with the ball, 1 (0) when this
  /// much later (earlier) (Susano's choice).
  double keeper_time_scale = 0.2;
};

/// The best shot from a point.
struct Shot {
  bool open = false;           // some part of the goal is open
  Vec2 target = Vec2::Zero();  // [m] middle of the widest open interval, on the goal line
  double direction = 0.0;      // [rad] absolute, from the point to the target
  double open_angle = 0.0;     // [rad] width of the widest open interval
  double total_open = 0.0;     // [rad] sum of all open intervals
  double distance = 0.0;       // [m] to the target
  /// [s] of the ball at shot_speed to the target (infinity: it stops before).
  double ball_time = std::numeric_limits<double>::infinity();
  /// [s] their keeper's reach time to the shot line minus the ball's (positive: late);
  /// infinity without a keeper on the field.
  double keeper_slack = std::numeric_limits<double>::infinity();
  double angle_factor = 0.0;     // min(1, open_angle / good_open_angle)
  double distance_factor = 0.0;  // 1 near, 0 far
  double keeper_factor = 0.0;    // 1 when the keeper is late, 0 when early
  double rating = 0.0;           // product of the three factors, in [0, 1]
};

/// The goal mouth on the side of `sign` (+1: the opponent's, -1: ours), shrunk by `post_margin`
/// [m] at each post, from its -y end to its +y end.
Segment goal_mouth(const FieldGeometry& field, int sign, double post_margin);

/// The shot at the opponent's goal from `from` [m] (none from on or behind its goal line), past
/// every robot of `world` but our `shooter`. Allocation-free.
Shot evaluate_shot(const WorldState& world, const BallModel& model, const Vec2& from,
                   std::optional<std::uint32_t> shooter, const ShotParams& params = {});

}  // namespace susano::ai
