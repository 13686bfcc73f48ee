// A match observer that collects what the benchmark reports of a match, from the AI's side:
// passes, interceptions, shots and goals (the play analysis), possession by last touch and by
// the possession finder on the ground truth, fouls and cards from the referee, and a heat map
// of ball positions. Allocation-free per tick once its buffers have grown.
#pragma once

#include "ai/possession.h"
#include "ai/world_state.h"
#include "scenarios/analysis/match_play_input.h"
#include "scenarios/bench/match_record.h"
#include "sim/match.h"

namespace susano::scenarios {

class BenchObserver : public sim::MatchObserver {
 public:
  BenchObserver(const FieldGeometry& field, TeamColor ai_color);

  void on_tick(const sim::MatchTick& tick) override;

  /// Fills the record's statistics (not its job, score source or timings) from what was seen.
  void fill(MatchRecord& record) const;

 private:
  void update_possession_finder(const sim::MatchTick& tick, bool ai_on_positive_half);
  void count_fouls(const sim::MatchTick& tick);

  TeamColor ai_color_;
  FieldGeometry field_;
  MatchPlayInput input_;
  PlayAnalyzer analyzer_;
  ai::PossessionFinder finder_;
  ai::WorldState world_;
  TeamTally ai_;
  TeamTally opponent_;
  std::int64_t ball_in_play_ticks_ = 0;
  std::int64_t ambiguous_ticks_ = 0;
  HeatMap heat_map_;
};

}  // namespace susano::scenarios
