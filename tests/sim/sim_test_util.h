// Small helpers for simulator tests: a world, robots placed by hand, stepping for a while.
#pragma once

#include <gtest/gtest.h>

#include <cmath>

#include "sim/simulator.h"

namespace susano::sim::testing {

inline SimConfig division_b_config() {
  return SimConfig::for_division(Division::kB);
}

inline void place_robot(Simulator& sim, RobotId id, double x, double y, double orientation) {
  RobotTeleport t;
  t.id = id;
  t.x = x;
  t.y = y;
  t.orientation = orientation;
  t.present = true;
  ASSERT_FALSE(sim.teleport_robot(t).has_value());
}

inline void place_ball(Simulator& sim, double x, double y, double vx = 0.0, double vy = 0.0,
                       double z = 0.0, double vz = 0.0) {
  BallTeleport t;
  t.x = x;
  t.y = y;
  t.z = z;
  t.vx = vx;
  t.vy = vy;
  t.vz = vz;
  ASSERT_FALSE(sim.teleport_ball(t).has_value());
}

/// Puts robot `id` at the origin facing +x with the ball resting on its front, `gap` [m] away.
inline void robot_with_ball_on_front(Simulator& sim, RobotId id, double gap = 0.0) {
  place_robot(sim, id, 0.0, 0.0, 0.0);
  const double front = sim.config().specs(id.team).center_to_dribbler;
  place_ball(sim, front + sim.config().ball_radius + gap, 0.0);
}

/// Steps for `seconds` of simulated time.
inline void run_for(Simulator& sim, double seconds) {
  const int steps = static_cast<int>(std::lround(seconds / sim.config().dt));
  for (int i = 0; i < steps; ++i) sim.step();
}

/// Sends the same command before every step, as a controller at 200 Hz would.
template <typename Command>
void drive_for(Simulator& sim, TeamColor team, const Command& command, double seconds) {
  const int steps = static_cast<int>(std::lround(seconds / sim.config().dt));
  for (int i = 0; i < steps; ++i) {
    ASSERT_FALSE(sim.command(team, command).has_value());
    sim.step();
  }
}

inline RobotCommand local_command(std::uint32_t id, double forward, double left, double angular,
                                  double dribbler = 0.0) {
  RobotCommand c;
  c.id = id;
  c.move = LocalVelocity{forward, left, angular};
  c.dribbler_speed = dribbler;
  return c;
}

}  // namespace susano::sim::testing
