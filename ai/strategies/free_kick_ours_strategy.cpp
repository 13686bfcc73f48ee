#include "ai/strategies/free_kick_ours_strategy.h"

#include "ai/strategies/formation.h"
#include "ai/strategies/set_piece_kicker.h"
#include "ai/tactics/goalie.h"

namespace susano::ai {

void FreeKickOursStrategy::plan(StrategyContext& context, TeamPlan& plan) {
  const WorldState& world = context.world;
  const Vec2 ball = world.ball.position;
  const double margin = context.params.strategies.attack.defense_area_margin;
  // A ball in our defense area is the keeper's to clear (no field robot may touch it there).
  const bool keeper_ball = world.field.in_defense_area(-1, ball, margin);
  for (const TrackedRobot& r : world.ours) {
    if (context.is_keeper(r)) {
      const GoalieDecision g = goalie(context, r, keeper_ball);
      if (keeper_ball) context.memory.set_kicker(r.id);
      plan.add(r.id, g.tactic, g.command, PlanOrder::kKeeper);
    }
  }
  table_.clear();
  int kicker = -1;
  int others = field_robot_count(context);
  if (!keeper_ball) {
    kicker = table_.add(kBallRoleKey, 0, kicker_spot(ball, world.opponent_goal()));
    --others;
  }
  FormationShape shape;
  shape.defenders = context.params.strategies.defenders_attacking;
  shape.attacking = true;
  add_formation_roles(table_, context, ball, others, shape, 1);
  if (kicker >= 0) keep_kicker(context, table_, kicker);
  table_.solve(context);
  if (kicker >= 0) plan_kicker(context, table_, kicker, false, true, plan);
  plan_formation(context, table_, plan);
}

}  // namespace susano::ai
