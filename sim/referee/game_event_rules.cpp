// The game event tables of ssl-game-controller (which events count as fouls, give cards, stop the
// game), re-derived from its behaviour and the rules.
#include "sim/referee/game_event_rules.h"

namespace susano::sim {

bool increments_foul_counter(GameEvent::Type t) {
  switch (t) {
    case GameEvent::KEEPER_HELD_BALL:
    case GameEvent::ATTACKER_TOUCHED_BALL_IN_DEFENSE_AREA:
    case GameEvent::BOT_DRIBBLED_BALL_TOO_FAR:
    case GameEvent::BOT_KICKED_BALL_TOO_FAST:
    case GameEvent::ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA:
    case GameEvent::BOT_CRASH_DRAWN:
    case GameEvent::BOT_CRASH_UNIQUE:
    case GameEvent::BOT_PUSHED_BOT:
    case GameEvent::BOT_HELD_BALL_DELIBERATELY:
    case GameEvent::BOT_TIPPED_OVER:
    case GameEvent::BOT_DROPPED_PARTS:
    case GameEvent::BOT_TOO_FAST_IN_STOP:
    case GameEvent::DEFENDER_TOO_CLOSE_TO_KICK_POINT:
    case GameEvent::BOUNDARY_CROSSING:
    case GameEvent::BOT_INTERFERED_PLACEMENT:
      return true;
    default:
      return false;
  }
}

bool adds_yellow_card(GameEvent::Type t) {
  return t == GameEvent::MULTIPLE_FOULS || t == GameEvent::EMERGENCY_STOP ||
         t == GameEvent::UNSPORTING_BEHAVIOR_MINOR;
}

bool adds_red_card(GameEvent::Type t) {
  return t == GameEvent::MULTIPLE_CARDS || t == GameEvent::UNSPORTING_BEHAVIOR_MAJOR;
}

bool stops_the_game(GameEvent::Type t) {
  switch (t) {
    case GameEvent::BALL_LEFT_FIELD_TOUCH_LINE:
    case GameEvent::BALL_LEFT_FIELD_GOAL_LINE:
    case GameEvent::AIMLESS_KICK:
    case GameEvent::ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA:
    case GameEvent::DEFENDER_IN_DEFENSE_AREA:
    case GameEvent::BOUNDARY_CROSSING:
    case GameEvent::KEEPER_HELD_BALL:
    case GameEvent::BOT_DRIBBLED_BALL_TOO_FAR:
    case GameEvent::BOT_PUSHED_BOT:
    case GameEvent::BOT_HELD_BALL_DELIBERATELY:
    case GameEvent::BOT_TIPPED_OVER:
    case GameEvent::BOT_DROPPED_PARTS:
    case GameEvent::ATTACKER_DOUBLE_TOUCHED_BALL:
    case GameEvent::TOO_MANY_ROBOTS:
    case GameEvent::NO_PROGRESS_IN_GAME:
    case GameEvent::PENALTY_KICK_FAILED:
    case GameEvent::PLACEMENT_SUCCEEDED:
    case GameEvent::PLACEMENT_FAILED:
    case GameEvent::INVALID_GOAL:
    case GameEvent::GOAL:
      return true;
    default:
      return false;
  }
}

bool is_rule_violation_during_penalty(GameEvent::Type t) {
  switch (t) {
    case GameEvent::BOUNDARY_CROSSING:
    case GameEvent::BOT_DRIBBLED_BALL_TOO_FAR:
    case GameEvent::ATTACKER_TOUCHED_BALL_IN_DEFENSE_AREA:
    case GameEvent::BOT_KICKED_BALL_TOO_FAST:
    case GameEvent::BOT_CRASH_UNIQUE:
    case GameEvent::BOT_CRASH_DRAWN:
    case GameEvent::BOT_PUSHED_BOT:
    case GameEvent::BOT_TIPPED_OVER:
    case GameEvent::BOT_DROPPED_PARTS:
      return true;
    default:
      return false;
  }
}

bool is_non_stopping_foul(GameEvent::Type t) {
  return t == GameEvent::ATTACKER_TOUCHED_BALL_IN_DEFENSE_AREA ||
         t == GameEvent::BOT_KICKED_BALL_TOO_FAST || t == GameEvent::BOT_CRASH_UNIQUE ||
         t == GameEvent::BOT_CRASH_DRAWN;
}

bool counts_as_ball_left_field(GameEvent::Type t) {
  return t == GameEvent::BALL_LEFT_FIELD_GOAL_LINE || t == GameEvent::BALL_LEFT_FIELD_TOUCH_LINE ||
         t == GameEvent::AIMLESS_KICK || t == GameEvent::POSSIBLE_GOAL;
}

}  // namespace susano::sim
