#include "ai/strategies/penalty_theirs_strategy.h"

#include <algorithm>

#include "ai/plays/move_play.h"
#include "ai/strategies/formation.h"

namespace susano::ai {

namespace {
/// [m] the keeper's centre this far in front of our goal line: within the referee's robot radius
/// of the line (the keeper is on it) with room for control errors.
constexpr double kKeeperLineOffset = 0.04;
/// [m] kept between the keeper's side and a goal post.
constexpr double kPostClearance = 0.03;
/// [m] a line behind a ball far from the mark keeps its centres this far from the opponent's
/// defense area (the robot's radius and a margin).
constexpr double kLineAreaGap = 0.2;
}  // namespace

void PenaltyTheirsStrategy::plan(StrategyContext& context, TeamPlan& plan) {
  const WorldState& world = context.world;
  const FormationParams& fp = context.params.strategies.formation;
  const Vec2 ball = world.ball.position;
  const double post = world.field.goal_width / 2.0 - context.params.robot.radius - kPostClearance;
  for (const TrackedRobot& r : world.ours) {
    if (!context.is_keeper(r)) continue;
    // On the goal line, across from the ball.
    const Vec2 spot(-world.field.half_length() + kKeeperLineOffset,
                    std::clamp(ball.y(), -post, post));
    // The goal's mouth is no obstacle here: on the line the keeper's back reaches into it.
    MotionConstraints c = context.rules_for(r);
    c.field_bound = FieldBound::kNone;
    const PlayContext pc = context.play_context(r, c);
    context.skills.begin(r.id, "Goalie");
    plan.add(r.id, "Goalie", move_facing_ball(pc, spot), PlanOrder::kKeeper);
  }
  table_.clear();
  // A ball not yet at the mark would put the line in the opponent's defense area or behind
  // its goal line: it stays in front of the area (the rules' constraints allow it there).
  const double x = std::min(ball.x() + context.params.rules.penalty_behind_distance +
                                context.params.robot.radius + fp.penalty_extra_distance,
                            world.field.half_length() - world.field.defense_area_depth -
                                kLineAreaGap);
  const int n = field_robot_count(context);
  for (int i = 0; i < n; ++i) {
    const Vec2 spot(x, (i - 0.5 * (n - 1)) * fp.line_spacing);
    table_.add(kLineRoleKey + static_cast<std::uint32_t>(i), 0,
               inside_field(world.field, spot, fp.field_margin));
  }
  table_.solve(context);
  plan_formation(context, table_, plan);
}

}  // namespace susano::ai
