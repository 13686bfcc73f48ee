// Keeper geometry: the cone from the ball to the posts, its bisector, the depth at which a disc
// of the robot's radius touches both edges (r / sin(half angle) from the ball), and the clamps.
#include "ai/evaluation/goalie_position.h"

#include <algorithm>
#include <cmath>

namespace susano::ai {

namespace {

/// [m] A ball closer than this to the goal line (or behind it) has no cone to cover.
constexpr double kMinConeDepth = 1e-6;

/// The keeper in front of the goal line at the ball's y, kept between the posts.
GoaliePosition at_post(const FieldGeometry& field, const Vec2& ball, const GoalieParams& params) {
  const Vec2 goal = field.goal_center(-1);
  const double half_width = field.goal_width / 2.0;
  GoaliePosition g;
  g.aim = Vec2(goal.x(), std::clamp(ball.y(), -half_width, half_width));
  g.position = g.aim + Vec2(params.goal_line_clearance, 0.0);
  g.depth = params.goal_line_clearance;
  return g;
}

}  // namespace

GoaliePosition goalie_position(const FieldGeometry& field, const Vec2& ball,
                               const GoalieParams& params) {
  const Vec2 goal = field.goal_center(-1);
  if (!is_finite(ball) || ball.x() <= goal.x() + kMinConeDepth) return at_post(field, ball, params);
  const double half_width = field.goal_width / 2.0;
  const Vec2 e1 = (Vec2(goal.x(), -half_width) - ball).normalized();
  const Vec2 e2 = (Vec2(goal.x(), half_width) - ball).normalized();
  const Vec2 bisector = (e1 + e2).normalized();  // points at the goal line (x < 0)
  GoaliePosition g;
  g.half_angle = 0.5 * std::acos(std::clamp(e1.dot(e2), -1.0, 1.0));
  const double to_line = (goal.x() - ball.x()) / bisector.x();  // ball to aim along the bisector
  g.aim = ball + to_line * bisector;
  g.cover_depth = to_line - field.max_robot_radius / std::sin(g.half_angle);
  // The depth's bounds: clear of the goal line in x, within max_depth, short of the ball.
  const double least = params.goal_line_clearance / -bisector.x();
  const double most =
      std::min(params.max_depth, to_line - field.max_robot_radius - field.ball_radius);
  if (least > most) return at_post(field, ball, params);  // a ball at a very sharp angle
  g.depth = std::clamp(g.cover_depth, least, most);
  g.position = g.aim - g.depth * bisector;
  g.covers = g.depth >= g.cover_depth;
  return g;
}

std::optional<GoalCrossing> shot_on_goal(const BallTrajectory& ball, const FieldGeometry& field,
                                         const GoalieParams& params) {
  if (ball.speed() < params.shot_min_speed) return std::nullopt;
  const Vec2& o = ball.position();
  const Vec2& u = ball.direction();
  const double line_x = field.goal_center(-1).x();
  if (u.x() >= 0.0 || o.x() <= line_x) return std::nullopt;
  const double s = (line_x - o.x()) / u.x();
  if (s > ball.stop_distance()) return std::nullopt;
  const Vec2 p = o + s * u;
  if (std::abs(p.y()) > field.goal_width / 2.0 + params.shot_post_margin) return std::nullopt;
  const std::optional<double> t = ball.time_to_distance(s);
  if (!t) return std::nullopt;
  GoalCrossing c;
  c.point = p;
  c.distance = s;
  c.time = *t;
  c.speed = ball.at(*t).velocity.norm();
  return c;
}

Vec2 shot_block_point(const BallTrajectory& ball, const GoalCrossing& crossing, const Vec2& keeper,
                      const FieldGeometry& field, const GoalieParams& params) {
  const Vec2& o = ball.position();
  const Vec2& u = ball.direction();
  const double line_x = field.goal_center(-1).x();
  if (u.x() >= 0.0) return crossing.point;
  // Path distances where the ball is max_depth and goal_line_clearance in front of the line.
  const double far = std::max(0.0, (line_x + params.max_depth - o.x()) / u.x());
  const double near = std::clamp((line_x + params.goal_line_clearance - o.x()) / u.x(), far,
                                 std::max(far, crossing.distance));
  const double s = std::clamp((keeper - o).dot(u), far, near);
  return o + s * u;
}

ClearDecision ball_to_clear(const FieldGeometry& field, const TrackedBall& ball,
                            const GoalieParams& params) {
  ClearDecision d;
  // A ball seen just behind our goal line but not out (rules: on the line is in) is still the
  // keeper's: the referee counts it in the area (a ball at rest on the goal line beside the
  // goal, seen 2 cm behind it, was left there until KEEPER_HELD_BALL; chaser A seed 12).
  Vec2 p = ball.position;
  if (!field.ball_out(p)) p.x() = std::max(p.x(), -field.half_length());
  d.in_area = field.in_defense_area(-1, p, -params.clear_area_margin);
  d.slow = ball.velocity.norm() <= params.clear_max_speed;
  d.clear = ball.visible && !ball.flying && d.in_area && d.slow;
  return d;
}

}  // namespace susano::ai
