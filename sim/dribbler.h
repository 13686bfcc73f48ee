// The dribbler: a turning roller holds a ball that touches the robot's front with a bounded force,
// pulling it towards the centre of the front; a ball pulled harder than that force gets away.
#pragma once

#include <span>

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

/// Applies, for the coming step, the grip of every present robot whose dribbler turns and holds
/// the ball (on the ground, in its front): on the ball, and the opposite force on the robot.
void apply_dribblers(std::span<Robot> robots, Ball& ball, const DribblerParams& params,
                     const DribbleStep& step);

}  // namespace susano::sim
