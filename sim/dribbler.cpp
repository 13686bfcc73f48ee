#include "sim/dribbler.h"

#include <algorithm>
#include <cmath>

#include "common/geometry.h"
#include "sim/ball.h"
#include "sim/robot.h"
#include "sim/units.h"

namespace susano::sim {

namespace {

/// The force [N] the dribbler exerts on the ball, in the robot's frame (forward: out of the
/// front; left).
struct Grip {
  double forward = 0.0;
  double left = 0.0;
};

/// One bounded force: the roller only pulls and centres, pushing the ball away is the front's
/// job; the force is scaled down to `limit` [N].
Grip bounded_grip(double forward, double left, double limit) {
  double f_forward = std::min(forward, 0.0);
  double f_left = left;
  const double magnitude = std::hypot(f_forward, f_left);
  if (magnitude > limit) {
    const double scale = limit / magnitude;
    f_forward *= scale;
    f_left *= scale;
  }
  return {f_forward, f_left};
}

/// The envelope (TIGERs' DribblingVerifier as forces): the roller pulls the ball in with up to
/// `pull` [N]; whatever presses the ball against the front (that pull, the front's own push when
/// the robot accelerates into the ball) holds it along the front by friction up to `friction`
/// times that normal force. The front's push is left to the contact, as in bounded_grip.
Grip envelope_grip(double forward, double left, double pull, double friction) {
  const double normal = std::max(forward, -pull);
  const double capacity = friction * (normal + pull);
  return {std::min(normal, 0.0), std::clamp(left, -capacity, capacity)};
}

}  // namespace

DribblerModel dribbler_model(const RobotRealism& realism) {
  if (!realism.simulate_dribbling) return DribblerModel::kPerfect;
  return realism.dribbler_envelope ? DribblerModel::kEnvelope : DribblerModel::kGrip;
}

void apply_dribblers(std::span<Robot> robots, Ball& ball, const DribblerParams& params,
                     const DribbleStep& step, DribblerModel model) {
  if (ball.airborne()) return;
  const double m = step.ball_mass;
  const double dt = step.dt;
  const double rb = step.ball_radius;
  const Vec2 ball_position = ball.position();
  const Vec2 ball_velocity = ball.velocity();
  for (Robot& robot : robots) {
    if (!robot.present() || !robot.dribbler_on() || !robot.ball_relation().in_dribbler) continue;
    const Robot::HeadingTrig& trig = robot.heading_trig();
    const double c = trig.cos, s = trig.sin;
    const Vec2 forward(c, s), left(-s, c);
    // The hold point, at the centre of the front, and its velocity on the turning robot.
    const Vec2 arm = (robot.specs().center_to_dribbler + rb) * forward;
    const Vec2 hold = robot.position() + arm;
    const double omega = robot.angular_velocity();
    const Vec2 hold_velocity = robot.velocity() + omega * Vec2(-arm.y(), arm.x());
    const Vec2 wanted = hold_velocity + (hold - ball_position) / params.centring_time;
    const Vec2 force = m * (wanted - ball_velocity) / dt;
    Grip grip_local;
    switch (model) {
      case DribblerModel::kGrip:
        grip_local = bounded_grip(force.dot(forward), force.dot(left), params.grip_force);
        break;
      case DribblerModel::kPerfect:
        grip_local =
            bounded_grip(force.dot(forward), force.dot(left), m * kPerfectGripAcceleration);
        break;
      case DribblerModel::kEnvelope: {
        const RobotDribblerSpecs& specs = robot.specs().dribbler;
        grip_local = envelope_grip(force.dot(forward), force.dot(left),
                                   m * specs.max_pull_acceleration * robot.pull_scale(),
                                   std::tan(specs.max_retaining_angle));
        break;
      }
    }
    const Vec2 grip = grip_local.forward * forward + grip_local.left * left;
    ball.add_force(grip);
    robot.body()->ApplyForce(force_to_b2(-grip), to_b2(hold), true);
    ball.set_held(true);
  }
}

double dribbling_front_restitution(const Robot& robot, const Ball& ball, double ball_radius,
                                   DribblerModel model, double absorbing) {
  if (model != DribblerModel::kEnvelope) return absorbing;
  // How fast the ball comes in against the front, the robot's turning included.
  const Vec2 forward = robot.heading();
  const Vec2 arm = (robot.specs().center_to_dribbler + ball_radius) * forward;
  const Vec2 front_velocity = robot.velocity() + robot.angular_velocity() * perpendicular(arm);
  const double closing = -(ball.velocity() - front_velocity).dot(forward);
  const RobotDribblerSpecs& specs = robot.specs().dribbler;
  return closing > specs.bounce_speed ? specs.roller_restitution : absorbing;
}

}  // namespace susano::sim
