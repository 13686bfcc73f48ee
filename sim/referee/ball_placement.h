// Where the ball goes for a restart (rules 5.2, 5.3.3, 6.1, 6.2) and whether it must be placed:
// pure functions over the field, following ssl-game-controller's placement positions.
#pragma once

#include <optional>

#include "common/field_geometry.h"
#include "common/geometry.h"
#include "common/ids.h"
#include "sim/body_state.h"
#include "sim/referee/referee_config.h"
#include "ssl_gc_game_event.pb.h"

namespace susano::sim {

/// The closest valid free kick position to `p` (rules 5.3.3): at least free_kick_line_offset
/// inside the field lines and free_kick_defense_area_offset away from both defense areas
/// (measured per axis, as the game controller does).
Vec2 valid_free_kick_position(const Vec2& p, const FieldGeometry& g, const RuleParams& r);

/// Throw-in after the ball crossed a touch line at `location` (rules 6.1.1).
Vec2 throw_in_position(const Vec2& location, const FieldGeometry& g, const RuleParams& r);

/// Goal kick (rules 6.2.1) or corner kick (rules 6.2.2) on the side and end where the ball
/// crossed the goal line at `location`.
Vec2 goal_line_restart_position(const Vec2& location, bool goal_kick, const FieldGeometry& g,
                                const RuleParams& r);

/// True when the ball left over the goal line of `in_favour` (the restart is a goal kick for it),
/// false for a corner kick. `exit_x` is where it crossed [m].
bool is_goal_kick(TeamColor in_favour, double exit_x, bool blue_on_positive_half);

/// The penalty mark `in_favour` shoots from: in front of the opponent goal (rules 2.1.3).
Vec2 penalty_kick_position(TeamColor in_favour, bool blue_on_positive_half, const FieldGeometry& g);

/// The placement position after `event`, as the game controller determines it; `current` when
/// the event keeps the position (non-stopping fouls, fouls while the ball is out of play) or has
/// no location.
std::optional<Vec2> placement_position_for_event(const GameEvent& event,
                                                 const std::optional<Vec2>& current,
                                                 const FieldGeometry& g, const RuleParams& r,
                                                 bool blue_on_positive_half);

/// False when the ball needs no placement (rules 5.2): it is within
/// placement_not_required_distance of `target`, inside the field, at least
/// placement_not_required_defense_distance from both defense areas, and slower than
/// `steady_speed` [m/s].
bool placement_required(const BallState& ball, const Vec2& target, const FieldGeometry& g,
                        const RuleParams& r, double steady_speed);

/// The ball is inside the field lines (lines included).
bool ball_in_field(const Vec2& ball, const FieldGeometry& g);

}  // namespace susano::sim
