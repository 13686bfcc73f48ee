#include "scenarios/scripted/idle_controller.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/geometry.h"

namespace susano::scenarios {

namespace {

// Formation spots as (fraction of the half length from the centre towards our goal, fraction of
// the half width): a block of defenders, then midfielders, then a front line.
constexpr std::array<std::array<double, 2>, 10> kFormation = {{
    {0.55, 0.35},
    {0.55, -0.35},
    {0.4, 0.0},
    {0.3, 0.6},
    {0.3, -0.6},
    {0.2, 0.25},
    {0.2, -0.25},
    {0.1, 0.75},
    {0.1, -0.75},
    {0.1, 0.0},
}};
constexpr double kKeeperDepth = 0.15;   // [m] in front of the goal line
constexpr double kStopDistance = 0.65;  // [m] from the ball (rules: 0.5)
constexpr double kStopSpeed = 1.2;      // [m/s] (rules: 1.5)

}  // namespace

Eigen::Vector2d formation_spot(const FieldGeometry& field, int side, int index) {
  const auto& spot = kFormation[static_cast<std::size_t>(index) % kFormation.size()];
  return {side * spot[0] * field.half_length(), spot[1] * field.half_width()};
}

IdleController::IdleController(TeamColor team, MotionLimits motion)
    : world_(team), motion_(motion) {}

void IdleController::tick(const Observation& observation, TeamCommand& command) {
  world_.update(observation);
  command.annotations.strategy = "idle";
  const GameSituation situation = world_.situation();
  const bool halted = situation == GameSituation::kHalt || situation == GameSituation::kTimeout;
  const bool keep_away = situation != GameSituation::kRunning;
  const int side = world_.own_side();
  const FieldGeometry& field = world_.field();
  MotionLimits limits = motion_;
  if (keep_away) limits.max_speed = std::min(limits.max_speed, kStopSpeed);

  int index = 0;
  for (const SeenRobot& robot : world_.own_robots()) {
    RobotCommand c;
    c.id = robot.id.id;
    if (halted) {
      c.move = GlobalVelocity{};
      command.robots.push_back(c);
      continue;
    }
    Eigen::Vector2d target;
    double heading = side > 0 ? kPi : 0.0;
    if (robot.id.id == world_.referee().own_goalkeeper()) {
      target = {side * (field.half_length() - kKeeperDepth), 0.0};
      if (world_.ball()) {
        target.y() = std::clamp(world_.ball()->position.y(), -field.goal_width / 2.0,
                                field.goal_width / 2.0);
      }
    } else {
      target = formation_spot(field, side, index++);
      if (keep_away && world_.ball())
        target = away_from(world_.ball()->position, target, kStopDistance);
      if (world_.ball()) heading = angle_of(world_.ball()->position - robot.position);
    }
    c.move = move_to(robot, target, heading, limits);
    command.robots.push_back(c);
  }
}

}  // namespace susano::scenarios
