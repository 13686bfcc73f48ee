// Continuation: when the stopped game goes on by itself, as ssl-game-controller's engine decides
// it (ready after the preparation time, ball placement by a team or by the referee, timeouts).
#include <algorithm>
#include <cmath>

#include "common/geometry.h"
#include "sim/referee/ball_placement.h"
#include "sim/referee/game_events.h"
#include "sim/referee/referee_engine.h"
#include "sim/referee/stage_rules.h"

namespace susano::sim {

namespace {

/// The game continues right away after a placement that succeeded this recently [s]
/// (GC placementSucceededRecently).
constexpr double kRecentPlacement = 1.0;

}  // namespace

void RefereeEngine::continue_game() {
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

bool RefereeEngine::ready_after_preparation(bool issues) {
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

void RefereeEngine::continue_from_stop() {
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

void RefereeEngine::continue_from_prepare() {
  const bool issues = command_.type == CommandType::kKickoff ? kickoff_issues() : penalty_issues();
  const bool ready = ready_after_preparation(issues);
  // Susano: after the preparation timeout the kick may be taken anyway.
  const bool timed_out = time_ - command_time_ >= config_.prepare_timeout;
  if (ready || timed_out) pending_.emplace_back(Command{CommandType::kNormalStart, std::nullopt});
}

bool RefereeEngine::stop_issues() const {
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

bool RefereeEngine::kickoff_issues() const {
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

bool RefereeEngine::penalty_issues() const {
  // GC readyToContinuePenalty: ball on the mark, keeper in its goal, everybody else 1 m behind
  // the ball but one attacker.
  if (!command_.team) return false;
  const FieldGeometry& g = config_.geometry;
  const TeamColor attacker = *command_.team;
  const TeamColor keeper_team = opponent(attacker);
  const Vec2 mark = penalty_kick_position(attacker, blue_on_positive_half_, g);
  if ((ball_.position - mark).norm() > config_.rules.placement_tolerance) return true;
  const bool keeper_positive = (keeper_team == TeamColor::kBlue) == blue_on_positive_half_;
  const int goal_side = keeper_positive ? 1 : -1;
  const std::uint32_t keeper_id = team_state(keeper_team).goalkeeper;
  const RobotState* keeper = nullptr;
  for (const RobotState& r : robots_) {
    if (r.id == RobotId{keeper_team, keeper_id}) keeper = &r;
  }
  if (keeper == nullptr) return true;
  const Vec2 goal = g.goal_center(goal_side);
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

bool RefereeEngine::placement_required_now() const {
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

bool RefereeEngine::placement_allowed(TeamColor team) const {
  const TeamState& t = team_state(team);
  return t.can_place_ball && !t.placement_failures_reached;
}

std::optional<TeamColor> RefereeEngine::placing_team() {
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

void RefereeEngine::referee_places_ball() {
  // As ssl-simulation-controller places the ball for the human referee: after a short wait, again
  // when it is off the target.
  if (!placement_pos_) return;
  if (time_ - command_time_ < config_.auto_placement_delay) return;
  if (last_teleport_time_ && time_ - *last_teleport_time_ < config_.auto_placement_delay) return;
  const Vec2& target = *placement_pos_;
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

}  // namespace susano::sim
