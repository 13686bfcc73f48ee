// What one scripted robot can do with the ball: kick it towards a point (straight or chipped),
// take it onto the dribbler, carry it, and receive a moving ball. Shared by the scripted
// opponents and the per-robot scripts of scenario files.
#pragma once

#include <limits>
#include <optional>

#include <Eigen/Core>

#include "common/field_geometry.h"
#include "common/robot_command.h"
#include "scenarios/observed_world.h"
#include "scenarios/scripted/motion.h"

namespace susano::scenarios {

/// Distance [m] from a robot's centre to the centre of a ball on its front (0.075 + 0.0215).
inline constexpr double kBallOnFront = 0.0965;

/// How a robot lines up behind the ball before it kicks.
struct KickApproach {
  double approach_distance = 0.05;    // [m] gap behind the ball before the final approach
  double alignment_tolerance = 0.08;  // [rad] heading error allowed for the final approach
  double lateral_tolerance = 0.03;    // [m] offset from the kick line allowed for the approach
  MotionLimits motion;
  /// [m] the approach keeps this far out of both defense areas; nullopt: it may enter them.
  std::optional<double> defense_margin;
  /// [m/s] lined up only while the robot moves across the kick line slower than this: a robot
  /// still sliding sideways into the ball adds its own velocity and sends the ball off the line.
  double max_lateral_speed = std::numeric_limits<double>::infinity();
  /// [1] a straight kick is softened by this many times the robot's own speed towards the aim
  /// (the ball leaves a moving front faster than the kicker alone would send it).
  double own_speed_gain = 1.0;
  /// [m/s] lined up, the robot drives through the ball no faster than this: the kicker fires
  /// while the ball touches its front, and a fast front bounces the ball off before it does.
  double strike_speed = std::numeric_limits<double>::infinity();
};

/// Gets behind the ball on the line to `aim` and drives through it with the kicker armed at
/// `speed` [m/s] (3D) and `angle` [degree] above the ground (0: straight, 45: a chip).
RobotCommand kick_ball_towards(const FieldGeometry& field, const SeenRobot& robot,
                               const Eigen::Vector2d& ball, const Eigen::Vector2d& aim,
                               double speed, double angle, const KickApproach& approach);

/// How a robot handles the ball on its dribbler.
struct DribbleLimits {
  double speed = 1.0;                 // [m/s] top speed with the ball
  double acceleration = 1.0;          // [m/s^2] speeding up and braking with the ball
  double angular_speed = 2.0;         // [rad/s] turning with the ball
  double angular_acceleration = 8.0;  // [rad/s^2] (the grip holds about 3 m/s^2 at the front)
  double dribbler_rpm = 5000;         // [rpm]
  double hold_distance = 0.02;        // [m] beyond touching the front that still counts as holding
  double hold_angle = 0.3;            // [rad] ball direction off the heading that still counts
};

/// True when the ball sits on the robot's front, by the limits' tolerances, or when the robot's
/// radio feedback says the ball touches its dribbler (`dribbler_contact`: the vision's offsets,
/// up to 2 cm between ball and robot under `realistic`, can put a held ball outside them).
bool holds_ball(const SeenRobot& robot, const Eigen::Vector2d& ball, const DribbleLimits& limits,
                bool dribbler_contact = false);

/// Drives onto the ball facing it with the dribbler on, slowing down for the last stretch.
RobotCommand take_ball(const SeenRobot& robot, const Eigen::Vector2d& ball,
                       const MotionLimits& motion, const DribbleLimits& limits);

/// With the ball held: turns towards `target` and carries the ball there (its centre), within
/// the limits. `previous` is the robot's last command velocity, so that speed and turn rate ramp
/// up no faster than the grip allows; `dt` [s] is the controller's tick interval.
RobotCommand carry_ball(const SeenRobot& robot, const Eigen::Vector2d& target,
                        const GlobalVelocity& previous, double dt, const DribbleLimits& limits);

/// Steps onto the moving ball's path (or drives to a slow ball), facing the ball, dribbler on.
RobotCommand receive_ball(const SeenRobot& robot, const SeenBall& ball, const MotionLimits& motion,
                          double dribbler_rpm);

}  // namespace susano::scenarios
