// The stage tables of ssl-game-controller (Stage.Next, stage durations).
#include "sim/referee/stage_rules.h"

namespace susano::sim {

bool is_pre_stage(Referee_Stage s) {
  return s == Referee_Stage_NORMAL_FIRST_HALF_PRE || s == Referee_Stage_NORMAL_SECOND_HALF_PRE ||
         s == Referee_Stage_EXTRA_FIRST_HALF_PRE || s == Referee_Stage_EXTRA_SECOND_HALF_PRE;
}

bool is_paused_stage(Referee_Stage s) {
  return s == Referee_Stage_NORMAL_HALF_TIME || s == Referee_Stage_EXTRA_TIME_BREAK ||
         s == Referee_Stage_EXTRA_HALF_TIME || s == Referee_Stage_PENALTY_SHOOTOUT_BREAK;
}

bool is_playing_stage(Referee_Stage s) {
  return s == Referee_Stage_NORMAL_FIRST_HALF || s == Referee_Stage_NORMAL_SECOND_HALF ||
         s == Referee_Stage_EXTRA_FIRST_HALF || s == Referee_Stage_EXTRA_SECOND_HALF;
}

Referee_Stage next_stage(Referee_Stage s) {
  if (s == Referee_Stage_NORMAL_SECOND_HALF || s == Referee_Stage_POST_GAME) {
    return Referee_Stage_POST_GAME;
  }
  return static_cast<Referee_Stage>(static_cast<int>(s) + 1);
}

double stage_duration(Referee_Stage s, const RefereeConfig& c) {
  switch (s) {
    case Referee_Stage_NORMAL_FIRST_HALF_PRE:
    case Referee_Stage_NORMAL_FIRST_HALF:
    case Referee_Stage_NORMAL_SECOND_HALF_PRE:
    case Referee_Stage_NORMAL_SECOND_HALF:
      return c.half_duration;
    case Referee_Stage_NORMAL_HALF_TIME:
      return c.half_time_duration;
    default:
      return 0.0;
  }
}

}  // namespace susano::sim
