// Ground-truth states of the ball and the robots as the simulator reports them (SI, field frame).
#pragma once

#include <Eigen/Core>

#include "common/ball_model.h"
#include "common/ids.h"

namespace susano::sim {

struct BallState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // [m]
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // [m/s]
  double z = 0.0;   // [m] height of the ball's lowest point above the carpet (0 on the ground)
  double vz = 0.0;  // [m/s]
  BallPhase phase = BallPhase::kStopped;
};

struct RobotState {
  RobotId id;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // [m]
  double orientation = 0.0;                            // [rad] heading, counter-clockwise from +x
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // [m/s] field frame
  double angular_velocity = 0.0;                       // [rad/s]
  /// The ball touches the flat front within the dribbler width (RobotFeedback field 2).
  bool dribbler_ball_contact = false;
  /// The ball touches any part of the robot.
  bool touching_ball = false;
};

}  // namespace susano::sim
