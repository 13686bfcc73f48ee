// The kicker of our set pieces (kickoff, free kick, penalty): the robot that gets to its spot
// behind the ball first, chosen with the role assigner's hysteresis; it waits there facing the
// aim while the referee prepares, and kicks once the ball is ours to play.
#pragma once

#include <optional>

#include "ai/strategies/role_table.h"
#include "ai/strategies/strategy_context.h"
#include "ai/strategies/team_plan.h"

namespace susano::ai {

/// [m] from the ball's centre to the kicker's centre while it waits: the rules' 0.05 m of the
/// ball in play plus the robot's radius and a ball radius, with room (Susano's choice).
inline constexpr double kKickerWaitDistance = 0.3;

/// The spot behind `ball` [m] from which the kicker faces `aim` [m].
Vec2 kicker_spot(const Vec2& ball, const Vec2& aim);

/// Once our set piece's kick has started (kickoff, free kick or penalty), no robot but its
/// kicker gets role `role` of `table` (before solving): two robots close to the ball would
/// otherwise swap it, and the one leaving pushes the ball on its way (a first touch), so that
/// the other's kick is a double touch (rules 8.2).
void keep_kicker(const StrategyContext& context, RoleTable& table, int role);

/// Plans the kicker on role `role` of `table` (solved): waits on its spot when `wait`, else kicks
/// (the shot, or a pass the sampler finds when `passes` is true), free of the rules' half-line
/// and behind-the-ball limits. Records it as the set piece's kicker; returns its id.
std::optional<std::uint32_t> plan_kicker(StrategyContext& context, const RoleTable& table, int role,
                                         bool wait, bool passes, TeamPlan& plan);

}  // namespace susano::ai
