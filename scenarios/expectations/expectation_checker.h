// A match observer that judges a scenario's expectations every tick: it runs the play analysis,
// builds each tick's view and updates every expectation, and judges the open ones at the last
// tick of the run.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "scenarios/analysis/match_play_input.h"
#include "scenarios/expectations/expectation.h"
#include "scenarios/file/scenario_file.h"
#include "sim/match.h"

namespace susano::scenarios {

class ExpectationChecker : public sim::MatchObserver {
 public:
  /// For a checked scenario played with `config` (which must outlive the checker).
  ExpectationChecker(const Scenario& scenario, const sim::MatchConfig& config);

  void on_tick(const sim::MatchTick& tick) override;

  /// Every expectation has its verdict: the run may stop.
  bool all_decided() const;
  /// Failures so far, in the order of the file.
  std::vector<ExpectationFailure> failures() const;
  const PlayAnalyzer& play() const { return analyzer_; }

 private:
  void remember(const PlayEvent& event);

  const sim::MatchConfig& config_;
  std::vector<Expectation> expectations_;
  MatchPlayInput input_;
  PlayAnalyzer analyzer_;
  double command_since_ = 0.0;      // [s]
  std::deque<std::string> recent_;  // the last kicks, formatted
  std::string recent_text_;
  bool finished_ = false;
};

}  // namespace susano::scenarios
