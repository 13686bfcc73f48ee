// What the benchmark keeps of one match: the score and the play statistics of both teams, seen
// from the AI under test ("ai") and its opponent, plus the ball's positions as a heat map.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "scenarios/bench/bench_settings.h"

namespace susano::scenarios {

/// One team's numbers in one match (or summed over matches).
struct TeamTally {
  int goals = 0;
  int passes_attempted = 0;  // kicks that are not shots
  int passes_completed = 0;  // of those, received by a team mate
  int interceptions = 0;     // the other team's kicks whose next touch was ours
  int shots = 0;
  int shots_on_target = 0;
  int yellow_cards = 0;
  int red_cards = 0;
  /// [s] of ball-in-play time with this team the last to touch the ball.
  double possession_touch = 0.0;
  /// Ball-in-play ticks in which the possession finder (TDP eq. (1)-(8)), run on the ground
  /// truth from the AI's side, said this team owns the ball.
  std::int64_t possession_finder_ticks = 0;
  /// Fouls this team committed (game events that count towards the foul counter, and
  /// unsporting behaviour), by game event type name, e.g. "BOT_CRASH_UNIQUE".
  std::map<std::string, int> fouls;
};

/// Ball positions counted on a grid over the field in the AI's frame: its own goal at -x, cells
/// row-major from (-x, -y). Only ticks with the ball in play count.
struct HeatMap {
  static constexpr int kColumns = 36;  // along the field's length
  static constexpr int kRows = 24;     // along its width
  std::vector<std::int64_t> counts = std::vector<std::int64_t>(kColumns * kRows, 0);

  void add(const HeatMap& other);
  bool operator==(const HeatMap&) const = default;
};

/// One match of a benchmark.
struct MatchRecord {
  BenchJob job;
  std::string opponent;  // controller name
  TeamTally ai;
  TeamTally opponent_team;
  std::int64_t ball_in_play_ticks = 0;
  std::int64_t ambiguous_ticks = 0;  // ball in play, the finder said ambiguous
  double sim_seconds = 0.0;          // [s] simulated
  std::uint64_t trace_hash = 0;      // hash of the ground truth at every tick
  HeatMap heat_map;
  /// Timing, for the report only (never part of the results): [s] of wall time.
  double wall_seconds = 0.0;

  int goal_difference() const { return ai.goals - opponent_team.goals; }
};

}  // namespace susano::scenarios
