#include "ai/strategies/formation_strategy.h"

#include "ai/tactics/goalie.h"

namespace susano::ai {

namespace {
/// [m] kept from their placement's corridor beyond the rules' 0.5 m (and the navigation's
/// margin): the ball moves up to about 1 m/s while it is placed, 0.15 m in the 0.1 s a robot
/// needs to react and brake.
constexpr double kPlacementCorridorMargin = 0.15;
}  // namespace

void FormationStrategy::plan(StrategyContext& context, TeamPlan& plan) {
  const WorldState& world = context.world;
  const bool their_placement = anchor_ == FormationAnchor::kPlacementPosition &&
                               world.designated_position &&
                               world.situation == GameSituation::kTheirPlacement;
  const double corridor_distance =
      context.params.rules.placement_corridor_distance + kPlacementCorridorMargin;
  for (const TrackedRobot& r : world.ours) {
    if (context.is_keeper(r)) {
      GoalieDecision g = goalie(context, r, false);
      if (their_placement) {
        // The keeper too: a ball behind our goal line placed along it has the corridor between
        // a keeper that went there for it and the field (chaser seed 5: booked after 2 s).
        const double clearance = corridor_distance + context.params.robot.radius +
                                 context.params.navigation.obstacles.rule_margin;
        g.command.move.target =
            outside_corridor(context, Segment{world.ball.position, *world.designated_position},
                             clearance, g.command.move.target, r.position, true);
      }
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
  if (anchor_ == FormationAnchor::kPlacementPosition && world.designated_position) {
    // Their placement moves the ball, and the corridor from it to the target sweeps over robots
    // that stood just outside it; a robot more than 2 s inside is booked (rules 8.4.3). Keeping
    // farther off gives the robots the time to get out of its way at the set pieces' speed.
    plan_formation(context, table_, plan,
                   KeepOffSegment{Segment{world.ball.position, *world.designated_position},
                                  context.params.rules.placement_corridor_distance +
                                      kPlacementCorridorMargin});
    return;
  }
  plan_formation(context, table_, plan);
}

}  // namespace susano::ai
