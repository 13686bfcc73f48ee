// TEMPORARY test doubles of the plays (ai/plays/*.h) until the plays branch is merged: the
// simplest behaviour that lets strategies be tested. Removed with the merge.
#include <cmath>

#include "ai/plays/dribble_play.h"
#include "ai/plays/kick_play.h"
#include "ai/plays/move_play.h"
#include "ai/plays/trap_play.h"

namespace susano::ai {

PlayCommand move_play(const PlayContext& context, const Vec2& target, double orientation,
                      const Vec2& arrival_velocity) {
  PlayCommand c;
  c.play = "Move";
  c.move.target = target;
  c.move.orientation = orientation;
  c.move.arrival_velocity = arrival_velocity;
  c.move.constraints = context.constraints;
  return c;
}

PlayCommand move_facing_ball(const PlayContext& context, const Vec2& target) {
  return move_play(context, target, angle_of(context.world.ball.position - target));
}

PlayCommand KickPlay::update(const PlayContext& context, const KickGoal& goal) {
  const Vec2 ball = context.world.ball.position;
  const Vec2 dir = (goal.aim - ball).normalized();
  MotionConstraints c = context.constraints;
  c.ball_distance.reset();
  const Vec2 behind = ball - 0.2 * dir;
  PlayCommand p;
  p.play = goal.shot ? "Shoot_kick" : "Pass_kick";
  if (phase_ == 0) {
    c.avoid_ball = true;
    p.move = MoveRequest{behind, angle_of(dir), Vec2::Zero(), c};
    if ((context.robot.position - behind).norm() < 0.03) phase_ = 1;
  } else {
    c.avoid_ball = false;
    p.move = MoveRequest{ball + 0.05 * dir, angle_of(dir), Vec2::Zero(), c};
    p.kick_speed = goal.shot ? params_.shot_speed : 3.0;
    if (context.world.ball.velocity.norm() > 1.0) status_ = PlayStatus::kDone;
  }
  return p;
}

void KickPlay::reset() {
  status_ = PlayStatus::kRunning;
  phase_ = 0;
}

PlayCommand TrapPlay::update(const PlayContext& context, std::optional<Vec2> receive_point) {
  PlayCommand p;
  p.play = "Trap";
  const Vec2 target = receive_point.value_or(context.world.ball.position);
  p.move = MoveRequest{target, angle_of(context.world.ball.position - context.robot.position),
                       Vec2::Zero(), context.constraints};
  p.dribbler_speed = params_.dribbler_speed;
  return p;
}

void TrapPlay::reset() {
  status_ = PlayStatus::kRunning;
}

PlayCommand DribblePlay::update(const PlayContext& context, const Vec2& point, double orientation) {
  PlayCommand p;
  p.play = "Dribble";
  const Vec2 ball = context.world.ball.position;
  if ((ball - point).norm() < params_.placed_tolerance) {
    status_ = PlayStatus::kDone;
    p.move = MoveRequest{context.robot.position, orientation, Vec2::Zero(), context.constraints};
    return p;
  }
  const Vec2 dir = (point - ball).normalized();
  p.move = MoveRequest{ball + 0.09 * dir, angle_of(dir), Vec2::Zero(), context.constraints};
  p.dribbler_speed = params_.dribbler_speed;
  return p;
}

void DribblePlay::reset() {
  status_ = PlayStatus::kRunning;
  phase_ = 0;
}

double kick_speed_for_arrival(const BallModel&, double, double arrival_speed, double max_speed) {
  return std::min(arrival_speed + 1.0, max_speed);
}

}  // namespace susano::ai
