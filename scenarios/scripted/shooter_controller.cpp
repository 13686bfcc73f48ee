#include "scenarios/scripted/shooter_controller.h"

#include <limits>

#include "common/geometry.h"
#include "scenarios/scripted/lanes.h"

namespace susano::scenarios {

namespace {
// Waiting robots spread over this fraction of the field width.
constexpr double kWaitingSpread = 0.8;
}  // namespace

ShooterController::ShooterController(TeamColor team, ShooterParams params)
    : ScriptedTeam(team, params.team), params_(params) {}

void ShooterController::plan(std::span<const SeenRobot* const> field_robots) {
  striker_ = kNobody;
  waiting_ = 0;
  const Eigen::Vector2d ball = world().ball()->position;
  double nearest = std::numeric_limits<double>::infinity();
  for (const SeenRobot* robot : field_robots) {
    const double d = (robot->position - ball).norm();
    if (d < nearest) {
      nearest = d;
      striker_ = robot->id.id;
    }
  }
  for (const SeenRobot* robot : field_robots) {
    if (robot->id.id != striker_) slot_[robot->id.id] = waiting_++;
  }
}

RobotCommand ShooterController::attack(const SeenRobot& robot) const {
  const Eigen::Vector2d ball = world().ball()->position;
  const Eigen::Vector2d goal = world().opponent_goal();
  if ((ball - goal).norm() < params_.shoot_range) {
    return kick_ball_towards(robot, ball, open_goal_corner(world(), params_.aim_inset),
                             params_.shot_speed);
  }
  return kick_ball_towards(robot, ball, goal, params_.advance_speed);
}

RobotCommand ShooterController::play_robot(const SeenRobot& robot) {
  if (robot.id.id == striker_) return attack(robot);
  // Spread across the field in front of the opponent's defense area, facing the ball.
  const FieldGeometry& field = world().field();
  const int their_side = -world().own_side();
  const double x = their_side * (field.half_length() - params_.rebound_depth);
  const double lanes = static_cast<double>(waiting_ + 1);
  const double y = field.field_width * kWaitingSpread * ((slot_[robot.id.id] + 1) / lanes - 0.5);
  const Eigen::Vector2d spot(x, y);
  return go_to(robot, spot, angle_of(world().ball()->position - robot.position));
}

RobotCommand ShooterController::take_restart(const SeenRobot& taker) {
  return attack(taker);
}

}  // namespace susano::scenarios
