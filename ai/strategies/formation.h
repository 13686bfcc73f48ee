// Where robots stand that do not play the ball: a wall between the ball and our goal, defenders
// on an arc just outside our defense area, supporters spread over the field, waiting lines; and
// the formation roles that strategies hand to the role table.
#pragma once

#include <cstdint>
#include <optional>

#include "ai/ai_params.h"
#include "ai/strategies/role_table.h"
#include "ai/strategies/strategy_context.h"
#include "ai/strategies/team_plan.h"
#include "common/field_geometry.h"

namespace susano::ai {

/// Role keys of the formation (stable across ticks for the assigner's hysteresis).
enum FormationRoleKey : std::uint32_t {
  kBallRoleKey = 1,
  kReceiverRoleKey = 2,
  kDefenderRoleKey = 100,   // + index
  kSupporterRoleKey = 200,  // + index
  kWallRoleKey = 300,       // + index
  kLineRoleKey = 400,       // + index
};

/// [m] `p` moved inside the field lines by `margin` [m].
Vec2 inside_field(const FieldGeometry& field, const Vec2& p, double margin);

/// Defender `index` of `count` on the arc around our goal centre just outside our defense area,
/// centred on the direction to `threat` [m] and spaced by defender_spacing_angle.
Vec2 defender_spot(const FieldGeometry& field, const Vec2& threat, int index, int count,
                   const FormationParams& params);

/// Wall robot `index` of `count`, wall_distance from `ball` [m] towards our goal, spread across.
Vec2 wall_spot(const FieldGeometry& field, const Vec2& ball, int index, int count,
               const FormationParams& params);

/// Supporter `index` (0 is the most important) spread over the field, following `ball` [m]:
/// forward when `attacking`, in our half otherwise.
Vec2 supporter_spot(const FieldGeometry& field, const Vec2& ball, int index, bool attacking,
                    const FormationParams& params);

/// A spot near `wanted` [m] outside the stadium of `clearance` [m] (to the robot's centre)
/// around `corridor` and where the navigation lets a field robot stand (inside the walls, off
/// the goals and both defense areas, ours allowed to the `keeper`): `wanted` itself when it is
/// such a spot. A robot at
/// `robot` [m] inside the stadium gets the nearest way out (the rules give it 2 s, rules
/// 8.4.3); one outside gets a spot on its own side, not across the corridor.
Vec2 outside_corridor(const StrategyContext& context, const Segment& corridor, double clearance,
                      const Vec2& wanted, const Vec2& robot, bool keeper = false);

/// How many robots of each kind a formation gets.
struct FormationShape {
  int walls = 0;
  int defenders = 0;
  bool attacking = false;  // supporters forward (ours) or back (theirs / nobody's)
};

/// Adds the roles of a formation for `robots` robots (the first walls, then defenders, then
/// supporters) against the ball at `ball` [m] to `table`, in tier `tier` (walls and defenders)
/// and tier + 1 (supporters).
void add_formation_roles(RoleTable& table, const StrategyContext& context, const Vec2& ball,
                         int robots, const FormationShape& shape, int tier);

/// For every robot of ours without a plan in `plan` (the keeper excepted) that the solved
/// `table` put on a role: a MovePos to the role's target facing the ball, under the rules'
/// constraints (and off `keep_off` when given). Robots without a role hold their place.
void plan_formation(const StrategyContext& context, const RoleTable& table, TeamPlan& plan,
                    const std::optional<KeepOffSegment>& keep_off = std::nullopt);

/// Field robots of ours (the keeper excepted) that are on the field this tick.
int field_robot_count(const StrategyContext& context);

}  // namespace susano::ai
