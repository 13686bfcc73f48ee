#include "ai/tactics/kick_choice.h"

#include "ai/evaluation/shot.h"

namespace susano::ai {

bool ball_contested(const StrategyContext& context) {
  const Vec2& ball = context.world.ball.position;
  for (const TrackedRobot& o : context.world.theirs) {
    if ((o.position - ball).norm() <= context.params.strategies.attack.contest_distance) {
      return true;
    }
  }
  return false;
}

KickChoice choose_kick(const StrategyContext& context, const TrackedRobot& kicker,
                       std::span<const PassRating> passes) {
  const WorldState& world = context.world;
  const AttackParams& ap = context.params.strategies.attack;
  KickChoice c;
  // An opponent at the ball: no time to walk round it for a shot or a pass; poke the ball on
  // from where the kicker stands, away from our goal (the seed's DrawBall).
  const Vec2& ball = world.ball.position;
  if (ball_contested(context)) {
    Vec2 dir = ball - kicker.position;
    if (dir.norm() < 1e-6) dir = Vec2(1.0, 0.0);
    dir.normalize();
    if (dir.x() < 0.0) dir = Vec2(0.0, dir.y() >= 0.0 ? 1.0 : -1.0);  // never towards our goal
    c.tactic = "DrawBall";
    c.goal.aim = ball + ap.poke_distance * dir;
    c.goal.arrival_speed = ap.poke_arrival_speed;
    return c;
  }
  const Shot shot =
      evaluate_shot(world, context.ball_model, world.ball.position, kicker.id, context.params.shot);
  const PassRating* best = nullptr;
  for (const PassRating& p : passes) {
    if (p.receiver && *p.receiver != kicker.id && p.rating >= ap.min_pass_rating) {
      best = &p;
      break;
    }
  }
  const bool shot_good = shot.open && shot.rating >= ap.min_shot_rating;
  const bool pass_better = best != nullptr && best->rating > ap.pass_over_shot * shot.rating;
  if (best != nullptr && (!shot_good || pass_better)) {
    c.tactic = "SendPass";
    c.pass = true;
    c.receiver = *best->receiver;
    c.rating = best->rating;
    c.goal.aim = best->to;
    c.goal.arrival_speed = best->arrival_speed;
    c.goal.chip = best->kind == PassKind::kChip;
    if (c.goal.chip)
      c.goal.chip_distance = best->distance * context.params.pass.pass.chip_touchdown_fraction;
    return c;
  }
  c.goal.shot = true;
  c.goal.aim = shot.open ? shot.target : world.opponent_goal();
  c.rating = shot.rating;
  return c;
}

}  // namespace susano::ai
