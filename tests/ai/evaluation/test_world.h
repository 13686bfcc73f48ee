// Small builders of AI world states for the evaluation tests.
#pragma once

#include <cstdint>

#include "ai/world_state.h"
#include "common/ball_model.h"

namespace susano::ai::fixture {

/// A tracked robot at `position` [m] moving at `velocity` [m/s].
inline TrackedRobot robot(std::uint32_t id, bool ours, Vec2 position,
                          Vec2 velocity = Vec2::Zero()) {
  TrackedRobot r;
  r.id = id;
  r.ours = ours;
  r.position = position;
  r.velocity = velocity;
  return r;
}

/// A world of `division` with the ball at rest at `ball` [m] and no robots; no keepers (ids
/// that nobody has).
inline WorldState world(Division division, Vec2 ball = Vec2::Zero()) {
  WorldState w;
  w.field = FieldGeometry::for_division(division);
  w.ball.position = ball;
  w.ball.visible = true;
  w.our_keeper = 99;
  w.their_keeper = 99;
  return w;
}

/// The default ball model (erforce_field: A_f 2.79, A_s 0.33, k 0.7).
inline const BallModel& model() {
  static const BallModel m;
  return m;
}

}  // namespace susano::ai::fixture
