// The referee engine's entry points: construction, input from outside, the update of each vision
// tick and the clocks. Structure and decisions follow ssl-game-controller (statemachine: commands,
// stages, game events; engine: timers, no progress, placement, continuation), re-derived from its
// behaviour and the rules; deviations are marked "Susano:".
#include "sim/referee/referee_engine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/referee/stage_rules.h"

namespace susano::sim {

namespace {

/// The GC never lets the action timer fall below this, so the message cannot overflow [s].
constexpr double kMinActionTimeLeft = -1800.0;
/// Origin of the automatic referee's game events (GameEvent.origin).
constexpr const char* kAutorefOrigin = "SusanoAutoRef";

}  // namespace

RefereeEngine::RefereeEngine(const RefereeConfig& config) : config_(config), autoref_(config) {
  if (auto error = config.validate()) throw std::invalid_argument("referee config: " + *error);
  blue_on_positive_half_ = config.blue_on_positive_half;
  for (const TeamColor color : kTeamColors) {
    TeamState& t = team_state(color);
    const TeamConfig& tc = config.team(color);
    t.name = tc.name;
    t.goalkeeper = tc.goalkeeper;
    t.timeouts_left = config.rules.timeouts;
    t.timeout_time_left = config.rules.timeout_time;
    t.can_place_ball = !config.automatic_ball_placement && tc.can_place_ball;
  }
  update_max_bots();
  // The GC's initial state: first half ahead, HALT, kickoff next, ball to the centre.
  stage_ = Referee_Stage_NORMAL_FIRST_HALF_PRE;
  stage_time_left_ = stage_duration(stage_, config_);
  command_ = Command{CommandType::kHalt, std::nullopt};
  game_state_ = GameState{GamePhase::kHalt, std::nullopt};
  next_command_ = Command{CommandType::kKickoff, config.first_kickoff_team};
  placement_pos_ = Vec2::Zero();
  halt_auto_resume_ = true;
  command_timestamp_ = timestamp_us(0.0);
  build_message();
}

std::optional<BallTeleport> RefereeEngine::take_teleport_request() {
  std::optional<BallTeleport> r = teleport_request_;
  teleport_request_.reset();
  return r;
}

bool RefereeEngine::event_enabled(GameEvent::Type type) const {
  const auto& off = config_.disabled_game_events;
  return std::find(off.begin(), off.end(), type) == off.end();
}

// ---- external input ----------------------------------------------------------------------------

bool RefereeEngine::set_command(Referee_Command command, std::optional<Vec2> designated_position) {
  const std::optional<Command> c = command_from_proto(command);
  if (!c) return false;
  if (c->type == CommandType::kBallPlacement) {
    if (!designated_position || !designated_position->allFinite()) return false;
    placement_pos_ = designated_position;
  }
  pending_.emplace_back(*c);
  apply_changes();
  if (c->type == CommandType::kHalt) halt_auto_resume_ = false;
  build_message();
  return true;
}

bool RefereeEngine::set_next_command(std::optional<Referee_Command> command) {
  if (!command) {
    next_command_.reset();
  } else {
    const std::optional<Command> c = command_from_proto(*command);
    if (!c) return false;
    next_command_ = c;
  }
  build_message();
  return true;
}

void RefereeEngine::add_game_event(GameEvent event) {
  pending_.emplace_back(std::move(event));
  apply_changes();
  build_message();
}

void RefereeEngine::set_stage(Referee_Stage stage) {
  change_stage(stage);
  apply_changes();
  build_message();
}

// ---- the update --------------------------------------------------------------------------------

void RefereeEngine::update(double t, const BallState& ball, std::span<const RobotState> robots,
                           std::span<const SimEvent> events_since_last_update) {
  const double dt = started_ && std::isfinite(t) ? std::max(t - time_, 0.0) : 0.0;
  if (std::isfinite(t) && (!started_ || t > time_)) time_ = t;
  if (!started_) ball_reference_ = ball.position;
  started_ = true;
  ball_ = ball;
  robots_.assign(robots.begin(), robots.end());
  // Events the caller could read after the previous update are done with; events from calls
  // made since then are reported with this update's.
  new_events_.erase(new_events_.begin(),
                    new_events_.begin() + static_cast<std::ptrdiff_t>(reported_events_));

  count_time(dt);
  update_ball_in_play();

  autoref_events_.clear();
  autoref_.update(autoref_view(), ball_, robots_, events_since_last_update, autoref_events_);
  for (GameEvent& e : autoref_events_) {
    if (e.origin_size() == 0) e.add_origin(kAutorefOrigin);
    pending_.emplace_back(std::move(e));
  }
  apply_changes();

  detect_no_progress();
  detect_placement_timeout();
  detect_penalty_timeout();
  apply_changes();
  end_stages();
  apply_changes();
  continue_game();
  apply_changes();
  build_message();
  reported_events_ = new_events_.size();
}

AutorefView RefereeEngine::autoref_view() const {
  AutorefView v;
  v.time = time_;
  v.state = game_state_;
  v.command_counter = command_counter_;
  v.blue_on_positive_half = blue_on_positive_half_;
  for (const TeamColor c : kTeamColors)
    v.goalkeeper[static_cast<int>(c)] = team_state(c).goalkeeper;
  v.next_command = next_command_;
  v.placement_position = placement_pos_;
  return v;
}

void RefereeEngine::count_time(double dt) {
  // The match timer runs only while the ball may be played, the action timer also during ball
  // placement (rules 4.4.1; GC countStageTime / countCurrentActionTime).
  const bool running = is_running(command_.type);
  const bool stage_clock = is_paused_stage(stage_) || running;
  if (stage_clock) stage_time_left_ -= dt;
  if (stage_clock || command_.type == CommandType::kBallPlacement) {
    action_time_left_ = std::max(action_time_left_ - dt, kMinActionTimeLeft);
  }
  if (running) {
    bool expired = false;
    for (TeamState& team : teams_) {
      for (double& left : team.yellow_cards) {
        if (left <= 0.0) continue;
        left -= dt;
        if (left <= 0.0) {
          left = 0.0;
          expired = true;
        }
      }
    }
    if (expired) update_max_bots();
  }
  if (command_.type == CommandType::kTimeout && command_.team) {
    team_state(*command_.team).timeout_time_left -= dt;
  }
}

void RefereeEngine::update_ball_in_play() {
  const GamePhase phase = game_state_.phase;
  if (phase != GamePhase::kKickoff && phase != GamePhase::kFreeKick) return;
  // Rules 5.4: in play once the ball moved 0.05, or when the kicking team's time is up (the GC
  // then switches its game state to running; no command, no event).
  if ((ball_.position - ball_reference_).norm() >= config_.rules.ball_in_play_distance ||
      action_time_left_ < 0.0) {
    game_state_ = GameState{GamePhase::kRunning, std::nullopt};
  }
}

}  // namespace susano::sim
