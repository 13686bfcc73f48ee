// Predicates of scenario expectations: what is true of the match at one tick (a pass completed,
// the ball in a region, the STOP rules kept, the strategy in use, ...), with the values that
// decide it, for failure messages.
#pragma once

#include <memory>
#include <span>
#include <string>

#include "scenario.pb.h"
#include "scenarios/analysis/play_analyzer.h"
#include "sim/match.h"

namespace susano::scenarios {

/// Everything a predicate may read at one tick. References are valid during the call only.
struct TickView {
  const sim::MatchTick& tick;
  const PlayAnalyzer& play;           // already updated with this tick
  std::span<const PlayEvent> events;  // the play events of this tick
  const sim::MatchConfig& config;     // rules, geometry, ball model
  double command_since = 0.0;         // [s] when the referee's current command was issued
  const std::string& recent_play;     // the last kicks and how they ended, for messages
};

class Predicate {
 public:
  virtual ~Predicate() = default;
  /// Called exactly once per tick, in order (stateful predicates follow the match with it).
  virtual bool evaluate(const TickView& view) = 0;
  /// The values that decide the predicate now, in a few words ("ball at (1.20, 0.30)").
  virtual std::string explain(const TickView& view) const = 0;
};

/// The predicate a checked file describes (scenario_file.h checked it).
std::unique_ptr<Predicate> compile_predicate(const susano::scenario::Predicate& predicate);

}  // namespace susano::scenarios
