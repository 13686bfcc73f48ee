// Parameters of the simulated game controller and automatic referee: the match (halves, teams,
// sides, timestamps), the rules' distances and times, and the game controller's own timings.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/field_geometry.h"
#include "common/ids.h"
#include "ssl_gc_game_event.pb.h"
#include "ssl_gc_referee_message.pb.h"

namespace susano::sim {

/// Distances, speeds and times from the SSL rules (2024 edition, section numbers cited) and the
/// ssl-game-controller defaults that implement them. Division-dependent values are resolved by
/// for_division(). Distances "from a robot" are from its nearest side, with an assumed robot
/// radius of FieldGeometry::max_robot_radius (rules 2.1.3).
struct RuleParams {
  // ---- stopping the game (rules 5.1) ----
  double stop_max_speed = 1.5;      // [m/s] robots in STOP (rules 5.1.1, 8.4.3 Robot Stop Speed)
  double stop_ball_distance = 0.5;  // [m] robot side to ball in STOP (rules 5.1.1)
  double foul_grace_period = 2.0;   // [s] to slow down, to leave an area, between reports
                                    // of one foul (rules 5.1.2, 8.4.1, 8.4.2, 8.4.3)

  // ---- ball placement (rules 5.2) ----
  double placement_time = 30.0;         // [s] to place the ball (rules 5.2)
  double placement_time_top_up = 10.0;  // [s] added per interference (8.4.3 Placement Interference)
  double placement_tolerance = 0.15;    // [m] ball to target for success (rules 5.2)
  double placement_robot_distance_own_free_kick = 0.05;  // [m] robot side to ball (rules 5.2)
  double placement_robot_distance_other = 0.5;           // [m] robot side to ball (rules 5.2)
  double placement_min_duration = 2.0;           // [s] before the game continues (rules 5.2)
  double placement_interference_distance = 0.5;  // [m] to the ball-target line (rules 8.4.3)
  double placement_not_required_distance = 1.0;  // [m] ball to target (rules 5.2)
  double placement_not_required_defense_distance = 0.7;  // [m] ball to defense areas (rules 5.2)
  int placement_failures_limit = 5;    // failures before a team may no longer place (rules 5.2)
  double free_kick_line_offset = 0.2;  // [m] free kick position to field lines (rules 5.3.3)
  double free_kick_defense_area_offset = 1.0;  // [m] free kick position to defense areas (5.3.3)
  double throw_in_offset = 0.2;                // [m] from the touch line (rules 6.1.1)
  double goal_kick_goal_line_offset = 1.0;     // [m] from the goal line (rules 6.2.1)
  double corner_kick_goal_line_offset = 0.2;   // [m] from the goal line (rules 6.2.2)
  double corner_kick_touch_line_offset = 0.2;  // [m] from the touch line (rules 6.2.1, 6.2.2)

  // ---- resuming the game (rules 5.3, 5.4) ----
  double defender_ball_distance = 0.5;   // [m] defender side to ball at kickoff/free kick (5.3.3)
  double ball_in_play_distance = 0.05;   // [m] the ball is in play once it moved this far (5.4)
  double kickoff_timeout = 10.0;         // [s] kickoff taken within (rules 5.4)
  double free_kick_timeout = 10.0;       // [s] free kick taken within: A 5, B 10 (rules 5.4)
  double penalty_timeout = 10.0;         // [s] penalty kick decided within (rules 5.3.5)
  double penalty_behind_distance = 1.0;  // [m] other robots behind the ball at a penalty (5.3.5)

  // ---- goals (rules 7) ----
  double max_goal_ball_height = 0.15;  // [m] after the scoring team's last touch (rules 7)
  double goal_foul_window = 2.0;       // [s] no non-stopping foul this long before a goal (7)

  // ---- offenses (rules 8) ----
  double no_progress_timeout = 10.0;          // [s] A 5, B 10 (rules 8.1)
  double keeper_held_ball_timeout = 10.0;     // [s] ball in a defense area: A 5, B 10 (8.4.1)
  double defense_area_distance = 0.2;         // [m] robot side to opponent defense area (8.4.1)
  double max_dribbling_distance = 1.0;        // [m] (rules 8.4.1 Excessive Dribbling)
  double max_ball_speed = 6.5;                // [m/s] 3D, after a kick (rules 8.4.2 Ball Speed)
  double crash_speed = 1.5;                   // [m/s] relative speed along the centre line (8.4.2)
  double crash_drawn_speed_difference = 0.3;  // [m/s] below: both at fault (rules 8.4.2)
  int fouls_per_yellow_card = 3;              // every third foul is a yellow card (rules 8.4)
  double yellow_card_duration = 120.0;        // [s] of playing time (rules 5.5.1)
  int yellow_cards_for_red = 2;  // active yellow cards before the next one is red (5.5.1)

