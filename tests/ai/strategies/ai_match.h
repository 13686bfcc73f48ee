// Lock-step matches with the Susano AI for tests: the match configuration, and an observer that
// counts the fouls the referee records against a team and judges the STOP and HALT rules from the
// ground truth (after the rules' 2 s grace).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/ids.h"
#include "sim/match.h"

namespace susano::ai::testing {

/// [s] the rules' grace after HALT and STOP before robots must obey (rules 5.1.1, 8.4.3).
inline constexpr double kGrace = 2.0;

/// What the observer saw of one team.
struct RuleReport {
  std::map<std::string, int> fouls;  // game event type name -> count, against the team
  int halt_moving = 0;               // ticks with a robot faster than kHaltSpeed after the grace
  int stop_too_fast = 0;             // ticks with a robot faster than 1.5 m/s after the grace
  int stop_too_close = 0;            // ticks with a robot's side within 0.5 m of the ball
  double worst_stop_distance = 1e9;  // [m] least robot-side-to-ball distance seen in STOP
  double worst_stop_speed = 0.0;     // [m/s] highest speed seen in STOP
  int placements = 0;                // BALL_PLACEMENT commands for the team
  int placements_succeeded = 0;      // PLACEMENT_SUCCEEDED by the team
  int placements_failed = 0;         // PLACEMENT_FAILED by the team
  /// BALL_PLACEMENT commands for a ball beyond the walls (a chip over them): no robot can get
  /// there, so they count in none of the above.
  int placements_off_carpet = 0;
  int goals = 0;                     // goals scored by the team
  int command_errors = 0;            // commands of the team the simulator rejected
  int ticks = 0;                     // ticks watched
  int unannotated = 0;         // ticks without a strategy, a possession or a robot's tactic/play
  int robots_unannotated = 0;  // ticks with fewer robot annotations than robots on the field
  std::string first_command_error;
  /// Where the STOP and foul counts come from: "tactic" -> ticks a robot running it stood too
  /// close in STOP, and "FOUL_TYPE tactic" -> fouls by a robot running it (diagnostics).
  std::map<std::string, int> stop_too_close_tactics;
  std::map<std::string, int> foul_tactics;
  /// Each failed placement of the team: "from (x, y) to (x, y), d m left" [m] (diagnostics).
  std::vector<std::string> failed_placements;
  /// The fouls of the types the issue asks to avoid (STOP and free-kick distances and speed,
  /// defense areas, unique crashes).
  int avoidable_fouls() const;
  std::string describe() const;
};

/// [m/s] a robot faster than this in HALT after the grace is moving.
inline constexpr double kHaltSpeed = 0.05;

/// Watches `team` in a match.
class RuleObserver : public sim::MatchObserver {
 public:
  RuleObserver(TeamColor team, double robot_radius) : team_(team), radius_(robot_radius) {}
  void on_tick(const sim::MatchTick& tick) override;
  const RuleReport& report() const { return report_; }

 private:
  TeamColor team_;
  double radius_;
  RuleReport report_;
  std::uint32_t last_command_ = 0;
  double command_since_ = 0.0;          // [s]
  Vec2 placement_from_ = Vec2::Zero();  // [m] the ball when our placement was commanded
  bool placement_off_carpet_ = false;    // ... beyond the walls
  Vec2 placement_to_ = Vec2::Zero();    // [m] its designated position
  bool started_ = false;
};

/// A division's match configuration with realistic vision, the teams placing the ball, and
/// `duration` [s] of simulated time.
sim::MatchConfig ai_match_config(Division division, double duration, std::uint64_t seed);

}  // namespace susano::ai::testing
