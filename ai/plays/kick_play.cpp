#include "ai/plays/kick_play.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ai/plays/ball_contact.h"

namespace susano::ai {

namespace {

constexpr std::string_view kPassName = "Pass_kick";
constexpr std::string_view kShotName = "Shoot_kick";

/// [m] below this the aim is on the ball: the kick line is the robot's heading.
constexpr double kMinAimDistance = 1e-3;
/// [m/s] the strike speed used to predict the ball's motion until contact is at least this
/// (a zero strike speed would predict forever; max_lead_time caps the prediction anyway).
constexpr double kMinStrikeSpeed = 1e-3;
/// sin(2a) below which a chip angle a is taken as flat or vertical (under 0.03 degrees off).
constexpr double kMinChipSin2a = 1e-3;
/// The net kick speed never falls below this fraction of min_pass_speed: a robot faster than
/// the kick wanted still fires its kicker (a zero speed would disarm it).
constexpr double kMinNetKickFraction = 0.5;

/// The chip's 3D speed [m/s] at `angle` [rad] that first lands `distance` [m] away when the
/// kicker adds the robot's `robot_speed` [m/s] along the kick to the horizontal speed: with
/// v_xy = v cos(a) + v_r and a flight of 2 v sin(a) / g, the landing distance is
/// (v cos(a) + v_r) 2 v sin(a) / g; solved for v (the positive root).
double chip_speed_with_robot(double distance, double angle, double robot_speed, double gravity) {
  const double s = std::sin(angle);
  const double c = std::cos(angle);
  const double a = 2.0 * s * c;
  // Flat or vertical, no speed lands anywhere: the caller caps it at the kicker's limit.
  if (!(a > kMinChipSin2a)) return std::numeric_limits<double>::infinity();
  const double b = 2.0 * s * robot_speed;
  const double disc = b * b + 4.0 * a * distance * gravity;
  return (-b + std::sqrt(disc)) / (2.0 * a);
}

}  // namespace

double kick_speed_for_arrival(const BallModel& model, double distance, double arrival_speed,
                              double max_speed) {
  // The two-phase model's closed-form inverse (BallModel::kick_speed_for: rolling or still
  // sliding on arrival), capped.
  const double v0 = model.kick_speed_for(distance, arrival_speed);
  return std::min(v0, max_speed);
}

// (v cos(a) + v_r)^2 + (v sin(a))^2 <= V^2, solved for v.
double chip_speed_cap(double max_ball_speed, double angle, double robot_speed) {
  const double c = std::cos(angle);
  const double disc = max_ball_speed * max_ball_speed - robot_speed * robot_speed * (1.0 - c * c);
  if (!(disc > 0.0)) return 0.0;
  return std::max(0.0, -robot_speed * c + std::sqrt(disc));
}

void KickPlay::reset() {
  status_ = PlayStatus::kRunning;
  phase_ = Phase::kApproach;
  kick_time_ = 0.0;
  last_kick_speed_ = 0.0;
  armed_time_ = -1.0;
  seen_ball_ = Vec2::Zero();
  seen_ = false;
  direction_ = Vec2::UnitX();
}

double KickPlay::kick_speed(const PlayContext& context, const KickGoal& goal, const Vec2& ball,
                            const Vec2& direction) const {
  const RobotSpecs& specs = context.specs;
  // The kicker adds the robot's own velocity to the ball's (sim/kicker, and real kickers).
  const double robot_along = std::max(context.robot.velocity.dot(direction), 0.0);
  const double distance = (goal.aim - ball).norm();
  if (goal.chip) {
    const double angle = to_radians(params_.chip_angle);
    const double landing = goal.chip_distance > 0.0 ? goal.chip_distance : distance;
    const double gravity = context.ball.model().params().gravity;
    const double v = chip_speed_with_robot(landing, angle, robot_along, gravity);
    return std::clamp(v, 0.0,
                      std::min(specs.max_chip_kick_speed,
                               chip_speed_cap(params_.max_chip_ball_speed, angle, robot_along)));
  }
  double wanted = 0.0;
  if (goal.shot) {
    wanted = params_.shot_speed;
  } else {
    wanted = kick_speed_for_arrival(context.ball.model(), distance, goal.arrival_speed,
                                    specs.max_linear_kick_speed);
    wanted = std::max(wanted, params_.min_pass_speed);
  }
  wanted = std::min(wanted, specs.max_linear_kick_speed);
  // Net of the robot's velocity; the kicker must still fire, so never below a small push.
  return std::clamp(wanted - robot_along, kMinNetKickFraction * params_.min_pass_speed,
                    specs.max_linear_kick_speed);
}

PlayCommand KickPlay::update(const PlayContext& context, const KickGoal& goal) {
  const TrackedBall& ball = context.world.ball;
  const TrackedRobot& robot = context.robot;
  const RobotSpecs& specs = context.specs;
  const double ball_radius = context.world.field.ball_radius;
  const double arm = specs.center_to_dribbler + ball_radius;

  PlayCommand command;
  command.play = goal.shot ? kShotName : kPassName;
  command.move.constraints = context.constraints;
  command.move.constraints.contest_ball = true;
  command.move.target = robot.position;
  command.move.orientation = robot.orientation;

  if (phase_ == Phase::kDone) {
    command.motion = PlayMotion::kStop;
    return command;
  }

  // The kick: the ball leaves the front fast (or takes off after a chip) while armed, or soon
  // after (the tracker sees the new speed a few ticks late).
  const bool armed_recently =
      armed_time_ >= 0.0 && context.world.time - armed_time_ <= params_.kick_detection_window;
  // A ball the tracker takes to be hidden at the front moves with the robot: not a kick.
  if ((phase_ == Phase::kStrike || armed_recently) && ball.visible && !ball.occluded) {
    const BallOnFront front = ball_on_front(robot, ball, specs, ball_radius);
    const double away = ball.velocity.dot(direction_);
    const bool left_fast = away > params_.kick_detection_speed &&
                           front.separating_speed > params_.kick_separation_speed;
    if (left_fast || (goal.chip && ball.flying)) {
      phase_ = Phase::kDone;
      status_ = PlayStatus::kDone;
      kick_time_ = context.world.time;
      command.motion = PlayMotion::kStop;
      return command;
    }
  }

  // Nothing to kick: the ball is gone, in the air, or too fast to meet from behind.
  // (Right after a strike a fast ball may still turn out to be the kick: wait for the window.)
  // (A ball the tracker takes to be hidden at the front moves with the robot: its speed is
  // the robot's, not a reason to give up.)
  if (!ball.visible || ball_in_flight(context.world) ||
      (phase_ != Phase::kStrike && !armed_recently && !ball.occluded &&
       ball.velocity.norm() > params_.max_ball_speed_to_kick)) {
    status_ = PlayStatus::kFailed;
    phase_ = Phase::kApproach;
    command.motion = PlayMotion::kStop;
    return command;
  }
  status_ = PlayStatus::kRunning;

  // Where the ball will be when the robot gets to it (a slowly rolling ball moves on).
  const Vec2 aim_now = goal.aim - ball.position;
  const Vec2 behind_now =
      ball.position - arm * (aim_now.norm() > kMinAimDistance ? Vec2(aim_now.normalized())
                                                              : unit_vector(robot.orientation));
  const double lead =
      phase_ == Phase::kStrike
          ? std::min((ball.position - hold_point(robot, specs, ball_radius)).norm() /
                         std::max(params_.strike_speed, kMinStrikeSpeed),
                     params_.max_lead_time)
          : std::min((robot.position - behind_now).norm() / params_.approach_speed,
                     params_.max_lead_time);
  PredictedBall predicted = context.ball.at(lead);
  if (ball.occluded && seen_) {
    // Hidden at the robot, the tracker moves the ball with it: keep the last ball seen (the
    // strike goes on through it, lining up does not chase the robot's own motion).
    predicted.position = seen_ball_;
    predicted.velocity = Vec2::Zero();
  } else {
    seen_ball_ = predicted.position;
    seen_ = true;
  }
  const Vec2 p = predicted.position;

  const Vec2 to_aim = goal.aim - p;
  const Vec2 d =
      to_aim.norm() > kMinAimDistance ? Vec2(to_aim.normalized()) : unit_vector(robot.orientation);
  const Vec2 side = perpendicular(d);
  const double heading = angle_of(d);
  const Vec2 rel = robot.position - p;
  const double lateral = rel.dot(side);
  const double along = rel.dot(d);
  const double heading_error = std::abs(angle_difference(heading, robot.orientation));
  const double behind_distance = arm + params_.approach_distance;
  const Vec2 behind = p - behind_distance * d;

  if (phase_ == Phase::kStrike) {
    const bool off_line = std::abs(lateral) > params_.abort_factor * params_.lateral_tolerance ||
                          heading_error > params_.abort_factor * params_.aim_tolerance;
    // The robot has got past the ball (it rolled aside or was missed).
    const bool passed = along > -arm + params_.strike_depth;
    // With the front about to touch the ball the strike goes on: turning away now would push
    // the ball with the kicker disarmed (the robot cannot stop in the last centimetres).
    const double gap = (p - hold_point(robot, specs, ball_radius)).norm();
    const bool committed = gap < params_.strike_commit_distance && !passed;
    if ((off_line && !committed) || passed) phase_ = Phase::kApproach;
  } else {
    // At the behind point, or farther back on the kick line (lateral is checked below).
    const double back = -along - behind_distance;
    const bool there = (robot.position - behind).norm() < params_.behind_tolerance ||
                       (back >= 0.0 && back < params_.behind_back_tolerance);
    const bool still = (robot.velocity - predicted.velocity).norm() < params_.strike_start_speed &&
                       std::abs(robot.angular_velocity) < params_.strike_start_angular_speed;
    if (there && still && std::abs(lateral) < params_.lateral_tolerance &&
        heading_error < params_.aim_tolerance) {
      phase_ = Phase::kStrike;
    }
  }

  command.move.orientation = heading;
  if (phase_ == Phase::kStrike) {
    direction_ = d;
    command.move.target = p - (arm - params_.strike_depth) * d;
    command.move.arrival_velocity = params_.strike_speed * d + predicted.velocity;
    command.move.constraints.avoid_ball = false;
    last_kick_speed_ = kick_speed(context, goal, p, d);
    armed_time_ = context.world.time;
    command.kick_speed = last_kick_speed_;
    command.kick_angle = goal.chip ? params_.chip_angle : 0.0;
  } else {
    // Line up behind the ball; round it (as an obstacle) while not there, so that it is not
    // pushed away on the way.
    command.move.target = behind;
    command.move.arrival_velocity = predicted.velocity;
    command.move.constraints.avoid_ball = true;
  }
  return command;
}

}  // namespace susano::ai
