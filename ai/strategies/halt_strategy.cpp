#include "ai/strategies/halt_strategy.h"

namespace susano::ai {

void HaltStrategy::plan(StrategyContext& context, TeamPlan& plan) {
  PlayCommand stop;
  stop.play = "Stop";
  stop.motion = PlayMotion::kStop;
  for (const TrackedRobot& r : context.world.ours) {
    context.skills.begin(r.id, "Halt");
    plan.add(r.id, "Halt", stop, context.is_keeper(r) ? PlanOrder::kKeeper : PlanOrder::kSupport);
  }
}

}  // namespace susano::ai
