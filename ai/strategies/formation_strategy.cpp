#include "ai/strategies/formation_strategy.h"

#include "ai/tactics/goalie.h"

namespace susano::ai {

void FormationStrategy::plan(StrategyContext& context, TeamPlan& plan) {
  const WorldState& world = context.world;
  for (const TrackedRobot& r : world.ours) {
    if (context.is_keeper(r)) {
      const GoalieDecision g = goalie(context, r, false);
      plan.add(r.id, g.tactic, g.command, PlanOrder::kKeeper);
    }
  }
  Vec2 anchor = world.ball.position;
  if (anchor_ == FormationAnchor::kPlacementPosition && world.designated_position) {
    anchor = *world.designated_position;
  }
  FormationShape shape;
  shape.walls = walls_;
  shape.defenders = context.params.strategies.defenders_defending;
  table_.clear();
  add_formation_roles(table_, context, anchor, field_robot_count(context), shape, 0);
  table_.solve(context);
  plan_formation(context, table_, plan);
}

}  // namespace susano::ai
