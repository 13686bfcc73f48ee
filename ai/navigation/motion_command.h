// What navigation asks of one robot for one tick, in the team frame, and its translation into
// the simulation protocol's move commands (field frame or the robot's own frame).
#pragma once

#include <cstdint>

#include "ai/team_frame.h"
#include "common/geometry.h"
#include "common/robot_command.h"

namespace susano::ai {

/// A velocity command in the team frame.
struct MotionCommand {
  Vec2 velocity = Vec2::Zero();  // [m/s] team frame
  double angular = 0.0;          // [rad/s] counter-clockwise
};

/// The command as MoveGlobalVelocity in the field frame (`frame` turns team into field).
inline GlobalVelocity to_global_velocity(const MotionCommand& c, const TeamFrame& frame) {
  const Vec2 v = frame.to_field(c.velocity);
  // A half turn of the frame keeps the sense of rotation.
  return {v.x(), v.y(), c.angular};
}

/// The command as MoveLocalVelocity for a robot facing `orientation` [rad] (team frame).
inline LocalVelocity to_local_velocity(const MotionCommand& c, double orientation) {
  const Vec2 local = rotate(c.velocity, -orientation);
  return {local.x(), local.y(), c.angular};
}

/// A robot command that moves robot `id` by `c` (global velocity), without kick or dribbler.
inline RobotCommand to_robot_command(std::uint32_t id, const MotionCommand& c,
                                     const TeamFrame& frame) {
  RobotCommand command;
  command.id = id;
  command.move = to_global_velocity(c, frame);
  return command;
}

}  // namespace susano::ai
