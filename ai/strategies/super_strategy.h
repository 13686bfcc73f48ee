// The seed's Super_strategy (TDP section 2.1): each tick it picks the strategy from the referee's
// situation and, in normal play, the possession estimate, and lets it decide for every robot.
#pragma once

#include <string_view>

#include "ai/strategies/formation_strategy.h"
#include "ai/strategies/free_kick_ours_strategy.h"
#include "ai/strategies/halt_strategy.h"
#include "ai/strategies/kickoff_ours_strategy.h"
#include "ai/strategies/penalty_ours_strategy.h"
#include "ai/strategies/penalty_theirs_strategy.h"
#include "ai/strategies/placement_ours_strategy.h"
#include "ai/strategies/running_strategy.h"
#include "ai/strategies/strategy.h"
#include "ai/strategies/timeout_strategy.h"
#include "common/referee_situation.h"

namespace susano::ai {

class SuperStrategy {
 public:
  SuperStrategy();

  /// The strategy for `situation` and `possession` (the referee first; RUNNING by possession).
  Strategy& select(GameSituation situation, Possession possession);
  /// One tick: select, enter it when it changed, plan. Fills `plan` (cleared first).
  void plan(StrategyContext& context, TeamPlan& plan);
  /// The strategy of the last plan, or nullptr before the first.
  const Strategy* current() const { return current_; }

 private:
  HaltStrategy halt_;
  FormationStrategy stop_;
  KickoffOursStrategy kickoff_ours_;
  FormationStrategy kickoff_theirs_;
  FreeKickOursStrategy free_kick_ours_;
  FormationStrategy free_kick_theirs_;
  PenaltyOursStrategy penalty_ours_;
  PenaltyTheirsStrategy penalty_theirs_;
  PlacementOursStrategy placement_ours_;
  FormationStrategy placement_theirs_;
  TimeoutStrategy timeout_;
  RunningStrategy running_;
  Strategy* current_ = nullptr;
};

}  // namespace susano::ai
