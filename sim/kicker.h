// The kicker: a charged kicker whose robot touches the ball with its flat front kicks it, straight
// or chipped, at the commanded speed (capped by the robot's specs) on top of the robot's own
// velocity, then recharges.
#pragma once

#include <span>
#include <vector>

#include "sim/sim_event.h"

namespace susano::sim {

class Ball;
class Robot;

/// The kicker's parameters (docs/physics.md, "Kicker").
struct KickerParams {
  double recharge_time = 0.1;  // [s] after a kick before the next
  /// The ball counts as touching the front while the gap between them is at most this [m]
  /// (about Box2D's contact skin at our scale plus the solver's slack).
  double contact_tolerance = 0.002;
};

/// Fires the kicker of the first robot (in table order) that is present, wants to kick and
/// touches the ball with its front, at simulated time `now` [s], and appends a kKick event to
/// `events`. At most one kick per step: the kicked ball has left every other front.
void fire_kickers(std::span<Robot> robots, Ball& ball, double now, const KickerParams& params,
                  std::vector<SimEvent>& events);

}  // namespace susano::sim
