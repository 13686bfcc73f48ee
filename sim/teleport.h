// Requests to move the ball or a robot, with the meaning of the simulation protocol's
// TeleportBall and TeleportRobot: an unset field leaves the value unchanged.
#pragma once

#include <optional>

#include "common/ids.h"

namespace susano::sim {

struct BallTeleport {
  std::optional<double> x, y, z;     // [m]
  std::optional<double> vx, vy, vz;  // [m/s]
  /// Push robots out of the way so the ball does not land inside one.
  bool teleport_safely = false;
  /// The ball starts rolling (no sliding phase), as if it had been rolling for a while.
  bool roll = false;
};

struct RobotTeleport {
  RobotId id;
  std::optional<double> x, y;         // [m]
  std::optional<double> orientation;  // [rad]
  double v_x = 0.0, v_y = 0.0;        // [m/s] (protocol default 0)
  double v_angular = 0.0;             // [rad/s]
  /// Put the robot on the field (true) or take it off (false); unset keeps it as it is.
  std::optional<bool> present;
};

}  // namespace susano::sim
