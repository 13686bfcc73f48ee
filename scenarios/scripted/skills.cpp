#include "scenarios/scripted/skills.h"

#include <algorithm>
#include <cmath>

#include "common/geometry.h"

namespace susano::scenarios {

namespace {

// A ball slower than this [m/s] is taken like a ball at rest.
constexpr double kMovingBall = 0.25;
// The last stretch [m] onto the ball is driven at the gentle speed below.
constexpr double kFinalApproach = 0.15;
// [m/s] onto the ball, so that it is not pushed away.
constexpr double kGentleApproachSpeed = 0.4;
// A straight kick is never softened below this fraction of the speed asked for.
constexpr double kMinKickFraction = 0.5;
// The kicker is armed this far [m] beyond the approach point, within this many times the
// line-up tolerances.
constexpr double kArmedMargin = 0.05;
constexpr double kArmedFactor = 2.0;
// A pass closer than this [m] to the receiver's centre is about to arrive: the receiver gives way
// with it at this fraction of the ball's velocity, and closes its offset from the ball's line
// in this time [s].
constexpr double kCushionDistance = 0.35;
constexpr double kCushionFactor = 0.3;
constexpr double kCushionTime = 0.2;
// [m] beyond the front's distance that a robot lining up for a kick keeps from the ball: more
// than the hull's radius (0.09 + 0.0215 for the ball).
constexpr double kBallClearance = 0.04;

}  // namespace

RobotCommand kick_ball_towards(const FieldGeometry& field, const SeenRobot& robot,
                               const Eigen::Vector2d& ball, const Eigen::Vector2d& aim,
                               double speed, double angle, const KickApproach& approach) {
  const Eigen::Vector2d direction = (aim - ball).normalized();
  const double heading = angle_of(direction);
  const Eigen::Vector2d from_ball = robot.position - ball;
  const double behind = -from_ball.dot(direction);  // how far behind the ball along the kick line
  const double lateral = std::abs(cross(direction, from_ball));
  const double heading_error = std::abs(normalize_angle(heading - robot.orientation));

  // The robot's own speed towards the ball adds to a straight kick's: kick that much softer.
  if (angle <= 0.0) {
    const double own = std::max(0.0, robot.velocity.dot(direction));
    speed = std::max(kMinKickFraction * speed, speed - approach.own_speed_gain * own);
  }
  const bool settled = std::abs(cross(direction, robot.velocity)) < approach.max_lateral_speed;
  RobotCommand c;
  c.id = robot.id.id;
  if (behind > 0.0 && lateral < approach.lateral_tolerance &&
      heading_error < approach.alignment_tolerance && settled) {
    // Lined up: drive through the ball with the kicker armed.
    MotionLimits strike = approach.motion;
    strike.max_speed = std::min(strike.max_speed, approach.strike_speed);
    c.move = move_to(robot, ball + direction * kBallOnFront, heading, strike);
    c.kick_speed = speed;
    c.kick_angle = angle;
    return c;
  }
  Eigen::Vector2d target = ball - direction * (kBallOnFront + approach.approach_distance);
  if (behind < kBallOnFront) {
    // On the wrong side: go round the ball rather than through it.
    const Eigen::Vector2d side = perpendicular(direction);
    const double sign = cross(direction, from_ball) >= 0.0 ? 1.0 : -1.0;
    target = ball + sign * side * (2.0 * kBallOnFront) - direction * kBallOnFront;
  }
  if (approach.defense_margin) {
    target = outside_defense_areas(field, target, *approach.defense_margin);
  }
  // On the way there, keep the hull off the ball: touching it at a restart puts it in play.
  target = route_around(robot.position, target, ball, kBallOnFront + kBallClearance);
  c.move = move_to(robot, target, heading, approach.motion);
  // Near the ball and roughly lined up, the kicker is armed anyway: a robot that flips between
  // lined up and not as it closes in must kick the ball, not push it.
  if (behind > 0.0 && behind < kBallOnFront + approach.approach_distance + kArmedMargin &&
      lateral < kArmedFactor * approach.lateral_tolerance &&
      heading_error < kArmedFactor * approach.alignment_tolerance) {
    c.kick_speed = speed;
    c.kick_angle = angle;
  }
  return c;
}

bool holds_ball(const SeenRobot& robot, const Eigen::Vector2d& ball, const DribbleLimits& limits,
                bool dribbler_contact) {
  if (dribbler_contact) return true;
  const Eigen::Vector2d to_ball = ball - robot.position;
  return to_ball.norm() < kBallOnFront + limits.hold_distance &&
         std::abs(normalize_angle(angle_of(to_ball) - robot.orientation)) < limits.hold_angle;
}

RobotCommand take_ball(const SeenRobot& robot, const Eigen::Vector2d& ball,
                       const MotionLimits& motion, const DribbleLimits& limits) {
  const Eigen::Vector2d to_ball = ball - robot.position;
  const double heading = angle_of(to_ball);
  MotionLimits m = motion;
  const bool facing = std::abs(normalize_angle(heading - robot.orientation)) < limits.hold_angle;
  if (to_ball.norm() < kBallOnFront + kFinalApproach) {
    m.max_speed = std::min(m.max_speed, kGentleApproachSpeed);
  }
  // Face the ball before the final approach, so that it meets the dribbler and not the side.
  Eigen::Vector2d target = ball - to_ball.normalized() * kBallOnFront;
  if (!facing && to_ball.norm() < kBallOnFront + kFinalApproach) target = robot.position;
  RobotCommand c;
  c.id = robot.id.id;
  c.move = move_to(robot, target, heading, m);
  c.dribbler_speed = limits.dribbler_rpm;
  return c;
}

RobotCommand carry_ball(const SeenRobot& robot, const Eigen::Vector2d& target,
                        const GlobalVelocity& previous, double dt, const DribbleLimits& limits) {
  RobotCommand c;
  c.id = robot.id.id;
  c.dribbler_speed = limits.dribbler_rpm;
  const Eigen::Vector2d ball_now = robot.position + unit_vector(robot.orientation) * kBallOnFront;
  const Eigen::Vector2d to_target = target - ball_now;
  const double heading = to_target.norm() > limits.hold_distance ? angle_of(target - robot.position)
                                                                 : robot.orientation;
  const double error = normalize_angle(heading - robot.orientation);

  // Turn first (ramped), then drive (ramped) once facing the target.
  const double max_step = limits.angular_acceleration * dt;
  double angular =
      std::clamp(error * limits.angular_speed, -limits.angular_speed, limits.angular_speed);
  angular = std::clamp(angular, previous.angular - max_step, previous.angular + max_step);

  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  const double distance = to_target.norm();
  if (std::abs(error) < limits.hold_angle && distance > limits.hold_distance) {
    const double speed = std::min(limits.speed, std::sqrt(2.0 * limits.acceleration * distance));
    velocity = to_target / distance * speed;
  }
  const Eigen::Vector2d was(previous.x, previous.y);
  const Eigen::Vector2d change = velocity - was;
  const double allowed = limits.acceleration * dt;
  if (change.norm() > allowed) velocity = was + change / change.norm() * allowed;
  c.move = GlobalVelocity{velocity.x(), velocity.y(), angular};
  return c;
}

RobotCommand receive_ball(const SeenRobot& robot, const SeenBall& ball, const MotionLimits& motion,
                          double dribbler_rpm) {
  RobotCommand c;
  c.id = robot.id.id;
  c.dribbler_speed = dribbler_rpm;
  Eigen::Vector2d spot = ball.position;
  const double heading = angle_of(ball.position - robot.position);
  if (ball.velocity.norm() > kMovingBall) {
    const Eigen::Vector2d direction = ball.velocity.normalized();
    const double along = std::max(0.0, (robot.position - ball.position).dot(direction));
    spot = ball.position + direction * along;
    const Eigen::Vector2d to_robot = robot.position - ball.position;
    if (to_robot.norm() < kCushionDistance && to_robot.dot(ball.velocity) > 0.0) {
      // The ball is about to arrive: give way with it, so that the dribbler damps it rather than
      // the front bouncing it off, and keep the front on its line.
      const Eigen::Vector2d onto_line = spot - robot.position;
      const Eigen::Vector2d v = ball.velocity * kCushionFactor + onto_line / kCushionTime;
      c.move = GlobalVelocity{v.x(), v.y(), move_to(robot, spot, heading, motion).angular};
      return c;
    }
  } else {
    spot = ball.position - (ball.position - robot.position).normalized() * kBallOnFront;
  }
  c.move = move_to(robot, spot, heading, motion);
  return c;
}

}  // namespace susano::scenarios
