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
  const Eigen::Vector2d ball = world().ball()->position;
  const Eigen::Vector2d goal = world().own_goal();
  Eigen::Vector2d towards_ball = ball - goal;
  if (towards_ball.norm() < 1e-6) towards_ball = Eigen::Vector2d(-world().own_side(), 0.0);
  const Eigen::Vector2d direction = towards_ball.normalized();
  const Eigen::Vector2d across = perpendicular(direction);
  const Eigen::Vector2d middle = goal + direction * params_.distance;

  // Robots keep their order along the wall, so that they never cross each other to get there.
  std::array<const SeenRobot*, kMaxRobotId + 1> order{};
  const std::size_t n = std::min(field_robots.size(), order.size());
  std::copy_n(field_robots.begin(), n, order.begin());
  std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n),
            [&](const SeenRobot* a, const SeenRobot* b) {
              const double pa = across.dot(a->position), pb = across.dot(b->position);
              return pa != pb ? pa < pb : a->id.id < b->id.id;
            });
  for (std::size_t k = 0; k < n; ++k) {
    const double offset = (static_cast<double>(k) - (static_cast<double>(n) - 1.0) / 2.0);
    spot_[order[k]->id.id] = middle + across * (offset * params_.spacing);
  }

  // The robot nearest a close ball outside our defense area clears it.
  if (world().field().in_defense_area(world().own_side(), ball)) return;
  double nearest = params_.engage_distance;
  for (std::size_t k = 0; k < n; ++k) {
    const double d = (order[k]->position - ball).norm();
    if (d < nearest) {
      nearest = d;
      clearer_ = order[k]->id.id;
    }
  }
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
