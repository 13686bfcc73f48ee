// Where the ball is relative to one robot's front (its dribbler and kicker), from the tracked
// state: shared by the plays to tell a ball on the dribbler from one near it.
#pragma once

#include "ai/world_state.h"
#include "common/robot_specs.h"

namespace susano::ai {

/// The ball in the robot's frame, measured from the hold point (the ball's centre when it
/// touches the middle of the flat front).
struct BallOnFront {
  double forward = 0.0;  // [m] beyond the hold point (negative: pressed in, or behind it)
  double lateral = 0.0;  // [m] to the robot's left of the front's centre line
  /// [m/s] the ball's velocity relative to the hold point, away from the front (negative:
  /// coming in).
  double separating_speed = 0.0;
  double relative_speed = 0.0;  // [m/s] the ball's speed relative to the hold point
};

/// The hold point [m] of `robot`: the ball's centre when it touches the middle of the front.
Vec2 hold_point(const TrackedRobot& robot, const RobotSpecs& specs, double ball_radius);

/// The ball (`ball`, radius `ball_radius` [m]) seen from `robot`'s front.
BallOnFront ball_on_front(const TrackedRobot& robot, const TrackedBall& ball,
                          const RobotSpecs& specs, double ball_radius);

/// When the ball counts as on the dribbler.
struct BallContactParams {
  /// [m] the ball's centre at most this far beyond the hold point: the tracker's noise (about
  /// 2 mm), a ball the roller has not pulled in all the way (its capture gap is 5 mm) and the
  /// tracker's estimate of a ball hidden at the front (kept where it was last seen relative to
  /// the robot, a few centimetres out when it came in fast). Susano's choice.
  double max_forward = 0.05;
  /// [m] the same for a ball the tracker takes to be hidden at a robot: it keeps it where it was
  /// last seen relative to the robot, and near a wall far from the camera the vision's offset
  /// towards the camera (up to 2 cm under `realistic`) adds to that.
  double max_forward_hidden = 0.08;
  /// [m] ... and at most this far pressed in (a ball cannot be; the tracker's estimate of a
  /// hidden ball can be off by this much).
  double max_behind = 0.03;
  /// Fraction of the half dribbler width that the ball's centre may be off the centre line.
  double lateral_fraction = 1.0;
  /// [m/s] the ball moves with the front: its speed relative to the hold point is below this.
  double max_relative_speed = 0.5;
};

/// True when the ball lies on `robot`'s dribbler and moves with it (on the ground).
bool ball_on_dribbler(const TrackedRobot& robot, const TrackedBall& ball, const RobotSpecs& specs,
                      double ball_radius, const BallContactParams& params = {});

}  // namespace susano::ai
