// What a play (the seed's lowest level, TDP Table 3) asks of one robot for one tick: where to
// move under which constraints (for the navigation), and what the kicker and the dribbler do.
#pragma once

#include <string_view>

#include "ai/navigation/navigator.h"

namespace susano::ai {

/// How the robot moves this tick.
enum class PlayMotion {
  kMove,  // navigate by `move`
  kStop,  // brake to rest as hard as possible (Navigator::stop)
};

/// One robot's command from a play, in the team frame.
struct PlayCommand {
  std::string_view play = "Move";  // the seed's play name, for annotations (static storage)
  PlayMotion motion = PlayMotion::kMove;
  MoveRequest move;             // target, heading, arrival velocity and constraints
  double kick_speed = 0.0;      // [m/s] arm the kicker at this speed; 0: no kick
  double kick_angle = 0.0;      // [degree] above the ground: 0 straight, > 0 chip
  double dribbler_speed = 0.0;  // [rpm] 0: off
};

}  // namespace susano::ai
