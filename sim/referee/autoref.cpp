// Detectors of the automatic referee. Each follows a rule (cited) and the way the TIGERs and
// ER-Force autorefs judge it; ground truth replaces their filtered vision.
#include "sim/referee/autoref.h"

#include <algorithm>
#include <cmath>

#include "sim/referee/game_events.h"

namespace susano::sim {

namespace {

constexpr int kSlotsPerTeam = static_cast<int>(kMaxRobotId) + 1;
constexpr int kSlots = 2 * kSlotsPerTeam;
constexpr double kMicrosecondsPerSecond = 1e6;
/// A robot counts as partially inside a defense area only when it reaches this far over the
/// line [m] (TIGERs' partial touch margin of 20 mm), so that touching the line is no foul.
constexpr double kPartialInsideTolerance = 0.02;
/// A defender this close to an attacker [m] (beyond touching) is being pushed, and its touch in
/// the own defense area is not its fault (TIGERs: 10 mm).
constexpr double kPushedGap = 0.01;

int slot(RobotId id) {
  return static_cast<int>(id.team) * kSlotsPerTeam + static_cast<int>(std::min(id.id, kMaxRobotId));
}

int team_index(TeamColor team) {
  return static_cast<int>(team);
}

const RobotState* find_robot(std::span<const RobotState> robots, RobotId id) {
  for (const RobotState& r : robots) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

bool is_touch(const SimEvent& e) {
  return e.type == SimEventType::kTouch || e.type == SimEventType::kKick;
}

/// Signed distance [m] from `p` to the defense area on `side` (lines included): negative
/// inside.
double defense_area_distance(const FieldGeometry& g, int side, const Vec2& p) {
  const double half_line = g.line_thickness / 2.0;
  const double x0 = g.half_length() - g.defense_area_depth - half_line;
  const double x1 = g.half_length() + half_line;
  const double hw = g.defense_area_width / 2.0 + half_line;
  const Vec2 q(side * p.x(), p.y());
  const double dx = std::max(x0 - q.x(), q.x() - x1);
  const double dy = std::abs(q.y()) - hw;
  if (dx <= 0.0 && dy <= 0.0) return std::max(dx, dy);
  return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
}

/// Distance [m] from `p` to the segment from `a` to `b`.
double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace

AutoRef::AutoRef(const RefereeConfig& config)
    : config_(config),
      robot_radius_(config.geometry.max_robot_radius),
      stop_speed_reported_(kSlots, false),
      dribble_start_(kSlots),
      interference_since_(kSlots) {}

std::optional<RobotId> AutoRef::last_touch() const {
  if (!last_touch_) return std::nullopt;
  return last_touch_->robot;
}

bool AutoRef::enabled(GameEvent::Type type) const {
  const auto& off = config_.disabled_game_events;
  return std::find(off.begin(), off.end(), type) == off.end();
}

bool AutoRef::cooled_down(GameEvent::Type type, int key, double time) {
  const auto k = std::pair{static_cast<int>(type), key};
  const auto it = last_report_.find(k);
  if (it != last_report_.end() && time - it->second < config_.rules.foul_grace_period) {
    return false;
  }
  last_report_[k] = time;
  return true;
}

int AutoRef::own_side(TeamColor team, const AutorefView& view) const {
  const bool positive = (team == TeamColor::kBlue) == view.blue_on_positive_half;
  return positive ? 1 : -1;
}

void AutoRef::update(const AutorefView& view, const BallState& ball,
                     std::span<const RobotState> robots, std::span<const SimEvent> events,
                     std::vector<GameEvent>& out) {
  if (!phase_ || *phase_ != view.state.phase || command_counter_ != view.command_counter) {
    const GamePhase previous = phase_.value_or(view.state.phase);
    const bool phase_changed = !phase_ || *phase_ != view.state.phase;
    phase_ = view.state.phase;
    command_counter_ = view.command_counter;
    if (phase_changed) {
      on_phase_change(view, previous, ball);
    } else if (view.state.phase == GamePhase::kBallPlacement) {
      // A new placement command (the other team places now).
      on_phase_change(view, previous, ball);
    }
  }
  track_touches(ball, events);
  detect_ball_left_field(view, ball, robots, out);
  detect_stop_speed(view, robots, out);
  detect_defender_too_close(view, ball, robots, out);
  detect_defense_area_distance(view, ball, robots, out);
  detect_defense_area_touches(view, robots, events, out);
  detect_crashes(view, events, out);
  detect_kick_speed(view, events, out);
  detect_double_touch(view, ball, robots, events, out);
  detect_dribbling(view, ball, robots, out);
  detect_placement(view, ball, robots, out);
  std::erase_if(out, [this](const GameEvent& e) { return !enabled(e.type()); });
}

void AutoRef::on_phase_change(const AutorefView& view, GamePhase previous, const BallState& ball) {
  const GamePhase phase = view.state.phase;
  phase_start_ = view.time;
  const bool from_restart = previous == GamePhase::kKickoff || previous == GamePhase::kFreeKick;
  const bool restart = phase == GamePhase::kKickoff || phase == GamePhase::kFreeKick ||
                       phase == GamePhase::kPenalty ||
                       (phase == GamePhase::kRunning && !from_restart);
  if (restart) {
    // Heights count from the restart on (the ball was placed on the ground).
    max_height_since_team_touch_ = {ball.z, ball.z};
  }
  if (ball_may_be_played(phase)) {
    // The stoppage is over: stop speed violations count again in the next one (rules 8.4.3).
    std::fill(stop_speed_reported_.begin(), stop_speed_reported_.end(), false);
  }
  // Double touch (rules 8.2).
  if (phase == GamePhase::kKickoff || phase == GamePhase::kFreeKick) {
    kicker_.reset();
    kicker_separated_ = false;
    double_touch_armed_ = false;
    double_touch_reported_ = false;
  } else if (phase == GamePhase::kRunning && from_restart) {
    double_touch_armed_ = kicker_.has_value();
  } else {
    double_touch_armed_ = false;
  }
  std::fill(dribble_start_.begin(), dribble_start_.end(), std::nullopt);
  // Ball placement.
  placement_start_ = view.time;
  placement_start_ball_ = ball.position;
  placement_reported_ = false;
  std::fill(interference_since_.begin(), interference_since_.end(), std::nullopt);
}

void AutoRef::track_touches(const BallState& ball, std::span<const SimEvent> events) {
  for (const SimEvent& e : events) {
    if (!is_touch(e)) continue;
    const Touch touch{e.robot, e.time, e.position};
    last_touch_ = touch;
    last_team_touch_[team_index(e.robot.team)] = touch;
    max_height_since_team_touch_[team_index(e.robot.team)] = 0.0;
  }
  for (double& h : max_height_since_team_touch_) h = std::max(h, ball.z);
}

void AutoRef::detect_ball_left_field(const AutorefView& view, const BallState& ball,
                                     std::span<const RobotState> robots,
                                     std::vector<GameEvent>& out) {
  const FieldGeometry& g = config_.geometry;
  // Fully over the line: the lines belong to the field (rules 2.1.3, 6).
  const double x_line = g.half_length() + g.line_thickness / 2.0 + g.ball_radius;
  const double y_line = g.half_width() + g.line_thickness / 2.0 + g.ball_radius;
  const auto outside = [&](const Vec2& p) {
    return std::abs(p.x()) > x_line || std::abs(p.y()) > y_line;
  };
  const bool outside_now = outside(ball.position);
  const bool report = outside_now && !ball_outside_ && previous_ball_.has_value() &&
                      ball_may_be_played(view.state.phase);
  const BallState before = previous_ball_.value_or(ball);
  ball_outside_ = outside_now;
  previous_ball_ = ball;
  if (!report) return;

  // Where the ball crossed: the earlier of the goal line and touch line crossings.
  const Vec2 d = ball.position - before.position;
  double t_goal_line = 2.0, t_touch_line = 2.0;
  if (std::abs(ball.position.x()) > x_line && d.x() != 0.0) {
    t_goal_line = (std::copysign(x_line, ball.position.x()) - before.position.x()) / d.x();
  }
  if (std::abs(ball.position.y()) > y_line && d.y() != 0.0) {
    t_touch_line = (std::copysign(y_line, ball.position.y()) - before.position.y()) / d.y();
  }
  const bool over_goal_line = t_goal_line <= t_touch_line;
  const double t = std::clamp(over_goal_line ? t_goal_line : t_touch_line, 0.0, 1.0);
  const Vec2 location = before.position + t * d;
  const double z = before.z + t * (ball.z - before.z);

  const std::optional<RobotId> toucher = last_touch();
  const bool penalty = view.state.phase == GamePhase::kPenalty;
  const int side = location.x() > 0.0 ? 1 : -1;
  // Fully entered the goal between the posts and below the crossbar (rules 7).
  if (over_goal_line && std::abs(location.y()) < g.goal_width / 2.0 && z <= g.goal_height) {
    const TeamColor defending =
        own_side(TeamColor::kBlue, view) == side ? TeamColor::kBlue : TeamColor::kYellow;
    game_events::GoalInfo info;
    info.by_team = opponent(defending);
    info.location = location;
    if (last_touch_) {
      info.kicking_team = last_touch_->robot.team;
      info.kicking_bot = last_touch_->robot.id;
      info.kick_location = last_touch_->position;
    }
    // Penalty kicks have no height limit (rules 5.3.5).
    info.max_ball_height = penalty ? 0.0 : max_height_since_team_touch_[team_index(info.by_team)];
    info.num_robots_by_team = static_cast<std::uint32_t>(
        std::count_if(robots.begin(), robots.end(),
                      [&](const RobotState& r) { return r.id.team == info.by_team; }));
    if (const auto& touch = last_team_touch_[team_index(info.by_team)]) {
      info.last_touch_by_team =
          config_.epoch_us + static_cast<std::uint64_t>(
                                 std::llround(std::max(touch->time, 0.0) * kMicrosecondsPerSecond));
    }
    out.push_back(game_events::goal(GameEvent::POSSIBLE_GOAL, info));
    return;
  }
  if (penalty && view.state.team) {
    out.push_back(
        game_events::penalty_kick_failed(*view.state.team, location, "ball left the field"));
    return;
  }
  if (!over_goal_line) {
    out.push_back(
        game_events::ball_left_field(GameEvent::BALL_LEFT_FIELD_TOUCH_LINE, toucher, location));
    return;
  }
  // Aimless kick (rules 6.2.3, division B only): touched on the own half (not at the halfway
  // line, so never a kickoff), then over the opponent goal line without another touch.
  if (g.division == Division::kB && last_touch_) {
    const TeamColor team = last_touch_->robot.team;
    const int own = own_side(team, view);
    const bool from_own_half = own * last_touch_->position.x() > g.ball_radius;
    if (from_own_half && side == -own) {
      out.push_back(
          game_events::aimless_kick(team, last_touch_->robot.id, location, last_touch_->position));
      return;
    }
  }
  out.push_back(
      game_events::ball_left_field(GameEvent::BALL_LEFT_FIELD_GOAL_LINE, toucher, location));
}

void AutoRef::detect_stop_speed(const AutorefView& view, std::span<const RobotState> robots,
                                std::vector<GameEvent>& out) {
  // Rules 8.4.3 Robot Stop Speed: after a 2 s grace, once per robot and stoppage; a second
  // robot of the same team within the grace period does not count.
  if (view.state.phase != GamePhase::kStop) return;
  if (view.time - phase_start_ < config_.rules.foul_grace_period) return;
  for (const RobotState& r : robots) {
    const double speed = r.velocity.norm();
    if (speed <= config_.rules.stop_max_speed || stop_speed_reported_[slot(r.id)]) continue;
    if (!cooled_down(GameEvent::BOT_TOO_FAST_IN_STOP, team_index(r.id.team), view.time)) continue;
    stop_speed_reported_[slot(r.id)] = true;
    out.push_back(game_events::bot_too_fast_in_stop(r.id.team, r.id.id, r.position, speed));
  }
}

void AutoRef::detect_defender_too_close(const AutorefView& view, const BallState& ball,
                                        std::span<const RobotState> robots,
                                        std::vector<GameEvent>& out) {
  // Rules 8.4.3 Defender Too Close To Ball: during an opponent kickoff or free kick.
  const GamePhase phase = view.state.phase;
  if ((phase != GamePhase::kKickoff && phase != GamePhase::kFreeKick) || !view.state.team) return;
  const TeamColor defending = opponent(*view.state.team);
  const double limit =
      config_.rules.defender_ball_distance + robot_radius_ - config_.distance_tolerance;
  for (const RobotState& r : robots) {
    if (r.id.team != defending) continue;
    const double centre_distance = (r.position - ball.position).norm();
    if (centre_distance >= limit) continue;
    if (!cooled_down(GameEvent::DEFENDER_TOO_CLOSE_TO_KICK_POINT, team_index(defending),
                     view.time)) {
      return;
    }
    out.push_back(game_events::defender_too_close_to_kick_point(defending, r.id.id, r.position,
                                                                centre_distance - robot_radius_));
    return;
  }
}

void AutoRef::detect_defense_area_distance(const AutorefView& view, const BallState& ball,
                                           std::span<const RobotState> robots,
                                           std::vector<GameEvent>& out) {
  // Rules 8.4.1 Robot Too Close To Opponent Defense Area: during STOP and free kicks before the
  // ball is in play, after a 2 s grace.
  const GamePhase phase = view.state.phase;
  if (phase != GamePhase::kStop && phase != GamePhase::kFreeKick) return;
  if (view.time - phase_start_ < config_.rules.foul_grace_period) return;
  const double limit = config_.rules.defense_area_distance - config_.distance_tolerance;
  for (const RobotState& r : robots) {
    const int opponent_side = -own_side(r.id.team, view);
    const double distance =
        defense_area_distance(config_.geometry, opponent_side, r.position) - robot_radius_;
    if (distance >= limit) continue;
    if (!cooled_down(GameEvent::ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA, slot(r.id), view.time)) {
      continue;
    }
    out.push_back(game_events::attacker_too_close_to_defense_area(r.id.team, r.id.id, r.position,
                                                                  distance, ball.position));
    return;  // one stopping foul at a time
  }
}

void AutoRef::detect_defense_area_touches(const AutorefView& view,
                                          std::span<const RobotState> robots,
                                          std::span<const SimEvent> events,
                                          std::vector<GameEvent>& out) {
  if (!ball_may_be_played(view.state.phase)) return;
  // Two teams fighting for the ball push each other: no defense area foul (TIGERs).
  bool blue_touching = false, yellow_touching = false;
  for (const RobotState& r : robots) {
    if (!r.touching_ball) continue;
    (r.id.team == TeamColor::kBlue ? blue_touching : yellow_touching) = true;
  }
  if (blue_touching && yellow_touching) return;
  const FieldGeometry& g = config_.geometry;
  for (const SimEvent& e : events) {
    if (!is_touch(e)) continue;
    const RobotState* r = find_robot(robots, e.robot);
    if (r == nullptr) continue;
    const TeamColor team = r->id.team;
    const int own = own_side(team, view);
    // Rules 8.4.2: partially or fully inside the opponent defense area.
    const double to_opponent_area = defense_area_distance(g, -own, r->position);
    if (to_opponent_area < robot_radius_ - kPartialInsideTolerance) {
      if (cooled_down(GameEvent::ATTACKER_TOUCHED_BALL_IN_DEFENSE_AREA, slot(r->id), view.time)) {
        out.push_back(game_events::attacker_touched_ball_in_defense_area(
            team, r->id.id, r->position, robot_radius_ - to_opponent_area));
      }
      continue;
    }
    // Rules 8.4.1 Multiple Defenders: a robot other than the keeper entirely inside its own
    // defense area, unless an attacker pushes it.
    if (r->id.id == view.goalkeeper[team_index(team)]) continue;
    const double to_own_area = defense_area_distance(g, own, r->position);
    if (to_own_area > -robot_radius_) continue;
    const bool pushed = std::any_of(robots.begin(), robots.end(), [&](const RobotState& o) {
      return o.id.team != team &&
             (o.position - r->position).norm() <= 2.0 * robot_radius_ + kPushedGap;
    });
    if (pushed) continue;
    if (cooled_down(GameEvent::DEFENDER_IN_DEFENSE_AREA, slot(r->id), view.time)) {
      out.push_back(game_events::defender_in_defense_area(team, r->id.id, r->position,
                                                          robot_radius_ - to_own_area));
      return;  // a stopping foul
    }
  }
}

void AutoRef::detect_crashes(const AutorefView& view, std::span<const SimEvent> events,
                             std::vector<GameEvent>& out) {
  // Rules 8.4.2 Crashing: the relative speed along the centre line at the moment of collision
  // (from the simulator's contact) above 1.5 m/s is a foul of the faster robot; with speeds
  // differing by less than 0.3 m/s both are at fault.
  const GamePhase phase = view.state.phase;
  if (phase == GamePhase::kHalt || phase == GamePhase::kTimeout) return;
  for (const SimEvent& e : events) {
    if (e.type != SimEventType::kRobotCollision || e.robot.team == e.other.team) continue;
    const double crash_speed = e.robot_speed + e.other_speed;
    if (crash_speed <= config_.rules.crash_speed) continue;
    const int key =
        std::min(slot(e.robot), slot(e.other)) * kSlots + std::max(slot(e.robot), slot(e.other));
    const double diff = e.robot_speed - e.other_speed;
    if (std::abs(diff) < config_.rules.crash_drawn_speed_difference) {
      if (!cooled_down(GameEvent::BOT_CRASH_DRAWN, key, view.time)) continue;
      const RobotId yellow = e.robot.team == TeamColor::kYellow ? e.robot : e.other;
      const RobotId blue = e.robot.team == TeamColor::kBlue ? e.robot : e.other;
      out.push_back(game_events::bot_crash_drawn(yellow.id, blue.id, e.position, crash_speed,
                                                 std::abs(diff)));
      continue;
    }
    if (!cooled_down(GameEvent::BOT_CRASH_UNIQUE, key, view.time)) continue;
    const RobotId violator = diff > 0.0 ? e.robot : e.other;
    const RobotId victim = diff > 0.0 ? e.other : e.robot;
    out.push_back(game_events::bot_crash_unique(violator.team, violator.id, victim.id, e.position,
                                                crash_speed, std::abs(diff)));
  }
}

void AutoRef::detect_kick_speed(const AutorefView& view, std::span<const SimEvent> events,
                                std::vector<GameEvent>& out) {
  // Rules 8.4.2 Ball Speed: 6.5 m/s in 3D, measured right after the kick.
  if (!ball_may_be_played(view.state.phase)) return;
  for (const SimEvent& e : events) {
    if (e.type != SimEventType::kKick || e.speed <= config_.rules.max_ball_speed) continue;
    out.push_back(game_events::bot_kicked_ball_too_fast(e.robot.team, e.robot.id, e.position,
                                                        e.speed, e.kick_angle > 0.0));
  }
}

void AutoRef::detect_double_touch(const AutorefView& view, const BallState& ball,
                                  std::span<const RobotState> robots,
                                  std::span<const SimEvent> events, std::vector<GameEvent>& out) {
  // Rules 8.2: after a kickoff or free kick the kicker must not touch the ball again before
  // another robot did; staying in contact after the ball is in play counts too.
  const GamePhase phase = view.state.phase;
  if (phase == GamePhase::kKickoff || phase == GamePhase::kFreeKick) {
    for (const SimEvent& e : events) {
      if (is_touch(e) && !kicker_ && view.state.team && e.robot.team == *view.state.team) {
        kicker_ = e.robot;
      }
    }
    return;
  }
  if (phase != GamePhase::kRunning || !double_touch_armed_ || double_touch_reported_ || !kicker_) {
    return;
  }
  for (const SimEvent& e : events) {
    if (!is_touch(e)) continue;
    if (e.robot != *kicker_) {
      double_touch_armed_ = false;  // another robot touched the ball
      return;
    }
    if (kicker_separated_) {
      double_touch_reported_ = true;
      out.push_back(
          game_events::attacker_double_touched_ball(kicker_->team, kicker_->id, ball.position));
      return;
    }
  }
  const RobotState* kicker = find_robot(robots, *kicker_);
  if (kicker == nullptr || !kicker->touching_ball) {
    kicker_separated_ = true;
    return;
  }
  if (!kicker_separated_) {
    double_touch_reported_ = true;
    out.push_back(
        game_events::attacker_double_touched_ball(kicker_->team, kicker_->id, ball.position));
  }
}

void AutoRef::detect_dribbling(const AutorefView& view, const BallState& ball,
                               std::span<const RobotState> robots, std::vector<GameEvent>& out) {
  // Rules 8.4.1 Excessive Dribbling: contact from where it began for more than 1 m.
  if (!ball_may_be_played(view.state.phase)) return;
  std::array<bool, kSlots> touching{};
  for (const RobotState& r : robots) touching[slot(r.id)] = r.touching_ball;
  for (int s = 0; s < kSlots; ++s) {
    if (!touching[s]) dribble_start_[s].reset();
  }
  for (const RobotState& r : robots) {
    if (!r.touching_ball) continue;
    auto& start = dribble_start_[slot(r.id)];
    if (!start) {
      start = ball.position;
      continue;
    }
    if ((ball.position - *start).norm() <= config_.rules.max_dribbling_distance) continue;
    out.push_back(
        game_events::bot_dribbled_ball_too_far(r.id.team, r.id.id, *start, ball.position));
    start = ball.position;
    return;  // a stopping foul
  }
}

void AutoRef::detect_placement(const AutorefView& view, const BallState& ball,
                               std::span<const RobotState> robots, std::vector<GameEvent>& out) {
  if (view.state.phase != GamePhase::kBallPlacement || !view.state.team ||
      !view.placement_position) {
    return;
  }
  const RuleParams& rules = config_.rules;
  const TeamColor placing = *view.state.team;
  const Vec2& target = *view.placement_position;
  const double elapsed = view.time - placement_start_;

  // Rules 8.4.3 Ball Placement Interference: the other team keeps 0.5 from the line between
  // ball and target; more than 2 s inside is a foul.
  const double interference_limit = rules.placement_interference_distance + robot_radius_;
  for (const RobotState& r : robots) {
    auto& since = interference_since_[slot(r.id)];
    if (r.id.team == placing ||
        segment_distance(r.position, ball.position, target) >= interference_limit) {
      since.reset();
      continue;
    }
    if (!since) since = view.time;
    if (view.time - *since > rules.foul_grace_period) {
      since = view.time;
      out.push_back(game_events::bot_interfered_placement(r.id.team, r.id.id, r.position));
    }
  }

  // Rules 5.2: success when the ball is stationary within 0.15 of the target and robots keep
  // their distance (TIGERs also wait the 2 s minimum placement time).
  if (placement_reported_ || elapsed <= rules.placement_min_duration) return;
  const double remaining = (ball.position - target).norm();
  if (remaining > rules.placement_tolerance) return;
  if (ball.velocity.norm() >= config_.ball_stationary_speed) return;
  const bool own_free_kick = view.next_command && view.next_command->type == CommandType::kDirect &&
                             view.next_command->team == placing;
  const double keep = own_free_kick ? rules.placement_robot_distance_own_free_kick
                                    : rules.placement_robot_distance_other;
  for (const RobotState& r : robots) {
    if ((r.position - ball.position).norm() < keep + robot_radius_) return;
  }
  placement_reported_ = true;
  out.push_back(game_events::placement_succeeded(placing, elapsed, remaining,
                                                 (ball.position - placement_start_ball_).norm()));
}

}  // namespace susano::sim
