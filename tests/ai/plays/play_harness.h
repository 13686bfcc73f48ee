// TEST-ONLY lock-step loop for the plays: the simulator with its robots' realism, its vision and
// radio, the AI's tracker and ball predictor, the plays' commands through the Navigator, as a
// match runs them (physics steps, capture, delayed delivery, one Observation per tick, commands
// for the next steps). Blue is our team, on the negative half (team frame = field frame).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ai/ball_prediction.h"
#include "ai/navigation/navigator.h"
#include "ai/plays/play_command.h"
#include "ai/plays/play_context.h"
#include "ai/tracking/tracker.h"
#include "common/observation.h"
#include "sim/packet_buffer.h"
#include "sim/radio_link.h"
#include "sim/realism.h"
#include "sim/sim_event.h"
#include "sim/simulator.h"
#include "sim/vision.h"

namespace susano::ai::test {

class PlayHarness {
 public:
  /// Division `division` with its default cameras, the whole `realism` (vision, radio, robots),
  /// random `seed`.
  PlayHarness(Division division, const sim::Realism& realism, std::uint64_t seed);

  sim::Simulator& simulator() { return simulator_; }
  const sim::Simulator& simulator() const { return simulator_; }
  const RobotSpecs& specs() const { return simulator_.config().specs(TeamColor::kBlue); }
  const FieldGeometry& field() const { return simulator_.config().geometry; }
  double time() const { return simulator_.time(); }

  void place_robot(std::uint32_t id, const Vec2& position, double orientation,
                   TeamColor team = TeamColor::kBlue);
  void place_ball(const Vec2& position);
  /// The ball at `position` [m] rolling at `velocity` [m/s] (no sliding phase).
  void roll_ball(const Vec2& position, const Vec2& velocity);

  /// Runs `duration` [s] of ticks without commands, so that the tracker settles.
  void settle(double duration);

  /// One tick: physics, vision, tracker, ball predictor; `decide(harness)` then calls
  /// context()/execute() for the robots it moves. Returns false when our robots' world is not
  /// ready (the robot is not tracked yet): decide is not called then.
  template <typename Decide>
  void tick(Decide&& decide) {
    advance();
    navigator_.begin_tick(*world_);
    commands_.robots.clear();
    decide(*this);
    finish_tick();
  }

  /// The context of our robot `id` this tick (nullopt while it is not tracked).
  std::optional<PlayContext> context(std::uint32_t id) const;
  /// Sends `command` to our robot `id` through the navigation (and the kicker, the dribbler).
  void execute(std::uint32_t id, const PlayCommand& command);

  const WorldState& world() const { return *world_; }
  const BallTrajectory& ball_trajectory() const { return *trajectory_; }
  /// Simulator events of the last tick (kicks, contacts).
  const std::vector<sim::SimEvent>& events() const { return events_; }
  /// The ground truth of a robot.
  std::optional<sim::RobotState> truth(std::uint32_t id, TeamColor team = TeamColor::kBlue) const;
  const Navigator& navigator() const { return navigator_; }

  static constexpr int kStepsPerTick = 3;  // 66.7 Hz as in a match

 private:
  void advance();
  void finish_tick();

  sim::Simulator simulator_;
  sim::Vision vision_;
  sim::RadioLink radio_;
  Tracker tracker_;
  BallPredictor predictor_;
  Navigator navigator_;
  sim::PacketBuffer delivered_;
  Observation observation_;
  TeamCommand commands_;
  const WorldState* world_ = nullptr;
  std::optional<BallTrajectory> trajectory_;
  std::vector<sim::SimEvent> events_;
  std::vector<std::string> errors_;
};

}  // namespace susano::ai::test