  // ---- match structure (rules 4.4; robots per team: FieldGeometry::max_robots_per_team) ----
  std::uint32_t timeouts = 4;   // per team (rules 4.4.2)
  double timeout_time = 300.0;  // [s] per team for all timeouts (rules 4.4.2)

  /// The values for a division (A: 5 s free kick, no-progress and keeper timeouts; B: 10 s).
  static RuleParams for_division(Division division);
};

/// One team as the game controller knows it.
struct TeamConfig {
  std::string name;              // TeamInfo.name
  std::uint32_t goalkeeper = 0;  // keeper pattern id (rules 4.3.5)
  /// The team places the ball itself; only used when automatic placement is off.
  bool can_place_ball = true;
};

struct RefereeConfig {
  FieldGeometry geometry = FieldGeometry::division_b();
  RuleParams rules = RuleParams::for_division(Division::kB);
  double half_duration = 300.0;       // [s] playing time per half (rules 4.4.1)
  double half_time_duration = 300.0;  // [s] half-time break (rules 4.4.1)
  /// The simulator places the ball (the referee returns teleport requests), as
  /// ssl-simulation-controller does; otherwise the teams place it (BALL_PLACEMENT_*).
  bool automatic_ball_placement = true;
  /// Teams, indexed by static_cast<int>(TeamColor).
  std::array<TeamConfig, 2> teams{TeamConfig{"Blue", 0, true}, TeamConfig{"Yellow", 0, true}};
  TeamColor first_kickoff_team = TeamColor::kBlue;  // kicks off the first half (rules 4.3.4)
  bool blue_on_positive_half = false;               // blue defends the goal at +x in the first half
  bool switch_sides_at_half_time = true;
  /// Added to simulated time for every timestamp in the messages [us since the UNIX epoch].
  std::uint64_t epoch_us = 0;
  std::string source_identifier = "susano";  // Referee.source_identifier
  MatchType match_type = UNKNOWN_MATCH;      // Referee.match_type

  // ---- game controller timings (ssl-game-controller defaults) ----
  /// Robots must have been ready this long before the game continues [s]
  /// (GC preparation-time-before-resume).
  double preparation_time = 2.0;
  /// After a kickoff or penalty preparation of this length the game starts even if robots are
  /// not in legal positions [s] (the GC's prepare timeout; the real GC waits for the operator).
  double prepare_timeout = 10.0;
  /// After a STOP of this length with a next command the game continues even if robots are too
  /// close to the ball [s] (rules 5.1.2; the real GC waits for the operator).
  double stop_timeout = 10.0;
  /// A HALT issued by the game controller itself (start, stage changes) turns into STOP after
  /// this long [s]; a HALT given from outside stays.
  double halt_resume_delay = 2.0;
  /// The ball is steady below this speed [m/s] (GC ballSteadyThreshold).
  double ball_steady_speed = 0.2;
  /// The ball is stationary for a successful placement below this speed [m/s].
  double ball_stationary_speed = 0.05;
  /// Slack [m] below the required robot-ball distance before robots count as too close
  /// (GC distanceThreshold).
  double distance_tolerance = 0.05;
  /// The ball moved less than this [m] counts as no progress (GC NoProgressDetector).
  double no_progress_tolerance = 0.1;
  /// Automatic placement: wait this long in STOP before placing, and between placements [s]
  /// (ssl-simulation-controller waits 0.5 s).
  double auto_placement_delay = 0.5;
  /// Automatic placement: the ball is placed again when farther than this from the target [m]
  /// (ssl-simulation-controller uses 0.1).
  double auto_placement_tolerance = 0.1;
  /// Game events the automatic referee does not report (the GC's "ignore" behaviour).
  std::vector<GameEvent::Type> disabled_game_events;

  const TeamConfig& team(TeamColor color) const { return teams[static_cast<int>(color)]; }
  TeamConfig& team(TeamColor color) { return teams[static_cast<int>(color)]; }

  /// A configuration with a division's geometry and rules.
  static RefereeConfig for_division(Division division);

  /// Describes the first invalid parameter ("half_duration must be positive, got -1"), or
  /// nullopt.
  std::optional<std::string> validate() const;
};

}  // namespace susano::sim
