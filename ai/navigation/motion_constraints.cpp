// The referee's situations turned into motion constraints (SSL rules 2026, sections 5 and 8).
#include "ai/navigation/motion_constraints.h"

#include <algorithm>

namespace susano::ai {

namespace {
/// [m] a penalty's line behind the ball stays at least this far in front of the far defense
/// area: a ball not yet at the penalty mark (it is still being brought there) must not send the
/// robots into that defense area or behind its goal line (two robot widths and a margin).
constexpr double kPenaltyLineRoom = 0.4;
}  // namespace

MotionConstraints rule_constraints(GameSituation situation, bool keeper, const WorldState& world,
                                   const RuleDistances& rules) {
  MotionConstraints c;
  c.avoid_own_defense_area = !keeper;
  const Vec2 ball = world.ball.position;
  switch (situation) {
    case GameSituation::kStop:
      c.max_speed = rules.stop_max_speed;
      c.ball_distance = rules.stop_ball_distance;
      c.opponent_defense_area_distance = rules.defense_area_distance;
      break;
    case GameSituation::kOurKickoffPrepare:
    case GameSituation::kOurKickoff:
      c.max_x = 0.0;
      break;
    case GameSituation::kTheirKickoffPrepare:
    case GameSituation::kTheirKickoff:
      c.max_x = 0.0;
      c.ball_distance = rules.defender_ball_distance;
      break;
    case GameSituation::kOurFreeKick:
      c.opponent_defense_area_distance = rules.defense_area_distance;
      break;
    case GameSituation::kTheirFreeKick:
      c.ball_distance = rules.defender_ball_distance;
      c.opponent_defense_area_distance = rules.defense_area_distance;
      break;
    case GameSituation::kOurPenaltyPrepare:
    case GameSituation::kOurPenalty:
      // Our kick at the opponent's goal (+x): stay behind the ball, towards our goal.
      if (!keeper) {
        c.max_x = std::max(ball.x() - rules.penalty_behind_distance,
                           -world.field.half_length() + world.field.defense_area_depth +
                               kPenaltyLineRoom);
      }
      break;
    case GameSituation::kTheirPenaltyPrepare:
    case GameSituation::kTheirPenalty:
      // Their kick at our goal (-x): stay behind the ball as they see it, towards theirs.
      if (!keeper) {
        c.min_x = std::min(ball.x() + rules.penalty_behind_distance,
                           world.field.half_length() - world.field.defense_area_depth -
                               kPenaltyLineRoom);
      }
      break;
    case GameSituation::kTheirPlacement:
      if (world.designated_position) {
        c.keep_off = KeepOffSegment{Segment{ball, *world.designated_position},
                                    rules.placement_corridor_distance};
      } else {
        c.ball_distance = rules.placement_corridor_distance;
      }
      break;
    case GameSituation::kHalt:
    case GameSituation::kRunning:
    case GameSituation::kOurPlacement:
    case GameSituation::kTimeout:
      break;
  }
  return c;
}

}  // namespace susano::ai
