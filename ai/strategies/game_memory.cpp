#include "ai/strategies/game_memory.h"

namespace susano::ai {

namespace {

/// Our set pieces, whose kicker must not touch the ball twice (rules 8.2).
bool our_set_piece(GameSituation s) {
  return s == GameSituation::kOurKickoff || s == GameSituation::kOurFreeKick ||
         s == GameSituation::kOurPenalty;
}

}  // namespace

void GameMemory::reset() {
  last_situation_ = GameSituation::kHalt;
  has_kicker_ = false;
  ban_active_ = false;
  pass_ = PassInFlight{};
}

void GameMemory::update(const WorldState& world) {
  const GameSituation s = world.situation;
  if (s != last_situation_) {
    if (our_set_piece(last_situation_) && s == GameSituation::kRunning && has_kicker_) {
      // The referee saw the ball move: the set piece was kicked.
      ban_active_ = true;
      ban_id_ = kicker_;
    } else if (s != GameSituation::kRunning) {
      ban_active_ = false;
    }
    if (!our_set_piece(s)) has_kicker_ = false;
    if (s != GameSituation::kRunning) pass_.active = false;
    last_situation_ = s;
  }
  if (!world.ball.visible) return;
  const Vec2& ball = world.ball.position;
  if (ban_active_) {
    // Another robot touched the ball: the kicker may play it again.
    for (const TrackedRobot& r : world.ours) {
      if (r.id != ban_id_ && (r.position - ball).norm() < params_.touch_distance) {
        ban_active_ = false;
      }
    }
    for (const TrackedRobot& r : world.theirs) {
      if ((r.position - ball).norm() < params_.touch_distance) ban_active_ = false;
    }
  }
  if (pass_.active) {
    const bool late = world.time - pass_.kick_time > params_.pass_timeout;
    const bool stopped = world.ball.velocity.norm() < params_.ball_stop_speed &&
                         world.time - pass_.kick_time > params_.decision_hold;
    if (late || stopped) pass_.active = false;
  }
}

}  // namespace susano::ai
