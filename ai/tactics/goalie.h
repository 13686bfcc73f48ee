// The Goalie tactic for the referee's goalkeeper: between the ball and our goal on the bisector
// of the shot cone, to the predicted crossing point when a shot comes, and clearing a ball that
// lies slow in our defense area (a chip away from our goal) when the rules let it play the ball.
#pragma once

#include <span>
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

/// A clearance the keeper can line up for.
struct ClearAim {
  Vec2 aim = Vec2::Zero();     // [m] where the chip first lands (inside the field)
  Vec2 behind = Vec2::Zero();  // [m] where the keeper's centre lines up behind the ball
  bool free = false;           // behind is clear of our goal, the walls and the opponents
};

/// The clearance from `ball` [m] nearest in direction to clear_target whose lining-up point
/// (`behind_distance` [m] behind the ball) the keeper can reach: clear of our goal and the
/// walls and at least `opponent_clearance` [m] from every opponent in `opponents`; never
/// towards our goal line. `held`: a direction [unit] kept while it stays free (hysteresis).
ClearAim clear_aim(const FieldGeometry& field, const Vec2& ball,
                   std::span<const TrackedRobot> opponents, double behind_distance,
                   double opponent_clearance, const Vec2* held = nullptr);

}  // namespace susano::ai
