// What the game controller detects by itself, without the automatic referee: no progress, the
// keeper holding the ball, the time of a placement or a penalty kick running out, and the end of
// a stage.
#include "sim/referee/game_events.h"
#include "sim/referee/referee_engine.h"
#include "sim/referee/stage_rules.h"

namespace susano::sim {

void RefereeEngine::detect_no_progress() {
  // GC NoProgressDetector: while the ball is in play and the kicking team's time is up, the ball
  // staying within 0.1 for the no-progress time stops the game (rules 8.1). A ball held in a
  // defense area is the keeper's foul, judged apart (detect_keeper_held_ball).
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
  pending_.emplace_back(game_events::no_progress_in_game(ball_.position, duration));
}

void RefereeEngine::detect_keeper_held_ball() {
  // GC KeeperHeldBallDetector: while the ball may be played, it must not stay in a defense area,
  // moving or not, longer than the keeper held ball time (rules 8.4.1: A 5 s, B 10 s).
  std::optional<TeamColor> owner;
  if (is_running(command_.type)) {
    for (const TeamColor team : kTeamColors) {
      const int side = (team == TeamColor::kBlue) == blue_on_positive_half_ ? 1 : -1;
      if (config_.geometry.in_defense_area(side, ball_.position)) owner = team;
    }
  }
  if (!owner) {
    ball_in_defense_area_since_.reset();
    return;
  }
  if (!ball_in_defense_area_since_) {
    ball_in_defense_area_since_ = time_;
    return;
  }
  const double duration = time_ - *ball_in_defense_area_since_;
  if (duration <= config_.rules.keeper_held_ball_timeout) return;
  ball_in_defense_area_since_.reset();
  pending_.emplace_back(game_events::keeper_held_ball(*owner, ball_.position, duration));
}

void RefereeEngine::detect_placement_timeout() {
  // GC BallPlacementCoordinator: the time is up (rules 5.2).
  if (command_.type != CommandType::kBallPlacement || !command_.team) return;
  if (placement_interfered_ && time_ - command_time_ >= config_.max_placement_time) {
    // Interference keeps the placement going: the referee stops it and places the ball.
    referee_places_ = true;
    pending_.emplace_back(Command{CommandType::kStop, std::nullopt});
    return;
  }
  if (action_time_left_ > 0.0) return;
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

bool RefereeEngine::penalty_pending() const {
  const GamePhase phase = game_state_.phase;
  return phase == GamePhase::kPreparePenalty || phase == GamePhase::kPenalty ||
         (!is_running(command_.type) && next_command_ &&
          next_command_->type == CommandType::kPenalty);
}

Referee_Stage RefereeEngine::following_stage() const {
  const bool drawn = team_state(TeamColor::kBlue).score == team_state(TeamColor::kYellow).score;
  return next_stage(stage_, config_.knockout && drawn);
}

void RefereeEngine::end_stages() {
  // Susano: the game controller ends a half and the break by itself when their time is up (the
  // GC offers "next stage" to the operator), but not before a penalty kick that is due has been
  // taken (rules 5.3.5: additional time is allowed for it).
  if (stage_ == Referee_Stage_PENALTY_SHOOTOUT) {
    // GC suggestEndOfMatch: decided once both teams took their kicks and the score differs.
    const int blue = shootout_.attempts[static_cast<int>(TeamColor::kBlue)];
    const int yellow = shootout_.attempts[static_cast<int>(TeamColor::kYellow)];
    const bool decided = blue == yellow && blue >= config_.shootout_attempts &&
                         score(TeamColor::kBlue) != score(TeamColor::kYellow);
    if (decided && game_state_.phase == GamePhase::kStop) change_stage(Referee_Stage_POST_GAME);
    return;
  }
  if (stage_time_left_ > 0.0) return;
  if (is_playing_stage(stage_) && penalty_pending()) return;
  if (is_playing_stage(stage_) || is_paused_stage(stage_)) change_stage(following_stage());
}

}  // namespace susano::sim
