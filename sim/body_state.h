// Ground-truth states of the ball and the robots as the simulator reports them (SI, field frame).
#pragma once

#include "common/ball_model.h"
#include "common/geometry.h"
#include "common/ids.h"

namespace susano::sim {

struct BallState {
  Vec2 position = Vec2::Zero();  // [m]
  Vec2 velocity = Vec2::Zero();  // [m/s]
  double z = 0.0;   // [m] height of the ball's lowest point above the carpet (0 on the ground)
  double vz = 0.0;  // [m/s]
  BallPhase phase = BallPhase::kStopped;
};

struct RobotState {
  RobotId id;
  Vec2 position = Vec2::Zero();   // [m]
  double orientation = 0.0;       // [rad] heading, counter-clockwise from +x
  Vec2 velocity = Vec2::Zero();   // [m/s] field frame
  double angular_velocity = 0.0;  // [rad/s]
  /// The ball touches the flat front within the dribbler width (RobotFeedback field 2).
  bool dribbler_ball_contact = false;
  /// The ball touches any part of the robot.
  bool touching_ball = false;
};

}  // namespace susano::sim
