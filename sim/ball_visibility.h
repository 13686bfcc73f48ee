// What part of the ball a camera sees past the robots in front of it (ER-Force's invisible ball):
// rays from points of the ball's disc that faces the camera, tested against each robot's hull
// (a cylinder of the robot's radius and height, cut flat at the front).
#pragma once

#include <array>
#include <span>

#include <Eigen/Core>

#include "common/robot_specs.h"
#include "sim/body_state.h"

namespace susano::sim {

/// The part of the ball one camera sees.
struct BallVisibility {
  double fraction = 1.0;                             // [0-1] visible part of the ball
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // [m] centre of the visible part
};

/// What a camera at `camera` [m] sees of a ball whose centre is at `centre` [m] (height above
/// the carpet in z) with radius `radius` [m], past `robots` (specs per team, indexed by
/// static_cast<int>(TeamColor)). A ball no robot hides is fully visible at its centre, and the
/// answer costs one distance test per robot. `camera` must be above every robot.
BallVisibility ball_visibility(const Eigen::Vector3d& camera, const Eigen::Vector3d& centre,
                               double radius, std::span<const RobotState> robots,
                               const std::array<RobotSpecs, 2>& specs);

}  // namespace susano::sim
