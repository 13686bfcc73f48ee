// The kicker: a charged kicker whose robot touches the ball with its flat front kicks it, straight
// or chipped, at the commanded speed (capped by the robot's specs) on top of the robot's own
// velocity, then recharges. The realism scatters speed, direction and chip angle.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sim/random.h"
#include "sim/robot_realism.h"
#include "sim/sim_event.h"

namespace susano::sim {

class Ball;
class Robot;

/// The kicker's parameters (docs/physics.md section 6).
struct KickerParams {
  double recharge_time = 0.1;  // [s] after a kick before the next
  /// The ball counts as touching the front while the gap between them is at most this [m]
  /// (about Box2D's contact skin at our scale plus the solver's slack).
  double contact_tolerance = 0.002;
};

/// [degree] chip angles stay below vertical: commands above it are refused, noise never passes it.
inline constexpr double kMaxKickAngle = 89.0;

/// How a real kicker misses what it was asked for (RobotRealism's kick fields), each error drawn
/// from its own stream of the match seed. Without noise it draws nothing and changes nothing.
class KickNoise {
 public:
  KickNoise(const RobotRealism& realism, std::uint64_t seed);

  /// The speed [m/s] a kick commanded at `speed` [m/s] leaves with, never below 0.
  double speed(double speed);
  /// The error [rad] of a kick's direction about the robot's heading.
  double direction_error();
  /// The angle [rad] above the ground a chip commanded at `angle` [rad] leaves at, within
  /// [0, kMaxKickAngle]; a straight kick (angle 0) stays straight.
  double chip_angle(double angle);

 private:
  RobotRealism realism_;
  Random speed_random_;
  Random direction_random_;
  Random chip_random_;
};

/// Fires the kicker of the first robot (in table order) that is present, wants to kick and
/// touches the ball with its front, at simulated time `now` [s], with the errors of `noise`, and
/// appends a kKick event to `events` that says what was applied. At most one kick per step: the
/// kicked ball has left every other front.
void fire_kickers(std::span<Robot> robots, Ball& ball, double now, const KickerParams& params,
                  KickNoise& noise, std::vector<SimEvent>& events);

}  // namespace susano::sim
