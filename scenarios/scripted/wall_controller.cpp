#include "scenarios/scripted/wall_controller.h"

#include <algorithm>
#include <cmath>

#include "common/geometry.h"

namespace susano::scenarios {

WallController::WallController(TeamColor team, WallParams params)
    : ScriptedTeam(team, params.team), params_(params) {}

void WallController::plan(std::span<const SeenRobot* const> field_robots) {
  clearer_ = kMaxRobotId + 1;
  if (field_robots.empty() || !world().ball()) return;
  const std::size_t n = place_wall(field_robots, params_.distance);
  const Eigen::Vector2d ball = world().ball()->position;

  // The robot nearest a close ball outside our defense area clears it.
  if (world().field().in_defense_area(world().own_side(), ball)) return;
  double nearest = params_.engage_distance;
  for (std::size_t k = 0; k < n; ++k) {
    const double d = (order_[k]->position - ball).norm();
    if (d < nearest) {
      nearest = d;
      clearer_ = order_[k]->id.id;
    }
  }
}

std::size_t WallController::place_wall(std::span<const SeenRobot* const> robots,
                                       double distance) {
  const Eigen::Vector2d ball = world().ball()->position;
  const Eigen::Vector2d goal = world().own_goal();
  Eigen::Vector2d towards_ball = ball - goal;
  if (towards_ball.norm() < 1e-6) towards_ball = Eigen::Vector2d(-world().own_side(), 0.0);
  const Eigen::Vector2d direction = towards_ball.normalized();
  const Eigen::Vector2d across = perpendicular(direction);
  const Eigen::Vector2d middle = goal + direction * distance;

  // Robots keep their order along the wall, so that they never cross each other to get there.
  const std::size_t n = std::min(robots.size(), order_.size());
  std::copy_n(robots.begin(), n, order_.begin());
  std::sort(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(n),
            [&](const SeenRobot* a, const SeenRobot* b) {
              const double pa = across.dot(a->position), pb = across.dot(b->position);
              return pa != pb ? pa < pb : a->id.id < b->id.id;
            });
  for (std::size_t k = 0; k < n; ++k) {
    const double offset = (static_cast<double>(k) - (static_cast<double>(n) - 1.0) / 2.0);
    spot_[order_[k]->id.id] = middle + across * (offset * params_.spacing);
  }
  return n;
}

RobotCommand WallController::defend_restart(const SeenRobot& robot,
                                            const Eigen::Vector2d& waiting) {
  // The wall stands at the opponent's free kick too: between the ball and the goal, no closer to
  // the ball than the STOP distance (rules: 0.5 m) and outside our defense area.
  (void)waiting;
  const std::uint32_t keeper = world().referee().own_goalkeeper();
  std::size_t n = 0;
  for (const SeenRobot& r : world().own_robots()) {
    if (r.id.id != keeper && n < restart_robots_.size()) restart_robots_[n++] = &r;
  }
  const Eigen::Vector2d ball = world().ball()->position;
  const double to_ball = (ball - world().own_goal()).norm();
  place_wall(std::span<const SeenRobot* const>(restart_robots_.data(), n),
             std::min(params_.distance, to_ball - team_params().stop_distance));
  const Eigen::Vector2d spot =
      outside_defense_areas(world().field(), spot_[robot.id.id], team_params().defense_margin);
  return hold_position(robot, spot, team_params().motion.max_speed);
}

RobotCommand WallController::play_robot(const SeenRobot& robot) {
  if (robot.id.id == clearer_) {
    return kick_ball_towards(robot, world().ball()->position, world().opponent_goal(),
                             team_params().kick_speed);
  }
  const Eigen::Vector2d face = world().ball() ? world().ball()->position : world().opponent_goal();
  return go_to(robot, spot_[robot.id.id], angle_of(face - robot.position));
}

}  // namespace susano::scenarios
