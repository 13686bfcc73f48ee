// What a controller asks of one robot, with the meaning of the simulation protocol's RobotCommand.
#pragma once

#include <cstdint>
#include <variant>
#include <vector>

#include "common/annotations.h"

namespace susano {

/// Velocity in the robot's own frame (MoveLocalVelocity).
struct LocalVelocity {
  double forward = 0.0;  // [m/s]
  double left = 0.0;     // [m/s]
  double angular = 0.0;  // [rad/s] counter-clockwise
};

/// Velocity in the field frame (MoveGlobalVelocity).
struct GlobalVelocity {
  double x = 0.0;        // [m/s]
  double y = 0.0;        // [m/s]
  double angular = 0.0;  // [rad/s]
};

/// Wheel surface speeds (MoveWheelVelocity); positive turns the robot counter-clockwise.
struct WheelVelocity {
  double front_right = 0.0;  // [m/s]
  double back_right = 0.0;   // [m/s]
  double back_left = 0.0;    // [m/s]
  double front_left = 0.0;   // [m/s]
};

/// No move command: the robot keeps its last command (and brakes once that is too old).
using NoMove = std::monostate;

using MoveCommand = std::variant<NoMove, LocalVelocity, GlobalVelocity, WheelVelocity>;

/// One robot's command for one controller tick (RobotCommand).
struct RobotCommand {
  std::uint32_t id = 0;
  MoveCommand move;
  /// Kick speed [m/s] (3D); 0 means no kick. The kicker fires on the next ball contact.
  double kick_speed = 0.0;
  /// Kick angle above the ground [degree]: 0 is a straight kick, 45 a typical chip.
  double kick_angle = 0.0;
  /// Dribbler speed [rpm]; 0 switches the dribbler off.
  double dribbler_speed = 0.0;
};

/// All commands of one team for one tick, plus what the controller wants to show.
struct TeamCommand {
  std::vector<RobotCommand> robots;
  Annotations annotations;

  void clear() {
    robots.clear();
    annotations.clear();
  }
};

}  // namespace susano
