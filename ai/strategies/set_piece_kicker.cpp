#include "ai/strategies/set_piece_kicker.h"

#include "ai/plays/move_play.h"
#include "ai/tactics/ball_tactics.h"

namespace susano::ai {

Vec2 kicker_spot(const Vec2& ball, const Vec2& aim) {
  const Vec2 d = aim - ball;
  const double n = d.norm();
  const Vec2 dir = n > 1e-6 ? Vec2(d / n) : Vec2(1.0, 0.0);
  return ball - kKickerWaitDistance * dir;
}

void keep_kicker(const StrategyContext& context, RoleTable& table, int role) {
  const GameSituation s = context.world.situation;
  const bool kicking = s == GameSituation::kOurKickoff || s == GameSituation::kOurFreeKick ||
                       s == GameSituation::kOurPenalty;
  const std::optional<std::uint32_t> kicker = context.memory.kicker();
  if (!kicking || !kicker || context.ours(*kicker) == nullptr) return;
  const auto& ours = context.world.ours;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    if (ours[i].id != *kicker) table.exclude(role, static_cast<int>(i));
  }
}

std::optional<std::uint32_t> plan_kicker(StrategyContext& context, const RoleTable& table, int role,
                                         bool wait, bool passes, TeamPlan& plan) {
  const int index = table.robot_of(role);
  if (index < 0) return std::nullopt;
  const TrackedRobot& robot = context.world.ours[static_cast<std::size_t>(index)];
  MotionConstraints c = context.rules_for(robot);
  // The kicker is the one robot the half line and the penalty's line do not hold back.
  c.max_x.reset();
  c.min_x.reset();
  context.memory.set_kicker(robot.id);
  if (wait) {
    c.avoid_ball = true;
    const PlayContext pc = context.play_context(robot, c);
    const Vec2 aim = context.world.opponent_goal();
    context.skills.begin(robot.id, "MovePos");
    plan.add(robot.id, "MovePos",
             move_play(pc, kicker_spot(context.world.ball.position, aim),
                       angle_of(aim - context.world.ball.position)),
             PlanOrder::kBall);
    return robot.id;
  }
  std::span<const PassRating> options;
  if (passes) options = context.passes.update(context.world, context.ball_model, robot.id);
  const BallTacticResult r = kick_ball(context, robot, c, options);
  plan.add(robot.id, r.tactic, r.command, PlanOrder::kBall);
  if (r.choice && r.choice->pass) {
    plan.pass_line = {{context.world.ball.position, r.choice->goal.aim}};
    if (r.kicked) {
      context.memory.start_pass(r.choice->receiver, r.choice->goal.aim, context.world.time);
    } else if (const TrackedRobot* receiver = context.ours(r.choice->receiver);
               receiver != nullptr && !context.is_keeper(*receiver) &&
               plan.find(receiver->id) == nullptr) {
      const BallTacticResult rr = receive_ball(context, *receiver, r.choice->goal.aim);
      plan.add(receiver->id, rr.tactic, rr.command);
    }
  }
  return robot.id;
}

}  // namespace susano::ai
