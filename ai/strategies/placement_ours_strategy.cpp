#include "ai/strategies/placement_ours_strategy.h"

#include "ai/strategies/formation.h"
#include "ai/tactics/ball_tactics.h"
#include "ai/tactics/goalie.h"

namespace susano::ai {

void PlacementOursStrategy::plan(StrategyContext& context, TeamPlan& plan) {
  const WorldState& world = context.world;
  const Vec2 ball = world.ball.position;
  const Vec2 target = world.designated_position.value_or(ball);
  // A ball in or at our defense area is the keeper's to fetch: it stands there anyway, often
  // just where a field robot would have to line up.
  const bool keeper_places =
      world.ball.visible &&
      world.field.in_defense_area(-1, ball, context.params.strategies.attack.defense_area_margin);
  for (const TrackedRobot& r : world.ours) {
    if (!context.is_keeper(r)) continue;
    if (keeper_places) {
      const BallTacticResult p = place_ball(context, r, target);
      plan.add(r.id, p.tactic, p.command, PlanOrder::kKeeper);
    } else {
      const GoalieDecision g = goalie(context, r, false);
      plan.add(r.id, g.tactic, g.command, PlanOrder::kKeeper);
    }
  }
  table_.clear();
  const int placer = keeper_places ? -1 : table_.add(kBallRoleKey, 0, ball);
  FormationShape shape;
  shape.defenders = context.params.strategies.defenders_defending;
  add_formation_roles(table_, context, target, field_robot_count(context) - (placer >= 0 ? 1 : 0),
                      shape, 1);
  table_.solve(context);
  const int index = table_.robot_of(placer);
  if (index >= 0 && world.ball.visible) {
    const TrackedRobot& robot = world.ours[static_cast<std::size_t>(index)];
    const BallTacticResult r = place_ball(context, robot, target);
    plan.add(robot.id, r.tactic, r.command, PlanOrder::kBall);
  }
  // The others keep off the placement's corridor, as the opponent must (rules 8.4.3).
  plan_formation(
      context, table_, plan,
      KeepOffSegment{Segment{ball, target}, context.params.rules.placement_corridor_distance});
}

}  // namespace susano::ai
