// One strategy of the seed's top level (TDP section 2.1): it combines several robots' actions,
// giving each robot of ours a tactic and that tactic's play command for this tick.
#pragma once

#include <string_view>

#include "ai/strategies/strategy_context.h"
#include "ai/strategies/team_plan.h"

namespace susano::ai {

class Strategy {
 public:
  virtual ~Strategy() = default;
  /// The strategy's name for annotations ("Stop", "KickoffOurs", ...; static storage).
  virtual std::string_view name() const = 0;
  /// Called on the first tick the strategy runs after another one did.
  virtual void enter(StrategyContext& context) { (void)context; }
  /// This tick's decision for every robot of ours on the field; appends to `plan`.
  virtual void plan(StrategyContext& context, TeamPlan& plan) = 0;
};

}  // namespace susano::ai
