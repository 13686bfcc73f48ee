// Teleports for the AI's lock-step tests against the simulator: a robot or the ball put at a
// place in one call (the harnesses of navigation, tracking and plays share them).
#pragma once

#include "common/geometry.h"
#include "common/ids.h"
#include "sim/teleport.h"

namespace susano::ai::testing {

/// A robot on the field at `position` [m] facing `orientation` [rad], standing still.
inline sim::RobotTeleport robot_at(RobotId id, const Vec2& position, double orientation) {
  sim::RobotTeleport t;
  t.id = id;
  t.x = position.x();
  t.y = position.y();
  t.orientation = orientation;
  t.present = true;
  return t;
}

/// The ball on the ground at `position` [m] with `velocity` [m/s]; `roll`: already rolling (no
/// sliding phase first).
inline sim::BallTeleport ball_at(const Vec2& position, const Vec2& velocity = Vec2::Zero(),
                                 bool roll = false) {
  sim::BallTeleport t;
  t.x = position.x();
  t.y = position.y();
  t.z = 0.0;
  t.vx = velocity.x();
  t.vy = velocity.y();
  t.vz = 0.0;
  t.roll = roll;
  return t;
}

}  // namespace susano::ai::testing
