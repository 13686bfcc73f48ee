// The seed's Move play (TDP Table 3): move to a position and turn to a heading, under the
// context's constraints.
#pragma once

#include "ai/plays/play_command.h"
#include "ai/plays/play_context.h"

namespace susano::ai {

/// Go to `target` [m] facing `orientation` [rad] and stop there (or pass it at
/// `arrival_velocity` [m/s]).
PlayCommand move_play(const PlayContext& context, const Vec2& target, double orientation,
                      const Vec2& arrival_velocity = Vec2::Zero());

/// Go to `target` [m] facing the ball.
PlayCommand move_facing_ball(const PlayContext& context, const Vec2& target);

}  // namespace susano::ai
