// The tactics that play the ball, one robot each: PickBall (trap a moving ball), the kick of the
// robot at the ball (MovePosShoot or SendPass, the decision held over ticks), ReceiveBall (wait
// at the pass's point and trap it) and PlaceBall (dribble it to the referee's position).
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "ai/evaluation/pass.h"
#include "ai/plays/play_command.h"
#include "ai/strategies/strategy_context.h"
#include "ai/tactics/kick_choice.h"

namespace susano::ai {

/// One ball tactic's result for one tick.
struct BallTacticResult {
  PlayCommand command;
  std::string_view tactic;
  bool kicked = false;               // the kick play reported the ball gone this tick
  bool held = false;                 // the trap play reported the ball on the dribbler
  std::optional<KickChoice> choice;  // the kick decision it works on (kicks only)
};

/// The robot that gets the ball: traps it while it moves (PickBall), then kicks it as
/// choose_kick decides, holding the decision for decision_hold unless the aim moves by more
/// than aim_tolerance. `passes`: the sampler's passes, best first.
BallTacticResult take_ball(StrategyContext& context, const TrackedRobot& robot,
                           const MotionConstraints& constraints,
                           std::span<const PassRating> passes);

/// The kick only (set pieces: the ball is at rest): as take_ball without trapping.
BallTacticResult kick_ball(StrategyContext& context, const TrackedRobot& robot,
                           const MotionConstraints& constraints,
                           std::span<const PassRating> passes);

/// ReceiveBall: wait at `point` [m] for a pass and trap it.
BallTacticResult receive_ball(StrategyContext& context, const TrackedRobot& robot,
                              const Vec2& point);

/// PlaceBall: dribble the ball to `point` [m], then wait clear of it.
BallTacticResult place_ball(StrategyContext& context, const TrackedRobot& robot, const Vec2& point);

}  // namespace susano::ai
