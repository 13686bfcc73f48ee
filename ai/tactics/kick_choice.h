// What the robot at the ball does with it: the seed's MovePosShoot (a shot at the middle of the
// widest open part of the goal) or SendPass (a pass to the free team mate the pass rating likes
// best), decided from the shot's and the passes' ratings (ai/evaluation).
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "ai/evaluation/pass.h"
#include "ai/plays/kick_play.h"
#include "ai/strategies/strategy_context.h"

namespace susano::ai {

/// A decision for the kick.
struct KickChoice {
  KickGoal goal;
  std::string_view tactic = "MovePosShoot";  // or "SendPass", "DrawBall"
  bool pass = false;
  std::uint32_t receiver = 0;  // valid for a pass
  double rating = 0.0;         // of the chosen shot or pass
};

/// An opponent within contest_distance of the ball: the kick is a poke (DrawBall), whatever the
/// passes (the strategy need not search them).
bool ball_contested(const StrategyContext& context);

/// With an opponent at the ball (contest_distance), a poke on from where the kicker stands
/// (DrawBall). Else a shot when it rates at least min_shot_rating and no pass rates pass_over_shot
/// times more; else the best pass of `passes` (best first) rated at least min_pass_rating; else the
/// shot anyway (at the goal's centre when nothing is open).
KickChoice choose_kick(const StrategyContext& context, const TrackedRobot& kicker,
                       std::span<const PassRating> passes);

}  // namespace susano::ai
