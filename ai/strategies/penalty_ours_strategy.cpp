#include "ai/strategies/penalty_ours_strategy.h"

#include "ai/strategies/formation.h"
#include "ai/strategies/set_piece_kicker.h"
#include "ai/tactics/goalie.h"

namespace susano::ai {

void PenaltyOursStrategy::plan(StrategyContext& context, TeamPlan& plan) {
  const WorldState& world = context.world;
  const FormationParams& fp = context.params.strategies.formation;
  const Vec2 ball = world.ball.position;
  for (const TrackedRobot& r : world.ours) {
    if (context.is_keeper(r)) {
      const GoalieDecision g = goalie(context, r, false);
      plan.add(r.id, g.tactic, g.command, PlanOrder::kKeeper);
    }
  }
  table_.clear();
  const int kicker = table_.add(kBallRoleKey, 0, kicker_spot(ball, world.opponent_goal()));
  // The others in a line across the field, more than 1 m behind the ball.
  const double x = ball.x() - context.params.rules.penalty_behind_distance -
                   context.params.robot.radius - fp.penalty_extra_distance;
  const int n = field_robot_count(context) - 1;
  for (int i = 0; i < n; ++i) {
    const Vec2 spot(x, (i - 0.5 * (n - 1)) * fp.line_spacing);
    table_.add(kLineRoleKey + static_cast<std::uint32_t>(i), 1,
               inside_field(world.field, spot, fp.field_margin));
  }
  keep_kicker(context, table_, kicker);
  table_.solve(context);
  plan_kicker(context, table_, kicker, world.situation != GameSituation::kOurPenalty, false, plan);
  plan_formation(context, table_, plan);
}

}  // namespace susano::ai
