// A benchmark's result: its settings, every match in job order, the summed heat maps, and the
// statistics per opponent derived from them; merging shards of one run into the whole run.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenarios/bench/bench_settings.h"
#include "scenarios/bench/match_record.h"
#include "scenarios/bench/significance.h"

namespace susano::scenarios {

/// Bad benchmark input (a result file, shards that do not belong together); the message names
/// the file and what is wrong.
class BenchInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How long it took: the only part of a result that may differ between runs of one benchmark.
struct BenchTimings {
  int jobs = 1;               // worker threads (summed over merged shards)
  double wall_seconds = 0.0;  // [s] (summed over merged shards)
};

struct BenchResult {
  BenchSettings settings;
  std::optional<Shard> shard;        // set when this is one shard of a run
  std::vector<MatchRecord> matches;  // ordered by job number
  std::vector<HeatMap> heat_maps;    // per opponent, summed over its matches
  BenchTimings timings;
};

/// Per-opponent statistics of a result ("ai" is the team under test).
struct OpponentStatistics {
  std::string name;
  int matches = 0;
  int wins = 0;
  int draws = 0;
  int losses = 0;
  double win_rate = 0.0;  // wins / matches
  Interval win_rate_ci;   // 95% Wilson interval
  TeamTally ai;           // summed over the matches
  TeamTally opponent;
  double goals_for_mean = 0.0;        // per match
  double goals_against_mean = 0.0;    // per match
  double goal_difference_mean = 0.0;  // per match
  std::int64_t ball_in_play_ticks = 0;
  std::int64_t ambiguous_ticks = 0;
  /// Share of the possession time by last touch that was the AI's, in [0, 1] (0.5 without any).
  double possession_touch_share = 0.5;
  /// Shares of the ball-in-play ticks the possession finder gave the AI, the opponent, neither.
  double possession_finder_ai = 0.0;
  double possession_finder_opponent = 0.0;
  double possession_finder_ambiguous = 0.0;
  /// Timing, for the report only: mean over the matches of simulated / wall time.
  double mean_realtime_factor = 0.0;
};

/// The result of a match: +1 a win of the AI, 0 a draw, -1 a loss.
int match_outcome(const MatchRecord& record);

/// The statistics of every opponent, in the settings' order.
std::vector<OpponentStatistics> opponent_statistics(const BenchResult& result);

/// A result from records of some of the run's jobs: sorted, heat maps summed per opponent.
BenchResult make_bench_result(const BenchSettings& settings, std::optional<Shard> shard,
                              std::vector<MatchRecord> records, BenchTimings timings);

/// Merges results (named by `sources`, e.g. file names) into one: they must have the same
/// settings, and together cover every job of the run exactly once (the shards 1..N of one N,
/// or a whole run on its own). Throws BenchInputError naming the file and what differs or is
/// missing.
BenchResult merge_bench_results(const std::vector<BenchResult>& results,
                                const std::vector<std::string>& sources);

}  // namespace susano::scenarios
