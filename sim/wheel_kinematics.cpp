#include "sim/wheel_kinematics.h"

#include <cmath>

#include <Eigen/LU>

namespace susano::sim {

WheelKinematics::WheelKinematics(const RobotWheelAngles& angles, double wheel_distance) {
  // A wheel sits at angle phi measured clockwise from forward, i.e. at local direction
  // (cos phi, -sin phi). It drives tangentially, in the direction that turns the robot
  // counter-clockwise: (sin phi, cos phi). Its surface speed is that direction dotted with the
  // body velocity, plus omega times the wheel distance.
  const double phis[4] = {angles.front_right, angles.back_right, angles.back_left,
                          angles.front_left};
  for (int i = 0; i < 4; ++i) {
    forward_(i, 0) = std::sin(phis[i]);
    forward_(i, 1) = std::cos(phis[i]);
    forward_(i, 2) = wheel_distance;
  }
  inverse_ = (forward_.transpose() * forward_).inverse() * forward_.transpose();
}

WheelVelocity WheelKinematics::wheels_from_local(const LocalVelocity& local) const {
  const Eigen::Vector4d w = forward_ * Eigen::Vector3d(local.forward, local.left, local.angular);
  return {w[0], w[1], w[2], w[3]};
}

LocalVelocity WheelKinematics::local_from_wheels(const WheelVelocity& wheels) const {
  const Eigen::Vector3d v = inverse_ * Eigen::Vector4d(wheels.front_right, wheels.back_right,
                                                       wheels.back_left, wheels.front_left);
  return {v[0], v[1], v[2]};
}

}  // namespace susano::sim
