// The referee engine: the simulated game controller with its automatic referee, the match's state
// machine as ssl-game-controller runs it (stages, commands, timers, team infos, score, ball
// placement, continuation), fed each vision tick with ground truth, producing Referee messages in
// simulated time. Deterministic: no wall clock, no randomness, no unordered iteration.
// Named RefereeEngine so that it is not taken for a team's Controller (common/controller.h), nor
// for the protobuf message ::Referee it publishes. Its definition is split by concept:
// referee_engine.cpp (entry points, clocks), state_machine.cpp (commands, stages, game events),
// engine_detectors.cpp (no progress, timeouts, stage ends), continuation.cpp, referee_message.cpp.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "common/geometry.h"
#include "sim/body_state.h"
#include "sim/referee/autoref.h"
#include "sim/referee/game_state.h"
#include "sim/referee/referee_config.h"
#include "sim/sim_event.h"
#include "sim/teleport.h"
#include "ssl_gc_game_event.pb.h"
#include "ssl_gc_referee_message.pb.h"

namespace susano::sim {

class RefereeEngine {
 public:
  /// Starts in NORMAL_FIRST_HALF_PRE with HALT, the first kickoff as next command.
  /// Throws std::invalid_argument when the configuration is invalid (RefereeConfig::validate).
  explicit RefereeEngine(const RefereeConfig& config);

  /// Advances to simulated time `t` [s] (not earlier than the last update) with the world as it
  /// is now and the simulator events since the last update: counts the clocks, lets the
  /// automatic referee judge, applies its events and continues the game when it is ready.
  void update(double t, const BallState& ball, std::span<const RobotState> robots,
              std::span<const SimEvent> events_since_last_update);

  /// The latest Referee message; always complete (IsInitialized), reused between updates.
  const Referee& message() const { return message_; }
  /// Game events applied by the last update() and by the external calls made before it (for
  /// traces and statistics).
  std::span<const GameEvent> new_game_events() const { return new_events_; }
  /// A ball placement by the simulator (automatic placement, or the human referee's part at
  /// kickoffs and penalties) that the caller should apply before the next step; cleared by the
  /// call.
  std::optional<BallTeleport> take_teleport_request();

  /// Gives a command from outside (a scenario, a test, an operator), effective immediately. A
  /// BALL_PLACEMENT_* needs `designated_position` [m]; other commands keep the current one.
  /// Returns false (and changes nothing) for the deprecated GOAL_* commands or a placement
  /// without a position.
  bool set_command(Referee_Command command, std::optional<Vec2> designated_position = std::nullopt);
  /// Sets the command that follows the next continuation (nullopt clears it).
  bool set_next_command(std::optional<Referee_Command> command);
  /// Applies a game event from outside, as an automatic referee or the operator would.
  void add_game_event(GameEvent event);
  /// Moves to a stage from outside (as the operator's "next stage" or "end game").
  void set_stage(Referee_Stage stage);

  Referee_Stage stage() const { return stage_; }
  Referee_Command command() const { return to_proto(command_); }
  const Command& current_command() const { return command_; }
  const std::optional<Command>& next_command() const { return next_command_; }
  /// The phase of play, including whether the ball is in play (not in the message).
  const GameState& game_state() const { return game_state_; }
  std::uint32_t score(TeamColor team) const { return team_state(team).score; }
  std::uint32_t foul_count(TeamColor team) const {
    return static_cast<std::uint32_t>(team_state(team).fouls.size());
  }
  bool blue_on_positive_half() const { return blue_on_positive_half_; }
  /// The designated position [m] while the game is stopped for a restart.
  const std::optional<Vec2>& placement_position() const { return placement_pos_; }
  /// Simulated time of the last update [s].
  double time() const { return time_; }
  const RefereeConfig& config() const { return config_; }

