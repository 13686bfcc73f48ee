#include "ai/strategies/kickoff_ours_strategy.h"

#include "ai/strategies/formation.h"
#include "ai/strategies/set_piece_kicker.h"
#include "ai/tactics/goalie.h"

namespace susano::ai {

void KickoffOursStrategy::plan(StrategyContext& context, TeamPlan& plan) {
  const WorldState& world = context.world;
  for (const TrackedRobot& r : world.ours) {
    if (context.is_keeper(r)) {
      const GoalieDecision g = goalie(context, r, false);
      plan.add(r.id, g.tactic, g.command, PlanOrder::kKeeper);
    }
  }
  const Vec2 ball = world.ball.position;
  table_.clear();
  const int kicker = table_.add(kBallRoleKey, 0, kicker_spot(ball, world.opponent_goal()));
  FormationShape shape;
  shape.defenders = context.params.strategies.defenders_defending;
  add_formation_roles(table_, context, ball, field_robot_count(context) - 1, shape, 1);
  keep_kicker(context, table_, kicker);
  table_.solve(context);
  const bool wait = world.situation != GameSituation::kOurKickoff;
  plan_kicker(context, table_, kicker, wait, true, plan);
  plan_formation(context, table_, plan);
}

}  // namespace susano::ai
