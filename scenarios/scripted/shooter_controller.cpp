#include "scenarios/scripted/shooter_controller.h"

#include <algorithm>
#include <limits>

#include "common/geometry.h"
#include "scenarios/scripted/lanes.h"

namespace susano::scenarios {

namespace {
// Waiting robots spread over this fraction of the field width.
constexpr double kWaitingSpread = 0.8;
// A penalty ball faster than this [m/s] towards the goal is rolling (and followed, not tapped).
constexpr double kPenaltyRolling = 0.3;
// A kick from a moving robot leaves about this many times the robot's speed [1] faster; a shot
// is never softened below this fraction [1] of its speed.
constexpr double kOwnSpeedGain = 1.5;
constexpr double kMinShotFraction = 0.5;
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
  if (world().referee().situation() == GameSituation::kOurPenalty) return take_penalty(robot);
  if ((ball - goal).norm() < params_.shoot_range) {
    return kick_ball_towards(robot, ball, open_goal_corner(world(), params_.aim_inset),
                             params_.shot_speed);
  }
  return kick_ball_towards(robot, ball, goal, params_.advance_speed);
}

RobotCommand ShooterController::take_penalty(const SeenRobot& robot) const {
  // Rules 5.3.5: the kicker may touch the ball again, and alone plays it until the penalty ends.
  // From the mark the keeper, level with the ball, has all the time it needs: the kicker taps the
  // ball towards the goal, follows it, and shoots once it is within penalty_range.
  const SeenBall& seen = *world().ball();
  const Eigen::Vector2d ball = seen.position;
  const Eigen::Vector2d goal = world().opponent_goal();
  const double distance = (ball - goal).norm();
  const Eigen::Vector2d aim = open_goal_corner(world(), params_.aim_inset);
  const ScriptedTeamParams& team = team_params();
  KickApproach approach;
  approach.approach_distance = team.approach_distance;
  approach.alignment_tolerance = params_.penalty_alignment;  // the corner is narrow
  approach.lateral_tolerance = team.lateral_tolerance;
  approach.defense_margin = team.defense_margin;
  approach.max_lateral_speed = team.max_lateral_speed;
  approach.own_speed_gain = team.own_speed_gain;
  approach.motion = team.motion;
  const Eigen::Vector2d towards_goal = (goal - ball).normalized();
  const double rolling = std::max(0.0, seen.velocity.dot(towards_goal));
  const double reach = world().ball_model().stop_distance(rolling, BallPhase::kRolling);
  if (rolling > kPenaltyRolling && (distance < params_.penalty_range ||
                                    reach > distance - params_.penalty_range)) {
    // The ball rolls into range by itself: follow it lined up behind it for the shot, and in
    // range drive through it with the kicker armed, at the ball's speed and more.
    const Eigen::Vector2d direction = (aim - ball).normalized();
    const Eigen::Vector2d from_ball = robot.position - ball;
    const bool lined_up =
        -from_ball.dot(direction) > 0.0 &&
        std::abs(cross(direction, from_ball)) < approach.lateral_tolerance &&
        std::abs(normalize_angle(angle_of(direction) - robot.orientation)) <
            approach.alignment_tolerance;
    const bool shoot = distance < params_.penalty_range && lined_up;
    const Eigen::Vector2d target =
        shoot ? Eigen::Vector2d(ball + direction * kBallOnFront)
              : Eigen::Vector2d(ball - direction * (kBallOnFront + team.approach_distance * 2.0));
    const GlobalVelocity correction = move_to(robot, target, angle_of(direction), team.motion);
    RobotCommand c;
    c.id = robot.id.id;
    c.move = GlobalVelocity{correction.x + seen.velocity.x(), correction.y + seen.velocity.y(),
                            correction.angular};
    if (shoot) {
      // The robot's own speed adds to the kick's, more than one to one (the ball bounces off
      // the moving front): kick that much softer, to stay under the rules' limit.
      const double own = std::max(0.0, robot.velocity.dot(direction));
      c.kick_speed = std::max(params_.penalty_shot_speed * kMinShotFraction,
                              params_.penalty_shot_speed - kOwnSpeedGain * own);
    }
    return c;
  }
  if (distance < params_.penalty_range) {
    return scenarios::kick_ball_towards(world().field(), robot, ball, aim,
                                        params_.penalty_shot_speed, 0.0, approach);
  }
  // A tap that takes the ball a little beyond penalty_range, from a gentle touch: a robot that
  // runs into the ball sends it off at its own speed and more.
  const double tap = world().ball_model().kick_speed_for(
      distance - params_.penalty_range + params_.penalty_tap_beyond, params_.penalty_tap_arrival);
  approach.alignment_tolerance = team.alignment_tolerance;
  approach.motion.max_speed =
      std::min(approach.motion.max_speed, rolling + params_.penalty_catch_up_speed);
  return scenarios::kick_ball_towards(world().field(), robot, ball, goal, tap, 0.0, approach);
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
