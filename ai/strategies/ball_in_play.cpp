#include "ai/strategies/ball_in_play.h"

namespace susano::ai {

namespace {

/// Set pieces whose ball comes into play by moving; +1 ours, -1 theirs, 0 none.
int set_piece_side(GameSituation s) {
  switch (s) {
    case GameSituation::kOurKickoff:
    case GameSituation::kOurFreeKick:
    case GameSituation::kOurPenalty:
      return 1;
    case GameSituation::kTheirKickoff:
    case GameSituation::kTheirFreeKick:
    case GameSituation::kTheirPenalty:
      return -1;
    default:
      return 0;
  }
}

}  // namespace

GameSituation BallInPlay::update(const WorldState& world) {
  const GameSituation s = world.situation;
  const int side = set_piece_side(s);
  // Judged on detections only: a ball hidden by a robot is moved along with it by the tracker
  // (their kicker lining up would put it in play), and one not seen for a while is a guess.
  const bool seen = world.ball.visible && !world.ball.occluded &&
                    world.time - world.ball.last_seen <= params_.fresh;
  if (s != situation_) {
    situation_ = s;
    active_ = side != 0 && seen;
    in_play_ = false;
    start_ = world.ball.position;
  } else if (side != 0 && !active_ && seen) {
    // The ball was not seen when the set piece started: watch it from now.
    active_ = true;
    start_ = world.ball.position;
  }
  if (active_ && !in_play_ && seen) {
    const double limit = side > 0 ? params_.ours : params_.theirs;
    if ((world.ball.position - start_).norm() > limit) in_play_ = true;
  }
  return in_play_ ? GameSituation::kRunning : s;
}

}  // namespace susano::ai
