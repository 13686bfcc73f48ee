// Point-to-point motion for scripted robots: a velocity towards a target that brakes in time,
// and a heading turned towards a goal angle. No obstacle avoidance: scripted opponents are
// meant to be simple and predictable.
#pragma once

#include <Eigen/Core>

#include "common/robot_command.h"
#include "scenarios/observed_world.h"

namespace susano::scenarios {

struct MotionLimits {
  double max_speed = 2.5;          // [m/s]
  double braking = 2.5;            // [m/s^2] planned deceleration towards the target
  double max_angular = 6.0;        // [rad/s]
  double heading_gain = 5.0;       // [1/s] angular speed per radian of heading error
  double arrival_distance = 0.01;  // [m] closer than this counts as there
};

/// Global velocity that takes `robot` to `target` facing `heading` [rad].
GlobalVelocity move_to(const SeenRobot& robot, const Eigen::Vector2d& target, double heading,
                       const MotionLimits& limits);

/// A target outside both defense areas (grown by `margin` [m]), moved straight out along x.
Eigen::Vector2d outside_defense_areas(const FieldGeometry& field, Eigen::Vector2d target,
                                      double margin);

/// A target at least `distance` [m] away from `ball`, pushed out radially if needed.
Eigen::Vector2d away_from(const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                          double distance);

/// Where to head for on the way from `from` to `to` so as to stay `radius` [m] away from
/// `obstacle`: `to` itself when the straight way is clear, else a point further round the
/// obstacle on the shorter side (or straight out when `from` is already too close).
Eigen::Vector2d route_around(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                             const Eigen::Vector2d& obstacle, double radius);

/// As route_around, but never into a wall: a waypoint that would lie off the carpet (within a
/// robot radius of the walls) is turned further round the obstacle, towards `to`, until it lies
/// on it. A robot pinned between the ball and a wall so walks out along the wall.
Eigen::Vector2d route_around_in_field(const FieldGeometry& field, const Eigen::Vector2d& from,
                                      const Eigen::Vector2d& to, const Eigen::Vector2d& obstacle,
                                      double radius);

}  // namespace susano::scenarios
