// Omnidirectional wheel kinematics: body velocity from four wheel speeds and back.
#pragma once

#include <Eigen/Core>

#include "common/robot_command.h"
#include "common/robot_specs.h"

namespace susano::sim {

/// Maps body velocity (forward, left, angular) to the four wheel surface speeds and back, for one
/// wheel layout. Built once per robot, so a command costs one small matrix product.
class WheelKinematics {
 public:
  WheelKinematics(const RobotWheelAngles& angles, double wheel_distance);

  /// Wheel speeds [m/s] (front_right, back_right, back_left, front_left) for a local velocity.
  WheelVelocity wheels_from_local(const LocalVelocity& local) const;
  /// The local velocity that best explains the wheel speeds (least squares over four wheels).
  LocalVelocity local_from_wheels(const WheelVelocity& wheels) const;

 private:
  Eigen::Matrix<double, 4, 3> forward_;  // local velocity -> wheels
  Eigen::Matrix<double, 3, 4> inverse_;  // pseudo-inverse
};

}  // namespace susano::sim
