// Robot specifications with the fields of the simulation protocol's RobotSpecs
// (ssl_simulation_config).
#pragma once

#include <cmath>
#include <numbers>

namespace susano {

/// Positions of the four wheels around the centre, measured clockwise from the robot's forward
/// axis [rad] as in the simulation protocol (grSim's 60, 135, 225, 300 degrees read this way).
/// Defaults: ER-Force gen 2020, 35 degrees from the front and 45 from the rear (docs/physics.md
/// section 6).
struct RobotWheelAngles {
  double front_right = 35.0 * std::numbers::pi / 180.0;  // [rad]
  double back_right = 135.0 * std::numbers::pi / 180.0;  // [rad]
  double back_left = 225.0 * std::numbers::pi / 180.0;   // [rad]
  double front_left = 325.0 * std::numbers::pi / 180.0;  // [rad]
};

/// Acceleration and velocity limits of the onboard controller (RobotLimits).
struct RobotLimits {
  double acc_speedup_absolute_max = 3.0;  // [m/s^2]
  double acc_speedup_angular_max = 50.0;  // [rad/s^2]
  double acc_brake_absolute_max = 6.0;    // [m/s^2]
  double acc_brake_angular_max = 50.0;    // [rad/s^2]
  double vel_absolute_max = 3.0;          // [m/s]
  double vel_angular_max = 10.0;          // [rad/s]
};

/// One robot's physical specification. Defaults follow docs/physics.md section 6 (TIGERs simulation
/// geometry and mass, the rules' kick limit).
struct RobotSpecs {
  double radius = 0.09;                // [m] hull radius
  double height = 0.15;                // [m]; a chipped ball above this passes over
  double mass = 2.5;                   // [kg]
  double max_linear_kick_speed = 6.5;  // [m/s] straight kick
  double max_chip_kick_speed = 5.0;    // [m/s] chip kick, 3D speed
  double center_to_dribbler = 0.075;   // [m] centre to the flat front
  RobotLimits limits;
  RobotWheelAngles wheel_angles;

  /// Width of the flat front (the dribbler): w = 2 sqrt(r^2 - c^2) [m].
  double dribbler_width() const {
    return 2.0 * std::sqrt(radius * radius - center_to_dribbler * center_to_dribbler);
  }
};

}  // namespace susano
