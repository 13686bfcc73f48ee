// A lock-step loop of simulator, simulated vision and the tracker, as a match plays it (physics
// steps, capture, delayed delivery, one Observation per tick), with the ground truth beside the
// tracker's estimate. For the tracker's tests.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "ai/tracking/tracker.h"
#include "common/observation.h"
#include "sim/packet_buffer.h"
#include "sim/realism.h"
#include "sim/simulator.h"
#include "sim/vision.h"

namespace susano::ai::test {

class TrackerHarness {
 public:
  /// Division `division` (its default cameras), vision `realism`, random `seed`, no robots.
  /// The geometry packet publishes `published_ball_model` (default: the simulator's own).
  TrackerHarness(Division division, const sim::VisionRealism& realism, std::uint64_t seed,
                 TrackerParams params = {},
                 std::optional<BallModelParams> published_ball_model = std::nullopt);

  sim::Simulator& simulator() { return simulator_; }
  Tracker& tracker() { return tracker_; }
  const Observation& observation() const { return observation_; }
  /// [s] simulated time.
  double time() const { return simulator_.time(); }

  /// Puts a robot on the field at rest.
  void place_robot(RobotId id, const Vec2& position, double orientation);
  /// The ball at rest at `position`.
  void place_ball(const Vec2& position);
  /// Kicks the ball from where it is (a teleport with the velocity): `velocity` [m/s]
  /// horizontal, `vz` [m/s] upwards. It slides, as after a kick.
  void kick_ball(const Vec2& velocity, double vz = 0.0);
  /// The ball at `position` [m] rolling at `velocity` [m/s] (no sliding phase).
  void roll_ball(const Vec2& position, const Vec2& velocity);
  /// Commands a robot's field-frame velocity [m/s] and angular velocity [rad/s] for the next
  /// tick. The blue team's commands are given to the tracker as its own (set_commands).
  void drive(RobotId id, const Vec2& velocity, double angular = 0.0);

  /// One tick: steps_per_tick physics steps, capture, delivery, Observation, tracker. Returns
  /// the tracker's world at the tick's time.
  const WorldState& tick();
  /// The same without the tracker: the tick's Observation, for a test that updates a tracker
  /// itself.
  const Observation& advance();
  /// Ticks for `duration` [s].
  void run(double duration);

  static constexpr int kStepsPerTick = 3;  // 66.7 Hz as in a match

 private:
  sim::Simulator simulator_;
  sim::Vision vision_;
  Tracker tracker_;
  sim::PacketBuffer delivered_;
  Observation observation_;
  TeamCommand blue_commands_;  // this tick's, for the tracker
};

}  // namespace susano::ai::test
