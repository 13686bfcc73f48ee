#include "ai/plays/ball_contact.h"

#include <cmath>

namespace susano::ai {

Vec2 hold_point(const TrackedRobot& robot, const RobotSpecs& specs, double ball_radius) {
  return robot.position + (specs.center_to_dribbler + ball_radius) * unit_vector(robot.orientation);
}

BallOnFront ball_on_front(const TrackedRobot& robot, const TrackedBall& ball,
                          const RobotSpecs& specs, double ball_radius) {
  const Vec2 forward = unit_vector(robot.orientation);
  const Vec2 left = perpendicular(forward);
  const Vec2 arm = (specs.center_to_dribbler + ball_radius) * forward;
  const Vec2 offset = ball.position - (robot.position + arm);
  // The hold point moves with the robot and turns with it.
  const Vec2 hold_velocity = robot.velocity + robot.angular_velocity * perpendicular(arm);
  const Vec2 relative = ball.velocity - hold_velocity;
  BallOnFront out;
  out.forward = offset.dot(forward);
  out.lateral = offset.dot(left);
  out.separating_speed = relative.dot(forward);
  out.relative_speed = relative.norm();
  return out;
}

bool ball_on_dribbler(const TrackedRobot& robot, const TrackedBall& ball, const RobotSpecs& specs,
                      double ball_radius, const BallContactParams& params) {
  if (!ball.visible || ball.flying) return false;
  const BallOnFront b = ball_on_front(robot, ball, specs, ball_radius);
  const double half_width = 0.5 * specs.dribbler_width() * params.lateral_fraction;
  const double max_forward = ball.occluded ? params.max_forward_hidden : params.max_forward;
  return b.forward <= max_forward && b.forward >= -params.max_behind &&
         std::abs(b.lateral) <= half_width && b.relative_speed <= params.max_relative_speed;
}

}  // namespace susano::ai