 private:
  struct Foul {
    double time = 0.0;  // [s]
    GameEvent event;
  };
  struct TeamState {
    std::string name;
    std::uint32_t score = 0;
    std::vector<double> yellow_cards;  // [s] playing time left of every card given (0: expired)
    std::uint32_t red_cards = 0;
    std::uint32_t timeouts_left = 0;
    double timeout_time_left = 0.0;  // [s]
    std::uint32_t goalkeeper = 0;
    std::vector<Foul> fouls;
    std::uint32_t placement_failures = 0;
    bool placement_failures_reached = false;
    bool can_place_ball = true;
    int max_allowed_bots = 0;
  };
  /// A pending change: a game event to apply or a command to issue.
  using Change = std::variant<GameEvent, Command>;

  TeamState& team_state(TeamColor team) { return teams_[static_cast<int>(team)]; }
  const TeamState& team_state(TeamColor team) const { return teams_[static_cast<int>(team)]; }

  void apply_changes();
  void apply_command(const Command& command);
  void apply_event(GameEvent event);
  void judge_possible_goal(const GameEvent& possible);
  void change_stage(Referee_Stage stage);
  void count_time(double dt);
  void update_ball_in_play();
  void detect_no_progress();
  void detect_placement_timeout();
  void detect_penalty_timeout();
  void end_stages();
  void continue_game();
  void continue_from_stop();
  void continue_from_prepare();
  bool ready_after_preparation(bool issues);
  bool stop_issues() const;
  bool kickoff_issues() const;
  bool penalty_issues() const;
  bool placement_required_now() const;
  std::optional<TeamColor> placing_team();
  void referee_places_ball();
  void update_max_bots();
  void add_yellow_card(TeamColor team);
  std::optional<Command> next_command_for_event(const GameEvent& event) const;
  bool placement_allowed(TeamColor team) const;
  bool event_enabled(GameEvent::Type type) const;
  std::uint64_t timestamp_us(double t) const;
  void build_message();
  void fill_team(Referee_TeamInfo* info, const TeamState& team) const;
  AutorefView autoref_view() const;

  RefereeConfig config_;
  AutoRef autoref_;

  // World as seen at the last update.
  double time_ = 0.0;  // [s]
  bool started_ = false;
  BallState ball_;
  std::vector<RobotState> robots_;

  // Match state.
  Referee_Stage stage_ = Referee_Stage_NORMAL_FIRST_HALF_PRE;
  double stage_time_left_ = 0.0;  // [s]
  Command command_;
  std::optional<Command> next_command_;
  std::uint32_t command_counter_ = 0;
  std::uint64_t command_timestamp_ = 0;  // [us]
  double command_time_ = 0.0;            // [s] when the current command was issued
  GameState game_state_;
  double action_time_left_ = 0.0;      // [s] current_action_time_remaining
  std::optional<Vec2> placement_pos_;  // [m]
  bool blue_on_positive_half_ = false;
  std::array<TeamState, 2> teams_;
  std::vector<GameEvent> game_events_;  // since the last running command (Referee.game_events)
  bool game_events_changed_ = true;
  std::vector<GameEvent> new_events_;
  std::size_t reported_events_ = 0;  // new_events_ already returned after the last update
  std::vector<Change> pending_;
  std::uint64_t event_serial_ = 0;

  // Continuation.
  bool halt_auto_resume_ = false;         // the current HALT was issued by the game controller
  bool pending_halt_from_stage_ = false;  // the queued HALT comes from a stage change
  std::optional<TeamColor> last_prepare_team_;      // team of the last kickoff/penalty preparation
  Vec2 ball_reference_ = Vec2::Zero();              // [m] ball at the last command
  std::optional<double> ready_since_;               // [s] no continuation issues since
  std::optional<double> placement_succeeded_time_;  // [s]
  std::optional<TeamColor> chosen_placing_team_;    // for a force start (rules 5.2: by chance)
  TeamColor next_chosen_team_ = TeamColor::kBlue;   // deterministic stand-in for the coin
  std::optional<double> last_teleport_time_;        // [s]
  std::optional<BallTeleport> teleport_request_;

  // No progress (rules 8.1).
  std::optional<Vec2> no_progress_ball_;     // [m]
  std::optional<double> no_progress_since_;  // [s]

  std::vector<GameEvent> autoref_events_;  // scratch
  Referee message_;
};

}  // namespace susano::sim
