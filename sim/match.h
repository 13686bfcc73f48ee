// The lock-step match: simulator, vision, referee and two controllers advance together, and
// observers (trace, log, renderer, statistics) watch every tick without changing anything.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/controller.h"
#include "common/observation.h"
#include "common/robot_command.h"
#include "messages_robocup_ssl_wrapper.pb.h"
#include "sim/game_controller.h"
#include "sim/packet_buffer.h"
#include "sim/simulator.h"
#include "sim/vision.h"
#include "sim/vision_realism.h"

namespace susano::sim {

struct MatchConfig {
  SimConfig sim = SimConfig::for_division(Division::kB);
  RefereeConfig referee;
  VisionRealism realism;     // default: the `none` preset
  int steps_per_tick = 3;    // physics steps per vision and controller tick (3 x 5 ms: 66.7 Hz)
  double duration = 600.0;   // [s] simulated; the match also ends at POST_GAME
  std::uint64_t seed = 1;    // every random choice of the match comes from this
  int robots_per_team = -1;  // -1: the division's maximum (11 A, 6 B)

  /// A configuration for a division: geometry, rules and robot count from the presets.
  static MatchConfig for_division(Division division);
  /// Describes the first invalid setting, or nullopt.
  std::optional<std::string> validate() const;
};

/// Everything an observer sees at one tick. References are valid during the call only.
struct MatchTick {
  double time = 0.0;                          // [s] simulated
  const Simulator& simulator;                 // ground truth: ball(), robots()
  std::span<const SimEvent> sim_events;       // touches, kicks, collisions since the last tick
  const Referee& referee;                     // the referee message of this tick
  std::span<const GameEvent> game_events;     // new game events since the last tick
  std::span<const SSL_WrapperPacket> vision;  // packets delivered to the teams this tick
  const TeamCommand& blue;                    // what each controller asked, with annotations
  const TeamCommand& yellow;
  std::span<const std::string> command_errors;  // commands the simulator rejected this tick
  bool new_referee_command = false;             // the referee's command changed at this tick

  const TeamCommand& command(TeamColor team) const {
    return team == TeamColor::kBlue ? blue : yellow;
  }
};

class MatchObserver {
 public:
  virtual ~MatchObserver() = default;
  /// Called after every tick.
  virtual void on_tick(const MatchTick& tick) = 0;
  /// Called once when the match ends.
  virtual void on_end() {}
};

/// What a finished match says.
struct MatchSummary {
  std::uint32_t blue_score = 0;
  std::uint32_t yellow_score = 0;
  std::map<std::string, int> events;  // game event type name -> count, ordered by name
  int kicks = 0;
  int touches = 0;
  int command_errors = 0;
  double sim_seconds = 0.0;
  std::uint64_t ticks = 0;
  std::string final_stage;
  std::uint64_t trace_hash = 0;  // hash of the ground truth at every tick (determinism checks)
};

class Match {
 public:
  /// Controllers must outlive the match. Throws std::invalid_argument for a bad configuration.
  Match(MatchConfig config, Controller& blue, Controller& yellow);

  /// Observers must outlive the match; they are called in the order they were added.
  void add_observer(MatchObserver& observer) { observers_.push_back(&observer); }

  /// Moves the ball or a robot (or puts one on or off the field) as the simulation protocol's
  /// teleport does, e.g. to set a scenario's initial state before the first tick.
  [[nodiscard]] SimResult teleport_ball(const BallTeleport& t) {
    return simulator_.teleport_ball(t);
  }
  [[nodiscard]] SimResult teleport_robot(const RobotTeleport& t) {
    return simulator_.teleport_robot(t);
  }

  /// Plays one tick (steps_per_tick physics steps, referee, vision, controllers, observers).
  /// False once the match is over (duration reached or POST_GAME).
  bool tick();
  /// Plays until the end and returns the summary.
  MatchSummary run();

  bool finished() const;
  const MatchSummary& summary() const { return summary_; }
  const Simulator& simulator() const { return simulator_; }
  const GameController& referee() const { return referee_; }
  GameController& referee() { return referee_; }
  const MatchConfig& config() const { return config_; }
  /// The field geometry every team is told about.
  const FieldGeometry& geometry() const { return config_.sim.geometry; }

 private:
  void place_robots_for_kickoff();
  void handle_robots();
  void build_observation(TeamColor team, Observation& observation) const;
  void apply_commands(TeamColor team, const TeamCommand& command);
  void update_summary();

  MatchConfig config_;
  Simulator simulator_;
  Vision vision_;
  GameController referee_;
  Controller& blue_;
  Controller& yellow_;
  std::vector<MatchObserver*> observers_;

  std::vector<SimEvent> tick_events_;
  PacketBuffer delivered_;
  std::optional<SSL_GeometryData> latest_geometry_;
  Observation observation_;
  TeamCommand blue_command_;
  TeamCommand yellow_command_;
  std::vector<std::string> command_errors_;
  MatchSummary summary_;
  bool ended_ = false;
  bool blue_on_positive_half_ = false;
  std::optional<std::uint32_t> last_command_counter_;
  std::vector<RobotId> sent_off_;  // robots taken off for cards, in the order they left
};

}  // namespace susano::sim
