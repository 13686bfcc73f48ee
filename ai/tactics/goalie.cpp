#include "ai/tactics/goalie.h"

#include "ai/evaluation/goalie_position.h"
#include "ai/plays/move_play.h"

namespace susano::ai {

namespace {

/// Fraction of the half width at which a clearance lands, on the ball's side (Susano's choice:
/// wide, away from the middle where the opponents' attack runs).
constexpr double kClearWidthFraction = 0.6;
/// [m/s] a clearance arrives this fast where it first comes down (a chip; Susano's choice).
constexpr double kClearArrivalSpeed = 2.0;

}  // namespace

Vec2 clear_target(const FieldGeometry& field, const Vec2& ball) {
  const double side = ball.y() >= 0.0 ? 1.0 : -1.0;
  return {0.0, side * kClearWidthFraction * field.half_width()};
}

GoalieDecision goalie(StrategyContext& context, const TrackedRobot& keeper, bool may_clear) {
  const WorldState& world = context.world;
  const GoalieParams& gp = context.params.goalie;
  MotionConstraints constraints = context.rules_for(keeper);
  const bool banned = context.memory.banned(keeper.id);
  if (banned) {
    // It cleared our free kick: no second touch before another robot's (rules 8.2).
    constraints.ball_distance = context.params.strategies.attack.banned_ball_distance;
    may_clear = false;
  }
  const PlayContext pc = context.play_context(keeper, constraints);
  GoalieDecision d;

  if (!world.ball.visible) {
    RobotSkills& s = context.skills.begin(keeper.id, "Goalie");
    (void)s;
    const Vec2 home = goalie_position(world.field, world.opponent_goal(), gp).position;
    d.command = move_play(pc, home, 0.0);
    return d;
  }
  const Vec2& ball = world.ball.position;
  if (auto crossing = shot_on_goal(context.ball, world.field, gp)) {
    context.skills.begin(keeper.id, "Goalie");
    const Vec2 block = shot_block_point(context.ball, *crossing, keeper.position, world.field, gp);
    d.command = move_facing_ball(pc, block);
    d.blocking = true;
    return d;
  }
  if (may_clear && ball_to_clear(world.field, world.ball, gp).clear) {
    RobotSkills& s = context.skills.begin(keeper.id, "GoalieClear");
    KickGoal goal;
    goal.aim = clear_target(world.field, ball);
    goal.arrival_speed = kClearArrivalSpeed;
    goal.chip = true;
    d.command = s.kick.update(pc, goal);
    d.tactic = "GoalieClear";
    d.clearing = true;
    return d;
  }
  context.skills.begin(keeper.id, "Goalie");
  const GoaliePosition gpos = goalie_position(world.field, ball, gp);
  d.command = move_facing_ball(pc, gpos.position);
  return d;
}

}  // namespace susano::ai
