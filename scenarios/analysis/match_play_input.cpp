#include "scenarios/analysis/match_play_input.h"

namespace susano::scenarios {

bool ball_may_be_played(Referee_Command command) {
  switch (command) {
    case Referee_Command_NORMAL_START:
    case Referee_Command_FORCE_START:
    case Referee_Command_DIRECT_FREE_YELLOW:
    case Referee_Command_DIRECT_FREE_BLUE:
      return true;
    default:
      return false;
  }
}

const PlayInput& MatchPlayInput::read(const sim::MatchTick& tick) {
  contacts_.clear();
  for (const sim::SimEvent& event : tick.sim_events) {
    // Only the ball's contacts: not collisions between robots, nor commands the radio lost.
    if (event.type != sim::SimEventType::kTouch && event.type != sim::SimEventType::kKick) continue;
    BallContact c;
    c.kind = event.type == sim::SimEventType::kKick ? BallContact::Kind::kKick
                                                    : BallContact::Kind::kTouch;
    c.time = event.time;
    c.robot = event.robot;
    c.position = event.position;
    c.speed = event.speed;
    c.angle = event.kick_angle;
    contacts_.push_back(c);
  }
  const sim::BallState ball = tick.simulator.ball();
  input_.time = tick.time;
  input_.ball_position = ball.position;
  input_.ball_velocity = ball.velocity;
  input_.ball_height = ball.z;
  input_.contacts = contacts_;
  input_.ball_in_play = ball_may_be_played(tick.referee.command());
  input_.blue_on_positive_half = tick.referee.blue_team_on_positive_half();
  input_.referee_goal.reset();
  for (const GameEvent& event : tick.game_events) {
    if (event.type() != GameEvent::GOAL || !event.has_goal()) continue;
    if (event.goal().by_team() == ::BLUE) input_.referee_goal = TeamColor::kBlue;
    if (event.goal().by_team() == ::YELLOW) input_.referee_goal = TeamColor::kYellow;
  }
  return input_;
}

}  // namespace susano::scenarios
