// Feeds the play analysis from a running match: a match tick as a PlayInput, and an observer
// that keeps a PlayAnalyzer up to date (for the benchmark's statistics).
#pragma once

#include <vector>

#include "scenarios/analysis/play_analyzer.h"
#include "sim/match.h"

namespace susano::scenarios {

/// The referee's command lets the ball be played (NORMAL_START, FORCE_START, a free kick).
bool ball_may_be_played(Referee_Command command);

/// Turns match ticks into PlayInputs, reusing its buffers.
class MatchPlayInput {
 public:
  /// The input for `tick`; valid until the next call.
  const PlayInput& read(const sim::MatchTick& tick);

 private:
  std::vector<BallContact> contacts_;
  PlayInput input_;
};

/// A match observer that runs the play analysis on every tick.
class PlayAnalysisObserver : public sim::MatchObserver {
 public:
  PlayAnalysisObserver(const FieldGeometry& field, PlayAnalysisParams params = {})
      : analyzer_(field, params) {}

  void on_tick(const sim::MatchTick& tick) override { analyzer_.update(input_.read(tick)); }
  const PlayAnalyzer& analyzer() const { return analyzer_; }

 private:
  MatchPlayInput input_;
  PlayAnalyzer analyzer_;
};

}  // namespace susano::scenarios
