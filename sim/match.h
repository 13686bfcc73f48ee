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
#include "sim/packet_buffer.h"
#include "sim/radio_link.h"
#include "sim/realism.h"
#include "sim/referee/referee_engine.h"
#include "sim/simulator.h"
#include "sim/vision.h"

namespace susano::sim {

struct MatchConfig {
  SimConfig sim = SimConfig::for_division(Division::kB);
  RefereeConfig referee;
  Realism realism;           // vision, radio and robots; default: the `none` preset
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
  double time = 0.0;           // [s] simulated
  const Simulator& simulator;  // ground truth: ball(), robots()
  /// Touches, kicks, collisions and lost commands since the last tick.
  std::span<const SimEvent> sim_events;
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
  int commands_lost = 0;   // robot commands the radio lost (realism robot_command_loss)
  int responses_lost = 0;  // robot reports the radio lost (realism robot_response_loss)
  double sim_seconds = 0.0;
  std::uint64_t ticks = 0;
  std::string final_stage;
  std::uint64_t trace_hash = 0;  // hash of the ground truth at every tick (determinism checks)
  /// The longest time [s] the game stayed stopped in one command (HALT outside the breaks,
  /// STOP, BALL_PLACEMENT_*, PREPARE_*, TIMEOUT_*) and that command's name.
  double longest_stoppage = 0.0;
  std::string longest_stoppage_command;
  /// The longest time [s] a half or a break went on after its clock ran out.
  double longest_stage_overrun = 0.0;
  /// Teams the referee booked for not being ready (UNSPORTING_BEHAVIOR_MINOR), in order:
  /// "123.4 s blue: Not ready after 30 s of STOP: robots closer than 0.5 m to the ball".
  std::vector<std::string> not_ready;
  /// Goals scored in the penalty shoot-out of a knockout game (also counted in the score, as
  /// the game controller counts them); `shootout` says whether there was one.
  bool shootout = false;
  std::uint32_t blue_shootout_goals = 0;
  std::uint32_t yellow_shootout_goals = 0;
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
  /// The world itself, to set up a situation before or between ticks (tests, scenarios).
  Simulator& simulator() { return simulator_; }
  const RadioLink& radio() const { return radio_; }
  const Vision& vision() const { return vision_; }
  const RefereeEngine& referee() const { return referee_; }
  RefereeEngine& referee() { return referee_; }
  const MatchConfig& config() const { return config_; }
  /// The field geometry every team is told about.
  const FieldGeometry& geometry() const { return config_.sim.geometry; }

 private:
  void place_robots_for_kickoff();
  void handle_robots();
  void build_observation(TeamColor team, Observation& observation) const;
  void apply_commands(TeamColor team, const TeamCommand& command);
  /// Collects what the radio did (lost commands) into the tick's events.
  void collect_radio_events();
  void update_summary();

  MatchConfig config_;
  Simulator simulator_;
  RadioLink radio_;
  Vision vision_;
  RefereeEngine referee_;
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
  // Summary bookkeeping: the command being timed and since when, the stage clock's run-out.
  std::optional<std::uint32_t> timed_command_counter_;
  double timed_command_start_ = 0.0;  // [s]
  bool timed_command_is_stoppage_ = false;
  Referee_Command timed_command_ = Referee_Command_HALT;
  std::optional<double> stage_clock_out_since_;  // [s]
  Referee_Stage stage_clock_stage_ = Referee_Stage_NORMAL_FIRST_HALF_PRE;
  std::vector<RobotId> sent_off_;  // robots taken off for cards, in the order they left
};

}  // namespace susano::sim
