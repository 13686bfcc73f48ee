// Where our keeper stands: on the bisector of the shot cone from the ball to our goal, as deep
// as covers the cone within its limits; the point to meet a shot on goal; when to clear the ball.
#pragma once

#include <optional>

#include "ai/ball_prediction.h"
#include "ai/world_state.h"
#include "common/field_geometry.h"

namespace susano::ai {

/// The keeper's constants. Rationale and sources: docs/ai/evaluation.md.
struct GoalieParams {
  /// [m] Farthest the keeper goes out along the bisector: narrows the cone, still reaches both
  /// posts, stays in the Division B defense area (Susano's choice).
  double max_depth = 0.4;
  /// [m] Least distance of its centre in front of the goal line: a robot radius and 1 cm.
  double goal_line_clearance = 0.1;
  /// [m/s] A slower ball is no shot (it is cleared or picked up instead; Susano's choice).
  double shot_min_speed = 0.5;
  /// [m] A crossing this far outside a post still counts (ball radius, prediction error).
  double shot_post_margin = 0.1;
  /// [m/s] A ball this slow in our defense area is cleared: the seed's V_stop (TDP eq. (8)).
  double clear_max_speed = 0.3;
  /// [m] ...and at least this far inside it (negative: also just outside; Susano's choice).
  double clear_area_margin = 0.0;
};

/// The keeper's position against a ball.
struct GoaliePosition {
  Vec2 position = Vec2::Zero();  // [m] where the keeper's centre goes
  Vec2 aim = Vec2::Zero();       // [m] where the cone's bisector meets the goal line
  double half_angle = 0.0;       // [rad] half the angle of the goal seen from the ball
  double depth = 0.0;            // [m] of `position` from `aim` along the bisector
  double cover_depth = 0.0;      // [m] the depth at which a keeper covers the whole cone
  bool covers = false;           // the keeper at `position` covers the whole cone
};

/// On the bisector of the angle our goal spans from `ball` [m], at the covering depth within
/// the limits; for a ball on or behind our goal line, in front of the nearer post.
GoaliePosition goalie_position(const FieldGeometry& field, const Vec2& ball,
                               const GoalieParams& params = {});

/// Where a moving ball crosses our goal line.
struct GoalCrossing {
  Vec2 point = Vec2::Zero();  // [m] on the goal line
  double distance = 0.0;      // [m] of the ball until then
  double time = 0.0;          // [s] until then
  double speed = 0.0;         // [m/s] then
};

/// Where `ball`'s path crosses our goal line if it is a shot (fast enough, between the widened
/// posts, before it stops); otherwise nullopt.
std::optional<GoalCrossing> shot_on_goal(const BallTrajectory& ball, const FieldGeometry& field,
                                         const GoalieParams& params = {});

/// [m] Where the keeper at `keeper` [m] meets the shot: the nearest point of the ball's path
/// between max_depth and goal_line_clearance in front of the goal line.
Vec2 shot_block_point(const BallTrajectory& ball, const GoalCrossing& crossing, const Vec2& keeper,
                      const FieldGeometry& field, const GoalieParams& params = {});

/// Whether the keeper should clear the ball.
struct ClearDecision {
  bool clear = false;    // visible, on the ground, in our defense area and slow
  bool in_area = false;  // in our defense area (by clear_area_margin)
  bool slow = false;     // at most clear_max_speed
};
/// Whether `ball` lies slow in our defense area.
ClearDecision ball_to_clear(const FieldGeometry& field, const TrackedBall& ball,
                            const GoalieParams& params = {});

}  // namespace susano::ai
