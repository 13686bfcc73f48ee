// The game controller's state machine. Structure and decisions follow ssl-game-controller
// (statemachine: commands, stages, game events; engine: timers, no progress, placement,
// continuation), re-derived from its behaviour and the rules; deviations are marked "Susano:".
#include "sim/game_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/ball_placement.h"
#include "sim/game_events.h"

namespace susano::sim {

namespace {

constexpr double kMicrosecondsPerSecond = 1e6;
constexpr double kMillimetresPerMetre = 1000.0;
/// The GC never lets the action timer fall below this, so the message cannot overflow [s].
constexpr double kMinActionTimeLeft = -1800.0;
/// The game continues right away after a placement that succeeded this recently [s]
/// (GC placementSucceededRecently).
constexpr double kRecentPlacement = 1.0;
/// Origins of game events (GameEvent.origin).
constexpr const char* kAutorefOrigin = "SusanoAutoRef";
constexpr const char* kEngineOrigin = "Engine";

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

/// The GC's stage order (Stage.Next); Susano ends the match after the second half.
Referee_Stage next_stage(Referee_Stage s) {
  if (s == Referee_Stage_NORMAL_SECOND_HALF || s == Referee_Stage_POST_GAME) {
    return Referee_Stage_POST_GAME;
  }
  return static_cast<Referee_Stage>(static_cast<int>(s) + 1);
}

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

bool left_field(GameEvent::Type t) {
  return t == GameEvent::BALL_LEFT_FIELD_GOAL_LINE || t == GameEvent::BALL_LEFT_FIELD_TOUCH_LINE ||
         t == GameEvent::AIMLESS_KICK || t == GameEvent::POSSIBLE_GOAL;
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

std::int64_t microseconds(double seconds) {
  return static_cast<std::int64_t>(std::llround(seconds * kMicrosecondsPerSecond));
}

std::uint32_t unsigned_microseconds(double seconds) {
  return seconds > 0.0 ? static_cast<std::uint32_t>(microseconds(seconds)) : 0u;
}

}  // namespace

GameController::GameController(const RefereeConfig& config) : config_(config), autoref_(config) {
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
  placement_pos_ = Eigen::Vector2d::Zero();
  halt_auto_resume_ = true;
  command_timestamp_ = timestamp_us(0.0);
  build_message();
}

std::uint64_t GameController::timestamp_us(double t) const {
  return config_.epoch_us + static_cast<std::uint64_t>(std::max<std::int64_t>(microseconds(t), 0));
}

std::optional<BallTeleport> GameController::take_teleport_request() {
  std::optional<BallTeleport> r = teleport_request_;
  teleport_request_.reset();
  return r;
}

bool GameController::event_enabled(GameEvent::Type type) const {
  const auto& off = config_.disabled_game_events;
  return std::find(off.begin(), off.end(), type) == off.end();
}

// ---- external input ----------------------------------------------------------------------------

bool GameController::set_command(Referee_Command command,
                                 std::optional<Eigen::Vector2d> designated_position) {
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

bool GameController::set_next_command(std::optional<Referee_Command> command) {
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

void GameController::add_game_event(GameEvent event) {
  pending_.emplace_back(std::move(event));
  apply_changes();
  build_message();
}

void GameController::set_stage(Referee_Stage stage) {
  change_stage(stage);
  apply_changes();
  build_message();
}

// ---- the update --------------------------------------------------------------------------------

void GameController::update(double t, const BallState& ball, std::span<const RobotState> robots,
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

AutorefView GameController::autoref_view() const {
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

void GameController::count_time(double dt) {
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

void GameController::update_ball_in_play() {
  const GamePhase phase = game_state_.phase;
  if (phase != GamePhase::kKickoff && phase != GamePhase::kFreeKick) return;
  // Rules 5.4: in play once the ball moved 0.05, or when the kicking team's time is up (the GC
  // then switches its game state to running; no command, no event).
  if ((ball_.position - ball_reference_).norm() >= config_.rules.ball_in_play_distance ||
      action_time_left_ < 0.0) {
    game_state_ = GameState{GamePhase::kRunning, std::nullopt};
  }
}

// ---- changes -----------------------------------------------------------------------------------

void GameController::apply_changes() {
  // Breadth-first, as the GC processes the changes a change produces.
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    Change change = std::move(pending_[i]);
    if (auto* e = std::get_if<GameEvent>(&change)) {
      apply_event(std::move(*e));
    } else {
      apply_command(std::get<Command>(change));
    }
  }
  pending_.clear();
}

void GameController::apply_command(const Command& c) {
  // GC processChangeNewCommand plus the message generator's counter and timestamp.
  const GamePhase previous = game_state_.phase;
  command_ = c;
  ++command_counter_;
  command_timestamp_ = timestamp_us(time_);
  command_time_ = time_;
  ball_reference_ = ball_.position;
  ready_since_.reset();
  halt_auto_resume_ = false;
  if (c.type != CommandType::kStop) chosen_placing_team_.reset();

  switch (c.type) {
    case CommandType::kHalt:
      game_state_ = {GamePhase::kHalt, std::nullopt};
      break;
    case CommandType::kStop:
      game_state_ = {GamePhase::kStop, std::nullopt};
      break;
    case CommandType::kNormalStart:
      // The kick of a prepared kickoff or penalty; Susano: without a preparation it runs like a
      // force start.
      if (previous == GamePhase::kPrepareKickoff) {
        game_state_ = {GamePhase::kKickoff, last_prepare_team_};
      } else if (previous == GamePhase::kPreparePenalty) {
        game_state_ = {GamePhase::kPenalty, last_prepare_team_};
      } else {
        game_state_ = {GamePhase::kRunning, std::nullopt};
      }
      break;
    case CommandType::kForceStart:
      game_state_ = {GamePhase::kRunning, std::nullopt};
      break;
    case CommandType::kDirect:
      game_state_ = {GamePhase::kFreeKick, c.team};
      action_time_left_ = config_.rules.free_kick_timeout;
      break;
    case CommandType::kKickoff:
      game_state_ = {GamePhase::kPrepareKickoff, c.team};
      action_time_left_ = config_.rules.kickoff_timeout;
      break;
    case CommandType::kPenalty:
      game_state_ = {GamePhase::kPreparePenalty, c.team};
      action_time_left_ = config_.rules.penalty_timeout;
      break;
    case CommandType::kTimeout:
      game_state_ = {GamePhase::kTimeout, c.team};
      if (c.team && team_state(*c.team).timeouts_left > 0) --team_state(*c.team).timeouts_left;
      break;
    case CommandType::kBallPlacement:
      game_state_ = {GamePhase::kBallPlacement, c.team};
      action_time_left_ = config_.rules.placement_time;
      break;
  }
  if (c.type == CommandType::kHalt && pending_halt_from_stage_) {
    halt_auto_resume_ = true;
    pending_halt_from_stage_ = false;
  }
  if (is_prepare(c.type)) {
    last_prepare_team_ = c.team;
    next_command_ = Command{CommandType::kNormalStart, std::nullopt};
  }
  if (is_running(c.type)) {
    if (is_pre_stage(stage_)) change_stage(next_stage(stage_));
    game_events_.clear();
    game_events_changed_ = true;
    placement_pos_.reset();
    next_command_.reset();
  }
}

void GameController::change_stage(Referee_Stage stage) {
  // GC processChangeChangeStage.
  const bool from_pre = is_pre_stage(stage_);
  stage_time_left_ = stage_duration(stage, config_);
  if (!from_pre) {
    for (TeamState& t : teams_) {
      t.placement_failures = 0;
      t.placement_failures_reached = false;
    }
  }
  switch (stage) {
    case Referee_Stage_NORMAL_FIRST_HALF_PRE:
      next_command_ = Command{CommandType::kKickoff, config_.first_kickoff_team};
      break;
    case Referee_Stage_NORMAL_SECOND_HALF_PRE:
      next_command_ = Command{CommandType::kKickoff, opponent(config_.first_kickoff_team)};
      break;
    default:
      next_command_.reset();
      break;
  }
  if (next_command_) {
    placement_pos_ = Eigen::Vector2d::Zero();
  } else {
    placement_pos_.reset();
  }
  game_events_.clear();
  game_events_changed_ = true;
  // Susano: teams change ends for the second half (rules 4.3.4).
  if (stage == Referee_Stage_NORMAL_HALF_TIME && stage_ != stage &&
      config_.switch_sides_at_half_time) {
    blue_on_positive_half_ = !blue_on_positive_half_;
  }
  stage_ = stage;
  if (!from_pre) {
    pending_.emplace_back(Command{CommandType::kHalt, std::nullopt});
    pending_halt_from_stage_ = true;
  }
}

std::optional<Command> GameController::next_command_for_event(const GameEvent& e) const {
  // GC nextCommandForEvent; without a known team the game goes on with a force start.
  const std::optional<TeamColor> team = event_team(e);
  const auto direct_for_other = [&]() -> std::optional<Command> {
    if (!team) return Command{CommandType::kForceStart, std::nullopt};
    return Command{CommandType::kDirect, opponent(*team)};
  };
  switch (e.type()) {
    case GameEvent::BALL_LEFT_FIELD_GOAL_LINE:
    case GameEvent::BALL_LEFT_FIELD_TOUCH_LINE:
    case GameEvent::AIMLESS_KICK:
    case GameEvent::ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA:
    case GameEvent::BOT_PUSHED_BOT:
    case GameEvent::BOT_HELD_BALL_DELIBERATELY:
    case GameEvent::BOT_TIPPED_OVER:
    case GameEvent::BOT_DROPPED_PARTS:
    case GameEvent::KEEPER_HELD_BALL:
    case GameEvent::BOUNDARY_CROSSING:
    case GameEvent::BOT_DRIBBLED_BALL_TOO_FAR:
    case GameEvent::ATTACKER_DOUBLE_TOUCHED_BALL:
    case GameEvent::PENALTY_KICK_FAILED:
    case GameEvent::POSSIBLE_GOAL:
    case GameEvent::INVALID_GOAL:
      return direct_for_other();
    case GameEvent::DEFENDER_IN_DEFENSE_AREA:
      if (!team) return next_command_;
      return Command{CommandType::kPenalty, opponent(*team)};
    case GameEvent::GOAL:
      if (!team) return next_command_;
      return Command{CommandType::kKickoff, opponent(*team)};
    case GameEvent::NO_PROGRESS_IN_GAME:
    case GameEvent::TOO_MANY_ROBOTS:
      return Command{CommandType::kForceStart, std::nullopt};
    default:
      return next_command_;
  }
}

void GameController::judge_possible_goal(const GameEvent& possible) {
  // GC isGoalValid with auto-approval; Susano (like TIGERs' autoref in simulation) reports the
  // verdict at once instead of halting for the human referee.
  const GameEvent_Goal& g = possible.possible_goal();
  const std::optional<TeamColor> team = team_from_proto(g.by_team());
  std::string reason;
  if (team) {
    const TeamState& scorer = team_state(*team);
    if (g.has_num_robots_by_team() &&
        static_cast<int>(g.num_robots_by_team()) > scorer.max_allowed_bots) {
      reason = "Scoring team had " + std::to_string(g.num_robots_by_team()) +
               " robots on the field, but only " + std::to_string(scorer.max_allowed_bots) +
               " were allowed.";
    } else if (g.has_max_ball_height() &&
               g.max_ball_height() > config_.rules.max_goal_ball_height) {
      reason = "Ball exceeded max ball height of " +
               std::to_string(config_.rules.max_goal_ball_height) + " with " +
               std::to_string(g.max_ball_height());
    } else {
      for (const Foul& f : scorer.fouls) {
        if (is_non_stopping_foul(f.event.type()) &&
            time_ - f.time < config_.rules.goal_foul_window) {
          reason = "Scoring team committed a non-stopping foul before the goal: " +
                   GameEvent::Type_Name(f.event.type());
          break;
        }
      }
    }
  }
  GameEvent verdict;
  verdict.set_type(reason.empty() ? GameEvent::GOAL : GameEvent::INVALID_GOAL);
  GameEvent_Goal* goal = reason.empty() ? verdict.mutable_goal() : verdict.mutable_invalid_goal();
  *goal = g;
  goal->set_message(reason.empty() ? "Valid and auto approved" : reason);
  for (const std::string& origin : possible.origin()) verdict.add_origin(origin);
  pending_.emplace_back(std::move(verdict));
}

void GameController::apply_event(GameEvent e) {
  // GC processGameEvent + processChangeAddGameEvent.
  if (!e.has_type() || !event_enabled(e.type())) return;
  if (e.type() == GameEvent::POSSIBLE_GOAL) {
    judge_possible_goal(e);
    return;
  }
  if (!e.has_created_timestamp()) e.set_created_timestamp(timestamp_us(time_));
  if (!e.has_id()) e.set_id(config_.source_identifier + "-" + std::to_string(++event_serial_));
  if (e.origin_size() == 0) e.add_origin(kEngineOrigin);
  const GameEvent::Type type = e.type();
  const std::optional<TeamColor> team = event_team(e);

  game_events_.push_back(e);
  game_events_changed_ = true;
  new_events_.push_back(e);

  next_command_ = next_command_for_event(e);

  // Fouls: every third one is a yellow card (rules 8.4). Interference counts once per placement.
  bool counts = increments_foul_counter(type);
  if (type == GameEvent::BOT_INTERFERED_PLACEMENT) {
    counts = std::count_if(game_events_.begin(), game_events_.end(), [&](const GameEvent& g) {
               return g.type() == type && event_team(g) == team;
             }) <= 1;
  }
  if (counts) {
    for (const TeamColor color : kTeamColors) {
      if (team && *team != color) continue;
      TeamState& t = team_state(color);
      t.fouls.push_back(Foul{time_, e});
      const int n = static_cast<int>(t.fouls.size());
      const int step = config_.rules.fouls_per_yellow_card;
      if (n % step == 0) {
        std::vector<GameEvent> caused;
        for (int i = n - step; i < n; ++i)
          caused.push_back(t.fouls[static_cast<std::size_t>(i)].event);
        pending_.emplace_back(game_events::multiple_fouls(color, caused));
      }
    }
  }
  if (adds_yellow_card(type) && team) add_yellow_card(*team);
  if (adds_red_card(type) && team) {
    ++team_state(*team).red_cards;
    update_max_bots();
  }
  if (type == GameEvent::GOAL && team) ++team_state(*team).score;
  if (type == GameEvent::BOT_INTERFERED_PLACEMENT) {
    action_time_left_ += config_.rules.placement_time_top_up;
  }

  placement_pos_ = placement_position_for_event(e, placement_pos_, config_.geometry, config_.rules,
                                                blue_on_positive_half_);

  if (type == GameEvent::PLACEMENT_FAILED && team) {
    TeamState& t = team_state(*team);
    ++t.placement_failures;
    t.placement_failures_reached =
        static_cast<int>(t.placement_failures) >= config_.rules.placement_failures_limit;
    const bool ball_left = std::any_of(game_events_.begin(), game_events_.end(),
                                       [](const GameEvent& g) { return left_field(g.type()); });
    if (config_.geometry.division == Division::kA && ball_left) {
      next_command_ = Command{CommandType::kDirect, opponent(*team)};
    }
  }
  if (type == GameEvent::PLACEMENT_SUCCEEDED && team) {
    placement_succeeded_time_ = time_;
    TeamState& t = team_state(*team);
    if (t.placement_failures > 0) --t.placement_failures;
  }
  if (type == GameEvent::DEFENDER_TOO_CLOSE_TO_KICK_POINT) {
    // Rules 8.4.3: the kicking team's timer starts again.
    switch (command_.type) {
      case CommandType::kDirect:
        action_time_left_ = config_.rules.free_kick_timeout;
        break;
      case CommandType::kNormalStart:
        action_time_left_ = config_.rules.kickoff_timeout;
        break;
      case CommandType::kForceStart:
        action_time_left_ = config_.rules.no_progress_timeout;
        break;
      default:
        break;
    }
  }
  const GamePhase phase = game_state_.phase;
  if ((phase == GamePhase::kPenalty || phase == GamePhase::kPreparePenalty) && game_state_.team &&
      team && is_rule_violation_during_penalty(type)) {
    const TeamColor attacker = *game_state_.team;
    if (*team == attacker) {
      pending_.emplace_back(game_events::penalty_kick_failed(
          attacker, event_vector(e, "location"), "Rule violation: " + GameEvent::Type_Name(type)));
    } else {
      game_events::GoalInfo info;
      info.by_team = attacker;
      info.location = ball_.position;
      info.message = "Rule violation by the defending team during a penalty kick";
      pending_.emplace_back(game_events::goal(GameEvent::GOAL, info));
    }
  }
  if (command_.type != CommandType::kStop && command_.type != CommandType::kHalt &&
      stops_the_game(type)) {
    pending_.emplace_back(Command{CommandType::kStop, std::nullopt});
  }
}

void GameController::add_yellow_card(TeamColor team) {
  TeamState& t = team_state(team);
  const int active = static_cast<int>(std::count_if(t.yellow_cards.begin(), t.yellow_cards.end(),
                                                    [](double l) { return l > 0.0; }));
  if (active >= config_.rules.yellow_cards_for_red) {
    pending_.emplace_back(game_events::multiple_cards(team));
    return;
  }
  t.yellow_cards.push_back(config_.rules.yellow_card_duration);
  update_max_bots();
}

void GameController::update_max_bots() {
  for (TeamState& t : teams_) {
    const int active = static_cast<int>(std::count_if(t.yellow_cards.begin(), t.yellow_cards.end(),
                                                      [](double l) { return l > 0.0; }));
    t.max_allowed_bots =
        config_.geometry.max_robots_per_team - active - static_cast<int>(t.red_cards);
  }
}

// ---- the game controller's own detectors ------------------------------------------------------

void GameController::detect_no_progress() {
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

void GameController::detect_placement_timeout() {
  // GC BallPlacementCoordinator: the time is up (rules 5.2).
  if (command_.type != CommandType::kBallPlacement || !command_.team || action_time_left_ > 0.0) {
    return;
  }
  const double remaining = placement_pos_ ? (ball_.position - *placement_pos_).norm() : -1.0;
  pending_.emplace_back(game_events::placement_failed(*command_.team, remaining));
}

void GameController::detect_penalty_timeout() {
  // Rules 5.3.5: a penalty kick still in play after 10 s is stopped and fails.
  if (game_state_.phase != GamePhase::kPenalty || !game_state_.team) return;
  if (time_ - command_time_ <= config_.rules.penalty_timeout) return;
  pending_.emplace_back(
      game_events::penalty_kick_failed(*game_state_.team, ball_.position, "Penalty kick timeout"));
}

void GameController::end_stages() {
  // Susano: the game controller ends a half and the break by itself when their time is up (the
  // GC offers "next stage" to the operator).
  if (stage_time_left_ > 0.0) return;
  if (is_playing_stage(stage_) || stage_ == Referee_Stage_NORMAL_HALF_TIME) {
    change_stage(next_stage(stage_));
  }
}

// ---- continuation ------------------------------------------------------------------------------

void GameController::continue_game() {
  if (stage_ == Referee_Stage_POST_GAME) return;
  // Every command is published at least once before the game continues from it (the GC
  // continues in its next tick).
  if (command_time_ >= time_) return;
  switch (command_.type) {
    case CommandType::kHalt:
      if (halt_auto_resume_ && !is_paused_stage(stage_) &&
          time_ - command_time_ >= config_.halt_resume_delay) {
        pending_.emplace_back(Command{CommandType::kStop, std::nullopt});
      }
      break;
    case CommandType::kStop:
      continue_from_stop();
      break;
    case CommandType::kKickoff:
    case CommandType::kPenalty:
      continue_from_prepare();
      break;
    default:
      break;
  }
}

bool GameController::ready_after_preparation(bool issues) {
  // GC createNextCommandContinueAction: ready once there were no issues for the preparation
  // time, at once after a placement that just succeeded.
  if (issues) {
    ready_since_.reset();
    return false;
  }
  if (!ready_since_) ready_since_ = time_;
  const bool recent_placement =
      placement_succeeded_time_ && time_ - *placement_succeeded_time_ < kRecentPlacement;
  const double ready_at = *ready_since_ + (recent_placement ? 0.0 : config_.preparation_time);
  return time_ >= ready_at;
}

void GameController::continue_from_stop() {
  const bool kickoff_or_penalty = next_command_ && (next_command_->type == CommandType::kKickoff ||
                                                    next_command_->type == CommandType::kPenalty);
  if (placement_pos_) {
    if (kickoff_or_penalty) {
      // The human referee places the ball for kickoffs and penalties (rules 5.2).
      referee_places_ball();
    } else if (placement_required_now()) {
      if (const auto team = placing_team()) {
        pending_.emplace_back(Command{CommandType::kBallPlacement, *team});
        return;
      }
      referee_places_ball();
    }
  }
  if (!next_command_) return;  // the GC waits for the operator
  const bool ready = ready_after_preparation(stop_issues());
  // Susano: do not wait for ever for robots that do not clear the ball (rules 5.1.2: the GC
  // waits up to 10 s).
  const bool timed_out = time_ - command_time_ >= config_.stop_timeout &&
                         !(placement_pos_ && placement_required_now() && !kickoff_or_penalty);
  if (ready || timed_out) pending_.emplace_back(*next_command_);
}

void GameController::continue_from_prepare() {
  const bool issues = command_.type == CommandType::kKickoff ? kickoff_issues() : penalty_issues();
  const bool ready = ready_after_preparation(issues);
  // Susano: after the preparation timeout the kick may be taken anyway.
  const bool timed_out = time_ - command_time_ >= config_.prepare_timeout;
  if (ready || timed_out) pending_.emplace_back(Command{CommandType::kNormalStart, std::nullopt});
}

bool GameController::stop_issues() const {
  // GC readyToContinueFromStop.
  const FieldGeometry& g = config_.geometry;
  for (const TeamColor team : kTeamColors) {
    const int on_field = static_cast<int>(std::count_if(
        robots_.begin(), robots_.end(), [&](const RobotState& r) { return r.id.team == team; }));
    if (on_field > team_state(team).max_allowed_bots) return true;
  }
  const double radius =
      config_.rules.stop_ball_distance + g.max_robot_radius - config_.distance_tolerance;
  const bool only_defenders =
      next_command_ && next_command_->type == CommandType::kDirect && next_command_->team;
  for (const RobotState& r : robots_) {
    // Before a free kick only the defenders must keep away, so that the kicker may wait next to
    // a placed ball.
    if (only_defenders && r.id.team == *next_command_->team) continue;
    if ((r.position - ball_.position).norm() < radius) return true;
  }
  if (placement_pos_ &&
      (ball_.position - *placement_pos_).norm() > config_.rules.placement_not_required_distance) {
    return true;
  }
  if (std::abs(ball_.position.x()) > g.half_length() ||
      std::abs(ball_.position.y()) > g.half_width()) {
    return true;
  }
  return ball_.velocity.norm() >= config_.ball_steady_speed;
}

bool GameController::kickoff_issues() const {
  // GC readyToContinueKickoff: ball in the centre circle, every robot in its own half.
  const FieldGeometry& g = config_.geometry;
  if (ball_.position.norm() > g.center_circle_radius) return true;
  const double r = g.max_robot_radius;
  for (const RobotState& robot : robots_) {
    const bool positive = (robot.id.team == TeamColor::kBlue) == blue_on_positive_half_;
    if (positive ? robot.position.x() < r : robot.position.x() > -r) return true;
  }
  return false;
}

bool GameController::penalty_issues() const {
  // GC readyToContinuePenalty: ball on the mark, keeper in its goal, everybody else 1 m behind
  // the ball but one attacker.
  if (!command_.team) return false;
  const FieldGeometry& g = config_.geometry;
  const TeamColor attacker = *command_.team;
  const TeamColor keeper_team = opponent(attacker);
  const Eigen::Vector2d mark = penalty_kick_position(attacker, blue_on_positive_half_, g);
  if ((ball_.position - mark).norm() > config_.rules.placement_tolerance) return true;
  const bool keeper_positive = (keeper_team == TeamColor::kBlue) == blue_on_positive_half_;
  const int goal_side = keeper_positive ? 1 : -1;
  const std::uint32_t keeper_id = team_state(keeper_team).goalkeeper;
  const RobotState* keeper = nullptr;
  for (const RobotState& r : robots_) {
    if (r.id == RobotId{keeper_team, keeper_id}) keeper = &r;
  }
  if (keeper == nullptr) return true;
  const Eigen::Vector2d goal = g.goal_center(goal_side);
  if (std::abs(keeper->position.x() - goal.x()) > g.max_robot_radius ||
      std::abs(keeper->position.y() - goal.y()) > g.goal_width / 2.0) {
    return true;
  }
  int attackers_in_front = 0;
  for (const RobotState& r : robots_) {
    if (&r == keeper) continue;
    const double behind = config_.rules.penalty_behind_distance;
    const bool is_behind = keeper_positive ? r.position.x() < ball_.position.x() - behind
                                           : r.position.x() > ball_.position.x() + behind;
    if (is_behind) continue;
    if (r.id.team == keeper_team || attackers_in_front >= 1) return true;
    ++attackers_in_front;
  }
  return false;
}

bool GameController::placement_required_now() const {
  // GC ballPlacementRequired.
  if (!placement_pos_) return false;
  if (next_command_ && (next_command_->type == CommandType::kKickoff ||
                        next_command_->type == CommandType::kPenalty)) {
    return false;
  }
  if (std::any_of(game_events_.begin(), game_events_.end(),
                  [](const GameEvent& e) { return e.type() == GameEvent::PLACEMENT_SUCCEEDED; })) {
    return false;
  }
  return placement_required(ball_, *placement_pos_, config_.geometry, config_.rules,
                            config_.ball_steady_speed);
}

bool GameController::placement_allowed(TeamColor team) const {
  const TeamState& t = team_state(team);
  return t.can_place_ball && !t.placement_failures_reached;
}

std::optional<TeamColor> GameController::placing_team() {
  // GC ballPlacementTeam.
  int failures = 0;
  std::optional<TeamColor> failed;
  for (const GameEvent& e : game_events_) {
    if (e.type() != GameEvent::PLACEMENT_FAILED) continue;
    ++failures;
    failed = event_team(e);
  }
  if (failures > 1) return std::nullopt;
  if (failures == 1) {
    if (failed && placement_allowed(opponent(*failed))) return opponent(*failed);
    return std::nullopt;
  }
  std::optional<TeamColor> in_favour = next_command_ ? next_command_->team : std::nullopt;
  if (!in_favour) {
    // Rules 5.2: a team drawn by chance; Susano alternates for determinism.
    if (!chosen_placing_team_) {
      chosen_placing_team_ = next_chosen_team_;
      next_chosen_team_ = opponent(next_chosen_team_);
    }
    in_favour = chosen_placing_team_;
  }
  if (placement_allowed(*in_favour)) return in_favour;
  if (placement_allowed(opponent(*in_favour))) return opponent(*in_favour);
  return std::nullopt;
}

void GameController::referee_places_ball() {
  // As ssl-simulation-controller places the ball for the human referee: after a short wait, again
  // when it is off the target.
  if (!placement_pos_) return;
  if (time_ - command_time_ < config_.auto_placement_delay) return;
  if (last_teleport_time_ && time_ - *last_teleport_time_ < config_.auto_placement_delay) return;
  const Eigen::Vector2d& target = *placement_pos_;
  if ((ball_.position - target).norm() <= config_.auto_placement_tolerance &&
      ball_.velocity.norm() < config_.ball_steady_speed && ball_.z <= 0.0) {
    return;
  }
  BallTeleport t;
  t.x = target.x();
  t.y = target.y();
  t.z = 0.0;
  t.vx = 0.0;
  t.vy = 0.0;
  t.vz = 0.0;
  t.teleport_safely = true;
  teleport_request_ = t;
  last_teleport_time_ = time_;
}

// ---- the message -------------------------------------------------------------------------------

void GameController::fill_team(Referee_TeamInfo* info, const TeamState& t) const {
  info->set_name(t.name);
  info->set_score(t.score);
  info->set_red_cards(t.red_cards);
  info->clear_yellow_card_times();
  for (const double left : t.yellow_cards) {
    if (left > 0.0) info->add_yellow_card_times(unsigned_microseconds(left));
  }
  info->set_yellow_cards(static_cast<std::uint32_t>(t.yellow_cards.size()));
  info->set_timeouts(t.timeouts_left);
  info->set_timeout_time(unsigned_microseconds(t.timeout_time_left));
  info->set_goalkeeper(t.goalkeeper);
  info->set_foul_counter(static_cast<std::uint32_t>(t.fouls.size()));
  info->set_ball_placement_failures(t.placement_failures);
  info->set_can_place_ball(t.can_place_ball);
  info->set_max_allowed_bots(static_cast<std::uint32_t>(std::max(t.max_allowed_bots, 0)));
  info->set_bot_substitution_intent(false);
  info->set_ball_placement_failures_reached(t.placement_failures_reached);
  info->set_bot_substitution_allowed(false);
}

void GameController::build_message() {
  Referee& m = message_;
  m.set_source_identifier(config_.source_identifier);
  m.set_match_type(config_.match_type);
  m.set_packet_timestamp(timestamp_us(time_));
  m.set_stage(stage_);
  m.set_stage_time_left(microseconds(stage_time_left_));
  m.set_command(to_proto(command_));
  m.set_command_counter(command_counter_);
  m.set_command_timestamp(command_timestamp_);
  fill_team(m.mutable_yellow(), team_state(TeamColor::kYellow));
  fill_team(m.mutable_blue(), team_state(TeamColor::kBlue));
  if (placement_pos_) {
    m.mutable_designated_position()->set_x(
        static_cast<float>(placement_pos_->x() * kMillimetresPerMetre));
    m.mutable_designated_position()->set_y(
        static_cast<float>(placement_pos_->y() * kMillimetresPerMetre));
  } else {
    m.clear_designated_position();
  }
  m.set_blue_team_on_positive_half(blue_on_positive_half_);
  if (next_command_) {
    m.set_next_command(to_proto(*next_command_));
  } else {
    m.clear_next_command();
  }
  if (game_events_changed_) {
    m.clear_game_events();
    for (const GameEvent& e : game_events_) *m.add_game_events() = e;
    game_events_changed_ = false;
  }
  m.set_current_action_time_remaining(microseconds(action_time_left_));
}

}  // namespace susano::sim
