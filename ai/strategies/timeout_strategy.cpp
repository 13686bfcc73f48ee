#include "ai/strategies/timeout_strategy.h"

#include <numbers>

#include "ai/plays/move_play.h"
#include "ai/strategies/formation.h"

namespace susano::ai {

void TimeoutStrategy::plan(StrategyContext& context, TeamPlan& plan) {
  const WorldState& world = context.world;
  const FormationParams& fp = context.params.strategies.formation;
  // The line starts next to the centre line and runs towards our goal along our touch line.
  const double y = -(world.field.half_width() - fp.parking_margin);
  table_.clear();
  const int n = static_cast<int>(world.ours.size());
  for (int i = 0; i < n; ++i) {
    const Vec2 spot(-fp.line_spacing - i * fp.line_spacing, y);
    table_.add(kLineRoleKey + static_cast<std::uint32_t>(i), 0,
               inside_field(world.field, spot, fp.field_margin));
  }
  // The keeper parks too: the assigner would keep it apart, so it takes the first spot itself.
  table_.solve(context);
  for (std::size_t i = 0; i < world.ours.size(); ++i) {
    const TrackedRobot& r = world.ours[i];
    const PlayContext pc = context.play_context(r, context.rules_for(r));
    const int role = table_.role_of(static_cast<int>(i));
    const Vec2 target = role >= 0 ? table_.target(role) : table_.target(table_.count() - 1);
    context.skills.begin(r.id, "MovePos");
    plan.add(r.id, "MovePos", move_play(pc, target, 0.5 * std::numbers::pi),
             context.is_keeper(r) ? PlanOrder::kKeeper : PlanOrder::kSupport);
  }
}

}  // namespace susano::ai
