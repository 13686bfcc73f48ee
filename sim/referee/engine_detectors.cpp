// What the game controller detects by itself, without the automatic referee: no progress, the
// time of a placement or a penalty kick running out, and the end of a stage.
#include "sim/referee/game_events.h"
#include "sim/referee/referee_engine.h"
#include "sim/referee/stage_rules.h"

namespace susano::sim {

void RefereeEngine::detect_no_progress() {
  // GC NoProgressDetector: while the ball is in play and the kicking team's time is up, the ball
  // staying within 0.1 for the no-progress time stops the game (rules 8.1); in a defense area
  // it is the keeper holding the ball (rules 8.4.1).
  if (!is_running(command_.type) || action_time_left_ > 0.0) {
    no_progress_ball_.reset();
    no_progress_since_.reset();
    return;
  }
  if (!no_progress_ball_) {
    no_progress_ball_ = ball_.position;
    return;
  }
  if ((ball_.position - *no_progress_ball_).norm() > config_.no_progress_tolerance) {
    no_progress_since_.reset();
    no_progress_ball_ = ball_.position;
    return;
  }
  if (!no_progress_since_) {
    no_progress_since_ = time_;
    return;
  }
  const double duration = time_ - *no_progress_since_;
  if (duration <= config_.rules.no_progress_timeout) return;
  no_progress_ball_.reset();
  no_progress_since_.reset();
  if (event_enabled(GameEvent::KEEPER_HELD_BALL)) {
    for (const TeamColor team : kTeamColors) {
      const int side = (team == TeamColor::kBlue) == blue_on_positive_half_ ? 1 : -1;
      if (config_.geometry.in_defense_area(side, ball_.position)) {
        pending_.emplace_back(game_events::keeper_held_ball(team, ball_.position, duration));
        return;
      }
    }
  }
  pending_.emplace_back(game_events::no_progress_in_game(ball_.position, duration));
}

void RefereeEngine::detect_placement_timeout() {
  // GC BallPlacementCoordinator: the time is up (rules 5.2).
  if (command_.type != CommandType::kBallPlacement || !command_.team || action_time_left_ > 0.0) {
    return;
  }
  const double remaining = placement_pos_ ? (ball_.position - *placement_pos_).norm() : -1.0;
  pending_.emplace_back(game_events::placement_failed(*command_.team, remaining));
}

void RefereeEngine::detect_penalty_timeout() {
  // Rules 5.3.5: a penalty kick still in play after 10 s is stopped and fails.
  if (game_state_.phase != GamePhase::kPenalty || !game_state_.team) return;
  if (time_ - command_time_ <= config_.rules.penalty_timeout) return;
  pending_.emplace_back(
      game_events::penalty_kick_failed(*game_state_.team, ball_.position, "Penalty kick timeout"));
}

void RefereeEngine::end_stages() {
  // Susano: the game controller ends a half and the break by itself when their time is up (the
  // GC offers "next stage" to the operator).
  if (stage_time_left_ > 0.0) return;
  if (is_playing_stage(stage_) || stage_ == Referee_Stage_NORMAL_HALF_TIME) {
    change_stage(next_stage(stage_));
  }
}

}  // namespace susano::sim
