// Passes, interceptions, shots and goals recognised in a match's stream of ticks: a reusable
// module for scenario expectations and the benchmark's statistics. It reads only what any
// recording of a match has (ball, touches and kicks, the referee's state), not the simulator.
//
// Definitions (each kick gets exactly one of kPass, kInterception or kKickEnded):
// - a kick is a firing of a robot's kicker while the ball may be played;
// - a shot is a kick whose line crosses the opponent's goal line within `shot_margin` of the
//   goal mouth and whose ball, by the ball model, gets that far; on target: between the posts;
// - a pass is a kick whose next touch is by a team mate of the kicker;
// - an interception is a kick whose next touch is by an opponent (a save is an intercepted shot);
// - otherwise the kick ends in a goal, out of the field, stopped by the referee, or touched again
//   by the kicker first (after `self_touch_grace`).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "common/ball_model.h"
#include "common/field_geometry.h"
#include "common/ids.h"

namespace susano::scenarios {

/// A robot's contact with the ball.
struct BallContact {
  enum class Kind { kTouch, kKick };
  Kind kind = Kind::kTouch;
  double time = 0.0;  // [s] simulated
  RobotId robot;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // [m] the ball, at the contact
  double speed = 0.0;  // kKick: [m/s] 3D ball speed right after the kick
  double angle = 0.0;  // kKick: [degree] above the ground (0: straight)
};

/// What the analysis reads at one tick (see match_play_input.h for a match's ticks).
struct PlayInput {
  double time = 0.0;                                        // [s] simulated
  Eigen::Vector2d ball_position = Eigen::Vector2d::Zero();  // [m]
  Eigen::Vector2d ball_velocity = Eigen::Vector2d::Zero();  // [m/s]
  double ball_height = 0.0;                                 // [m] above the carpet
  /// Touches and kicks since the previous tick, in the order they happened.
  std::span<const BallContact> contacts;
  /// The referee's command lets the ball be played (NORMAL_START, FORCE_START, DIRECT_FREE_*).
  bool ball_in_play = true;
  bool blue_on_positive_half = false;  // blue defends the goal at positive x
  /// The referee awarded a goal to this team at this tick.
  std::optional<TeamColor> referee_goal;
};

struct PlayAnalysisParams {
  /// [s] touches by the kicker this soon after its kick belong to the kick (contact chatter).
  double self_touch_grace = 0.1;
  /// [m] a kick this far outside a post still counts as a shot (aimed at the goal, missed).
  double shot_margin = 0.2;
  /// Goals are the referee's GOAL events; when false, the ball entering a goal (for runs without
  /// the automatic referee).
  bool goals_from_referee = true;
  /// The model by which the analysis tells whether a kick reaches the goal line.
  BallModelParams ball_model = ball_presets::erforce_field();
};

/// A kick as it left the robot.
struct Kick {
  RobotId kicker;
  double time = 0.0;                                    // [s]
  Eigen::Vector2d position = Eigen::Vector2d::Zero();   // [m] the ball at the kick
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();  // unit, horizontal (zero: not known)
  double speed = 0.0;                                   // [m/s] 3D
  double angle = 0.0;                                   // [degree] above the ground
  bool shot = false;       // aimed at the opponent goal (see the definitions above)
  bool on_target = false;  // a shot between the posts

  bool chip() const { return angle > 0.0; }
};

/// How a kick ended.
enum class KickOutcome {
  kReceived,     // next touch by a team mate (a pass)
  kIntercepted,  // next touch by an opponent
  kGoal,         // the ball entered a goal
  kOut,          // the ball left the field
  kStopped,      // the referee stopped play first
  kRetouched,    // the kicker touched it again first
};
std::string_view to_string(KickOutcome outcome);

enum class PlayEventType {
  kTouch,         // a robot started touching the ball (robot)
  kKick,          // a kick left a robot (robot: the kicker, kick)
  kPass,          // a kick received by a team mate (robot: the receiver, kick)
  kInterception,  // a kick taken by an opponent (robot: the interceptor, kick)
  kKickEnded,     // a kick that ended otherwise (kick, outcome)
  kGoal,          // a goal (team: the scoring team; kick: the kick that went in, if one did)
};
std::string_view to_string(PlayEventType type);

struct PlayEvent {
  PlayEventType type = PlayEventType::kTouch;
  double time = 0.0;  // [s] when it was recognised
  RobotId robot;      // see PlayEventType; for kGoal the last robot to touch (if any)
  TeamColor team = TeamColor::kBlue;  // the robot's team; for kGoal the scoring team
  std::optional<Kick> kick;
  KickOutcome outcome = KickOutcome::kReceived;             // kPass, kInterception and kKickEnded
  Eigen::Vector2d ball_position = Eigen::Vector2d::Zero();  // [m] when it was recognised
};

/// Counts per team.
struct TeamPlayStatistics {
  int touches = 0;
  int kicks = 0;
  int passes_attempted = 0;  // kicks that are not shots
  int passes_completed = 0;  // of those, received by a team mate
  int interceptions = 0;     // opponents' kicks (passes or shots) whose next touch was ours
  int shots = 0;
  int shots_on_target = 0;
  int goals = 0;
  double possession_time = 0.0;  // [s] of ball-in-play time with this team the last to touch
};

struct PlayStatistics {
  std::array<TeamPlayStatistics, 2> teams;  // indexed by static_cast<int>(TeamColor)
  double ball_in_play_time = 0.0;           // [s]

  const TeamPlayStatistics& team(TeamColor color) const { return teams[static_cast<int>(color)]; }
  TeamPlayStatistics& team(TeamColor color) { return teams[static_cast<int>(color)]; }
};

class PlayAnalyzer {
 public:
  /// Throws std::invalid_argument when the ball model parameters are bad.
  explicit PlayAnalyzer(const FieldGeometry& field, PlayAnalysisParams params = {});

  /// Reads one tick; returns the events recognised in it (valid until the next update). No
  /// allocation once the buffers have grown to a tick's worth of events.
  std::span<const PlayEvent> update(const PlayInput& input);

  /// The events of the last update.
  std::span<const PlayEvent> events() const { return events_; }
  const PlayStatistics& statistics() const { return statistics_; }
  /// The kick whose next touch has not come yet, if any.
  const std::optional<Kick>& open_kick() const { return open_; }
  /// The last kick seen (open or ended), if any.
  const std::optional<Kick>& last_kick() const { return last_kick_; }
  /// The robot that touched the ball last while it was in play (forgotten when play stops).
  const std::optional<RobotId>& last_touch() const { return last_touch_; }
  /// The ball is inside a goal now: the defending team's side (+1 positive x, -1), or 0.
  int ball_in_goal() const { return in_goal_; }
  const FieldGeometry& field() const { return field_; }

 private:
  void on_contact(const BallContact& contact, const PlayInput& input);
  void end_kick(KickOutcome outcome, const PlayInput& input, std::optional<RobotId> toucher);
  void classify(Kick& kick, const PlayInput& input) const;
  void emit(PlayEvent event) { events_.push_back(std::move(event)); }
  /// The team that attacks the goal on side `side` (+1 or -1).
  TeamColor attacker_of(int side, bool blue_on_positive_half) const;

  FieldGeometry field_;
  PlayAnalysisParams params_;
  BallModel model_;
  std::vector<PlayEvent> events_;
  PlayStatistics statistics_;
  std::optional<Kick> open_;
  std::optional<Kick> last_kick_;
  std::optional<RobotId> last_touch_;
  int in_goal_ = 0;
  std::optional<double> last_time_;  // [s]
};

}  // namespace susano::scenarios
