// The dribbler: a turning roller holds a ball that touches the robot's front with a bounded force,
// pulling it towards the centre of the front; a ball pulled harder than that force gets away. The
// realism picks the bound: one grip force, the robot specs' envelope, or a perfect hold.
#pragma once

#include <span>

#include "sim/robot_realism.h"

namespace susano::sim {

class Ball;
class Robot;

/// The dribbler's parameters: a bounded force holds a ball that touches the front.
struct DribblerParams {
  /// Largest force [N] the dribbler can exert on the ball to keep it on the front, in any
  /// direction but into the robot (the front itself pushes). 0.15 N lets a 46 g ball follow
  /// about 3.3 m/s^2 away from the front: a robot may back away with it at the default speed-up
  /// limit (3 m/s^2) and turn with it, but a full brake (6 m/s^2) or a hard reversal leaves the
  /// ball behind, so an AI slows down gently while dribbling, as real teams do.
  double grip_force = 0.15;
  /// Gap [m] between ball and front up to which the dribbler still pulls the ball in.
  double capture_gap = 0.005;
  /// Time constant [s] with which the held ball is pulled back to the centre of the front.
  double centring_time = 0.05;
};

/// The ball's mass and radius and the step the dribblers' forces act for.
struct DribbleStep {
  double ball_mass = 0.046;     // [kg]
  double ball_radius = 0.0215;  // [m]
  double dt = 0.005;            // [s] the coming physics step
};

/// How the dribbler bounds its hold on the ball.
enum class DribblerModel {
  /// One grip force (DribblerParams::grip_force) in every direction but into the robot: the
  /// ideal model of the `none` preset.
  kGrip,
  /// The robot specs' envelope (RobotDribblerSpecs): the roller pulls the ball in up to its pull
  /// limit, friction along the front holds it up to tan(max_retaining_angle) times the force
  /// pressing it in, and a fast ball bounces off the roller (docs/realism.md, "Dribbler").
  kEnvelope,
  /// A perfect hold, as a joint would (ER-Force's simulate_dribbling off), up to
  /// kPerfectGripAcceleration so that another robot can still take the ball away (rules).
  kPerfect,
};

/// [m/s^2] the ball's acceleration up to which the perfect dribbler holds it: ten times what any
/// robot's drive reaches, far below what a robot pushing into the ball applies.
inline constexpr double kPerfectGripAcceleration = 50.0;

/// The model that `realism` asks for.
DribblerModel dribbler_model(const RobotRealism& realism);

/// Applies, for the coming step, the grip of every present robot whose dribbler turns and holds
/// the ball (on the ground, in its front): on the ball, and the opposite force on the robot.
void apply_dribblers(std::span<Robot> robots, Ball& ball, const DribblerParams& params,
                     const DribbleStep& step, DribblerModel model);

/// The restitution [0-1] of a ball (radius `ball_radius` [m]) that meets the front of `robot`,
/// whose dribbler turns: with the envelope, the roller's restitution when the ball comes in faster
/// than the bounce speed relative to the front, else `absorbing` (the front absorbs a received
/// ball).
double dribbling_front_restitution(const Robot& robot, const Ball& ball, double ball_radius,
                                   DribblerModel model, double absorbing);

}  // namespace susano::sim
