#include "ai/plays/move_play.h"

namespace susano::ai {

PlayCommand move_play(const PlayContext& context, const Vec2& target, double orientation,
                      const Vec2& arrival_velocity) {
  PlayCommand command;
  command.play = "Move";
  command.motion = PlayMotion::kMove;
  command.move.target = target;
  command.move.orientation = orientation;
  command.move.arrival_velocity = arrival_velocity;
  command.move.constraints = context.constraints;
  return command;
}

PlayCommand move_facing_ball(const PlayContext& context, const Vec2& target) {
  const Vec2 to_ball = context.world.ball.position - target;
  // At the ball itself any heading faces it: keep the robot's.
  const double orientation =
      to_ball.squaredNorm() > 0.0 ? angle_of(to_ball) : context.robot.orientation;
  return move_play(context, target, orientation);
}

}  // namespace susano::ai
