// The Goalie tactic for the referee's goalkeeper: between the ball and our goal on the bisector
// of the shot cone, to the predicted crossing point when a shot comes, and clearing a ball that
// lies slow in our defense area (a chip away from our goal) when the rules let it play the ball.
#pragma once

#include <string_view>

#include "ai/plays/play_command.h"
#include "ai/strategies/strategy_context.h"

namespace susano::ai {

/// What the keeper does this tick.
struct GoalieDecision {
  PlayCommand command;
  std::string_view tactic = "Goalie";
  bool blocking = false;  // moving to the crossing point of a shot on goal
  bool clearing = false;  // kicking the ball out of our defense area
};

/// The keeper's tactic for one tick. `may_clear`: the ball is in play for us (RUNNING, our free
/// kick); otherwise the keeper never touches the ball.
GoalieDecision goalie(StrategyContext& context, const TrackedRobot& keeper, bool may_clear);

/// [m] where the keeper clears the ball to: the side of the field the ball is on, near the
/// centre line, away from our goal.
Vec2 clear_target(const FieldGeometry& field, const Vec2& ball);

}  // namespace susano::ai
