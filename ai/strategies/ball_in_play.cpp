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
  // A ball at rest where the set piece is taken; one seen moving is no anchor (a false ball, or
  // the kick itself when the ball was hidden at the start).
  const bool resting = seen && world.ball.velocity.norm() < params_.anchor_speed;
  if (s != situation_) {
    situation_ = s;
    active_ = side != 0 && resting;
    in_play_ = false;
    start_ = world.ball.position;
    anchor_ticks_ = 0;
  } else if (side != 0 && !active_ && resting) {
    // The ball was not seen when the set piece started: watch it from where it is seen at rest
    // anchor_ticks times in a row (a single sighting may be a false ball far from the real one).
    if (anchor_ticks_ == 0 || (world.ball.position - start_).norm() > params_.anchor_tolerance) {
      start_ = world.ball.position;
      anchor_ticks_ = 0;
    }
    if (++anchor_ticks_ >= params_.anchor_ticks) active_ = true;
    return s;
  } else if (side != 0 && !active_ && seen) {
    anchor_ticks_ = 0;
  }
  if (active_ && !in_play_ && seen) {
    const double limit = side > 0 ? params_.ours : params_.theirs;
    const double moved = (world.ball.position - start_).norm();
    if (resting && moved > params_.max_resting_jump) {
      // At rest far from where it was watched: that was not the ball (a false ball the
      // cameras saw for a few frames); a kicked ball is seen moving before it comes to rest.
      start_ = world.ball.position;
    } else if (moved > limit) {
      if (side > 0 || world.ball.velocity.norm() > params_.their_kick_speed) {
        in_play_ = true;
      } else if (resting) {
        start_ = world.ball.position;
      }
    }
  }
  return in_play_ ? GameSituation::kRunning : s;
}

}  // namespace susano::ai
