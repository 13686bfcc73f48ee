#include "sim/dribbler.h"

#include <algorithm>
#include <cmath>

#include "common/geometry.h"
#include "sim/ball.h"
#include "sim/robot.h"
#include "sim/units.h"

namespace susano::sim {

void apply_dribblers(std::span<Robot> robots, Ball& ball, const DribblerParams& params,
                     const DribbleStep& step) {
  if (ball.airborne()) return;
  const double m = step.ball_mass;
  const double dt = step.dt;
  const double rb = step.ball_radius;
  const Vec2 ball_position = ball.position();
  const Vec2 ball_velocity = ball.velocity();
  for (Robot& robot : robots) {
    if (!robot.present() || !robot.dribbler_on() || !robot.ball_relation().in_dribbler) continue;
    const double theta = robot.orientation();
    const double c = std::cos(theta), s = std::sin(theta);
    const Vec2 forward(c, s), left(-s, c);
    // The hold point, at the centre of the front, and its velocity on the turning robot.
    const Vec2 arm = (robot.specs().center_to_dribbler + rb) * forward;
    const Vec2 hold = robot.position() + arm;
    const double omega = robot.angular_velocity();
    const Vec2 hold_velocity = robot.velocity() + omega * Vec2(-arm.y(), arm.x());
    const Vec2 wanted = hold_velocity + (hold - ball_position) / params.centring_time;
    const Vec2 force = m * (wanted - ball_velocity) / dt;
    // The roller only pulls and centres: pushing the ball away is the front's job.
    double f_forward = std::min(force.dot(forward), 0.0);
    double f_left = force.dot(left);
    const double magnitude = std::hypot(f_forward, f_left);
    if (magnitude > params.grip_force) {
      const double scale = params.grip_force / magnitude;
      f_forward *= scale;
      f_left *= scale;
    }
    const Vec2 grip = f_forward * forward + f_left * left;
    ball.add_force(grip);
    robot.body()->ApplyForce(force_to_b2(-grip), to_b2(hold), true);
    ball.set_held(true);
  }
}

}  // namespace susano::sim
