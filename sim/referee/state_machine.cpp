// The referee engine's state machine: commands, stages and game events change the game as
// ssl-game-controller's statemachine changes it (processChange*), breadth first.
#include <algorithm>
#include <string>

#include "common/geometry.h"
#include "sim/referee/ball_placement.h"
#include "sim/referee/game_event_rules.h"
#include "sim/referee/game_events.h"
#include "sim/referee/referee_engine.h"
#include "sim/referee/stage_rules.h"

namespace susano::sim {

namespace {

/// Origin of the game events the engine creates itself (GameEvent.origin).
constexpr const char* kEngineOrigin = "Engine";

}  // namespace

void RefereeEngine::apply_changes() {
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

void RefereeEngine::apply_command(const Command& c) {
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

void RefereeEngine::change_stage(Referee_Stage stage) {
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
    placement_pos_ = Vec2::Zero();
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

std::optional<Command> RefereeEngine::next_command_for_event(const GameEvent& e) const {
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

void RefereeEngine::judge_possible_goal(const GameEvent& possible) {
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

void RefereeEngine::apply_event(GameEvent e) {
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
    const bool ball_left =
        std::any_of(game_events_.begin(), game_events_.end(),
                    [](const GameEvent& g) { return counts_as_ball_left_field(g.type()); });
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

void RefereeEngine::add_yellow_card(TeamColor team) {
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

void RefereeEngine::update_max_bots() {
  for (TeamState& t : teams_) {
    const int active = static_cast<int>(std::count_if(t.yellow_cards.begin(), t.yellow_cards.end(),
                                                      [](double l) { return l > 0.0; }));
    t.max_allowed_bots =
        config_.geometry.max_robots_per_team - active - static_cast<int>(t.red_cards);
  }
}

}  // namespace susano::sim
