// Shot evaluation: obstacles from both teams (opponents grown by their reach during the ball's
// travel to them), the open angles of the goal mouth, the widest interval's middle, and the
// rating terms.
#include "ai/evaluation/shot.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace susano::ai {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Guards divisions by a distance or a parameter that may be zero.
constexpr double kMinDivisor = 1e-9;

/// Linear from 1 at `full` to 0 at `zero` (full < zero); a step at `full` otherwise.
double falling_ramp(double x, double full, double zero) {
  if (x <= full) return 1.0;
  if (x >= zero) return 0.0;
  return (zero - x) / (zero - full);
}

}  // namespace

Segment goal_mouth(const FieldGeometry& field, int sign, double post_margin) {
  const Vec2 centre = field.goal_center(sign);
  const double half = std::max(0.0, field.goal_width / 2.0 - post_margin);
  return {centre - Vec2(0.0, half), centre + Vec2(0.0, half)};
}

Shot evaluate_shot(const WorldState& world, const BallModel& model, const Vec2& from,
                   std::optional<std::uint32_t> shooter, const ShotParams& params) {
  Shot shot;
  const FieldGeometry& field = world.field;
  const Segment mouth = goal_mouth(field, 1, params.post_margin);
  if (!(from.x() < mouth.a.x())) return shot;  // on or behind the goal line: the net is there
  const ViewCone cone(from, mouth);
  const double blocker_radius = field.max_robot_radius + field.ball_radius;
  const BangBangLimits opponent_limits = bang_bang_limits(params.opponent_reach.limits);
  const double largest = blocker_radius + (params.inflate_by_reach ? params.max_inflation : 0.0);

  // Only robots that may block (even at their largest) are obstacles.
  std::array<Circle, kMaxOpenAngleObstacles> obstacles;
  std::size_t n = 0;
  for (const TrackedRobot& r : world.theirs) {
    if (n == obstacles.size()) break;
    if (!cone.may_block(r.position, largest)) continue;
    double radius = blocker_radius;
    if (params.inflate_by_reach) {
      // The ball passes this robot after travelling (about) its distance.
      const std::optional<double> t =
          model.time_to_distance(params.shot_speed, (r.position - from).norm());
      const double grow =
          t ? reach_distance(*t - params.opponent_reach.reaction_time, 0.0, opponent_limits)
            : kInfinity;
      radius += std::min(grow, params.max_inflation);
    }
    obstacles[n++] = {r.position, radius};
  }
  if (params.our_robots_block) {
    for (const TrackedRobot& r : world.ours) {
      if (n == obstacles.size()) break;
      if ((shooter && r.id == *shooter) || !cone.may_block(r.position, blocker_radius)) continue;
      obstacles[n++] = {r.position, blocker_radius};
    }
  }

  const OpenAngles angles = open_angles(from, mouth, std::span(obstacles).first(n));
  shot.total_open = angles.total_open();
  const AngleInterval* widest = angles.widest();
  if (!widest) return shot;
  shot.open = true;
  shot.open_angle = widest->width();
  shot.direction = angles.absolute(widest->middle());
  shot.target = target_point(angles, from, mouth, widest->middle());
  shot.distance = (shot.target - from).norm();
  const std::optional<double> ball_time = model.time_to_distance(params.shot_speed, shot.distance);
  shot.ball_time = ball_time ? *ball_time : kInfinity;

  // The opponent keeper against the ball where the shot passes closest to it.
  shot.keeper_factor = 1.0;
  for (const TrackedRobot& keeper : world.theirs) {
    if (keeper.id != world.their_keeper) continue;
    const Vec2 u = (shot.target - from) / std::max(shot.distance, kMinDivisor);
    const double s = std::clamp((keeper.position - from).dot(u), 0.0, shot.distance);
    const std::optional<double> t_ball = model.time_to_distance(params.shot_speed, s);
    const double t_keeper =
        robot_reach_time(keeper, from + s * u, blocker_radius, params.opponent_reach);
    shot.keeper_slack = t_ball ? t_keeper - *t_ball : -kInfinity;
    const double scale = std::max(params.keeper_time_scale, kMinDivisor);
    shot.keeper_factor = std::clamp(0.5 + shot.keeper_slack / (2.0 * scale), 0.0, 1.0);
    break;
  }
  shot.angle_factor =
      std::min(1.0, shot.open_angle / std::max(params.good_open_angle, kMinDivisor));
  shot.distance_factor =
      falling_ramp(shot.distance, params.full_rating_distance, params.zero_rating_distance);
  shot.rating = shot.angle_factor * shot.distance_factor * shot.keeper_factor;
  return shot;
}

}  // namespace susano::ai
