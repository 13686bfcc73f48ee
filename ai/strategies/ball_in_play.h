// When a set piece has been taken: the referee's command stays (DIRECT_FREE, NORMAL_START after a
// kickoff or penalty) until the next stoppage, and the ball is in play once it has moved 0.05 m
// (rules 5.4). Every team judges that itself; this turns the situation into RUNNING then.
#pragma once

#include "ai/world_state.h"
#include "common/geometry.h"
#include "common/referee_situation.h"

namespace susano::ai {

/// How far the ball must move before the AI takes it to be in play.
struct BallInPlayParams {
  /// [m] after our kick: the rules' 0.05 m less a little, so that the kicker is banned from a
  /// second touch (rules 8.2) no later than the referee counts the first.
  double ours = 0.045;
  /// [m] after theirs: the rules' 0.05 m plus the tracker's noise and 0.03 m, so that our
  /// robots never close in on a ball that is not yet in play.
  double theirs = 0.09;
  /// [s] only a ball detected this recently counts (where the tracker has not seen it, it
  /// carries it along with the robot that hides it, e.g. their kicker lining up: that is no
  /// kick). 0.1 s: the 35 ms delay of `realistic` and a few missed frames.
  double fresh = 0.1;
  /// [m/s] the ball is watched from where it lies slower than this (at rest, with the tracker's
  /// noise); ...
  double anchor_speed = 0.3;
  /// ... and, when it was not seen as the set piece started, once it has been seen there
  /// anchor_ticks times in a row within anchor_tolerance [m].
  int anchor_ticks = 3;
  double anchor_tolerance = 0.03;
  /// [m] a ball seen at rest farther than this from where it was watched was never there: it is
  /// watched from its new place (a kick moves it faster than anchor_speed first).
  double max_resting_jump = 0.5;
  /// [m/s] after theirs, a displaced ball counts as in play only when seen moving faster than
  /// this (a kick is); one seen displaced but slower was watched from the wrong place: it is
  /// watched from where it lies once at rest. The tracker carries a ball hidden by their kicker
  /// along with it, and as the kicker backs off the first sightings can lie off the ball (ai
  /// vs ai B seed 8, 912.4 s: watched from 0.1 m off a ball that never moved, taken as kicked,
  /// and our robot that went for it booked at the kick point).
  double their_kick_speed = 0.6;
};

/// Follows the situation and the ball tick by tick.
class BallInPlay {
 public:
  explicit BallInPlay(BallInPlayParams params = {}) : params_(params) {}
  /// The situation for the strategies this tick: `world.situation`, or RUNNING once the ball
  /// moved from where it lay when the set piece started.
  GameSituation update(const WorldState& world);
  void reset() { active_ = false; }

 private:
  BallInPlayParams params_;
  GameSituation situation_ = GameSituation::kHalt;
  bool active_ = false;   // a set piece is being watched
  bool in_play_ = false;  // its ball moved
  Vec2 start_ = Vec2::Zero();
  int anchor_ticks_ = 0;  // sightings in a row at rest near start_ (not yet active_)
};

}  // namespace susano::ai
