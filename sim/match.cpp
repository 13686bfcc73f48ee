#include "sim/match.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/geometry.h"
#include "common/number_checks.h"
#include "sim/camera.h"
#include "sim/referee/game_events.h"
#include "sim/referee/stage_rules.h"

namespace susano::sim {

namespace {

// Robots line up this far [m] from the halfway line before the first kickoff...
constexpr double kKickoffLineGap = 0.35;
// ... and this far apart [m].
constexpr double kKickoffSpacing = 0.45;
// The keeper starts this far [m] in front of its goal line.
constexpr double kKeeperStartDepth = 0.15;
// A robot coming back after a card enters here: this far [m] from the halfway line, in its own
// half, and this far inside the touch line.
constexpr double kReentryFromHalfway = 0.5;
constexpr double kReentryInsideTouchLine = 0.15;
// When that spot is taken, the robot enters at the next free one this far [m] along the touch
// line, away from the halfway line, then row after row this far further inside the field.
constexpr double kReentryStep = 0.25;
// A robot enters only where it keeps this gap [m] to every other robot and to the ball.
constexpr double kReentryClearance = 0.05;

// The spot nearest the halfway line, along the touch line of the own half, where a robot of
// `radius` [m] fits: clear of every robot on the field and of the ball; nullopt if none fits.
std::optional<Vec2> free_reentry_spot(const FieldGeometry& g, int side, double radius,
                                      std::span<const RobotState> robots, const BallState& ball) {
  const auto fits = [&](const Vec2& p) {
    for (const RobotState& r : robots) {
      if ((r.position - p).norm() < radius + g.max_robot_radius + kReentryClearance) return false;
    }
    return (ball.position - p).norm() >= radius + g.ball_radius + kReentryClearance;
  };
  const double y0 = -(g.half_width() - kReentryInsideTouchLine);
  for (double y = y0; y < g.half_width() - radius; y += kReentryStep) {
    for (double x = kReentryFromHalfway; x < g.half_length() - radius; x += kReentryStep) {
      const Vec2 p(side * x, y);
      if (fits(p)) return p;
    }
  }
  return std::nullopt;
}

// The default camera layout with the realism's overlap: each camera reports camera_overlap past
// each border, so two cameras share a strip twice that wide.
CameraLayout camera_layout(const VisionRealism& realism) {
  CameraLayout layout;
  layout.overlap = 2.0 * realism.camera_overlap;
  return layout;
}

void fold_hash(std::uint64_t& hash, std::uint64_t value) {
  constexpr std::uint64_t kMix = 0x9e3779b97f4a7c15ull;
  hash ^= value + kMix + (hash << 6) + (hash >> 2);
}

}  // namespace

MatchConfig MatchConfig::for_division(Division division) {
  MatchConfig config;
  config.sim = SimConfig::for_division(division);
  config.referee = RefereeConfig::for_division(division);
  config.referee.geometry = config.sim.geometry;
  return config;
}

std::optional<std::string> MatchConfig::validate() const {
  if (auto problem = sim.validate()) return problem;
  if (steps_per_tick < 1) return std::string("steps_per_tick must be at least 1");
  if (auto problem = positive_problem("duration", duration)) return problem;
  if (robots_per_team > static_cast<int>(kRobotIdsPerTeam) || robots_per_team < -1) {
    return "robots_per_team must be between 0 and " + std::to_string(kRobotIdsPerTeam);
  }
  if (auto problem = realism_problem(realism)) return problem;
  return std::nullopt;
}

Match::Match(MatchConfig config, Controller& blue, Controller& yellow)
    : config_([&] {
        if (auto problem = config.validate()) throw std::invalid_argument("match: " + *problem);
        config.referee.geometry = config.sim.geometry;
        return config;
      }()),
      simulator_(config_.sim, config_.realism.robot, config_.seed),
      radio_(config_.realism.radio, config_.seed),
      vision_(default_cameras(config_.sim.geometry, config_.sim.geometry.division,
                              camera_layout(config_.realism.vision)),
              config_.realism.vision, config_.sim.geometry, config_.sim.ball_model, config_.seed,
              VisionOptions{config_.sim.robot_specs}),
      referee_(config_.referee),
      blue_(blue),
      yellow_(yellow) {
  tick_events_.reserve(256);
  blue_on_positive_half_ = config_.referee.blue_on_positive_half;
  place_robots_for_kickoff();
}

void Match::handle_robots() {
  // What robot handlers do on a real field, and ssl-simulation-controller in simulation.
  const Referee& message = referee_.message();

  // Sides switched at half time: carry every robot to the mirrored spot on the other half.
  if (message.blue_team_on_positive_half() != blue_on_positive_half_) {
    blue_on_positive_half_ = message.blue_team_on_positive_half();
    for (const RobotState& r :
         std::vector<RobotState>(simulator_.robots().begin(), simulator_.robots().end())) {
      RobotTeleport t;
      t.id = r.id;
      t.x = -r.position.x();
      t.y = -r.position.y();
      t.orientation = normalize_angle(r.orientation + kPi);
      if (auto error = simulator_.teleport_robot(t)) command_errors_.push_back(error->message);
    }
  }

  // Cards: take robots off while a team has more than it may, bring them back in a stoppage.
  const bool stoppage =
      message.command() == Referee_Command_STOP || message.command() == Referee_Command_HALT;
  for (TeamColor team : kTeamColors) {
    const Referee_TeamInfo& info = team == TeamColor::kBlue ? message.blue() : message.yellow();
    if (!info.has_max_allowed_bots()) continue;
    const auto allowed = static_cast<int>(info.max_allowed_bots());
    int present = 0;
    std::optional<RobotId> last_field_robot;
    std::optional<RobotId> keeper;
    for (const RobotState& r : simulator_.robots()) {
      if (r.id.team != team) continue;
      ++present;
      (r.id.id != info.goalkeeper() ? last_field_robot : keeper) = r.id;
    }
    // The keeper leaves last, when no other robot is left to take off.
    const std::optional<RobotId> leaving = last_field_robot ? last_field_robot : keeper;
    if (present > allowed && leaving) {
      RobotTeleport off;
      off.id = *leaving;
      off.present = false;
      (void)simulator_.teleport_robot(off);
      sent_off_.push_back(*leaving);
      continue;
    }
    if (present < allowed && stoppage) {
      const auto back = std::find_if(sent_off_.begin(), sent_off_.end(),
                                     [team](const RobotId& id) { return id.team == team; });
      if (back == sent_off_.end()) continue;
      const FieldGeometry& g = config_.sim.geometry;
      const bool blue = team == TeamColor::kBlue;
      const int side = blue == blue_on_positive_half_ ? 1 : -1;
      const auto spot = free_reentry_spot(g, side, config_.sim.specs(team).radius,
                                          simulator_.robots(), simulator_.ball());
      if (!spot) continue;  // the next stoppage tick may find room
      RobotTeleport on;
      on.id = *back;
      on.present = true;
      on.x = spot->x();
      on.y = spot->y();
      on.orientation = kPi / 2.0;
      if (auto error = simulator_.teleport_robot(on)) command_errors_.push_back(error->message);
      sent_off_.erase(back);
    }
  }
}

void Match::place_robots_for_kickoff() {
  const FieldGeometry& g = config_.sim.geometry;
  const int count = config_.robots_per_team < 0 ? g.max_robots_per_team : config_.robots_per_team;
  for (TeamColor team : kTeamColors) {
    const bool blue = team == TeamColor::kBlue;
    const int side = (blue == config_.referee.blue_on_positive_half) ? 1 : -1;
    const std::uint32_t keeper = config_.referee.teams[static_cast<int>(team)].goalkeeper;
    int placed = 0;
    int field_robots = 0;
    for (std::uint32_t id = 0; id <= kMaxRobotId && placed < count; ++id) {
      RobotTeleport t;
      t.id = {team, id};
      t.present = true;
      t.orientation = side > 0 ? kPi : 0.0;
      if (id == keeper) {
        t.x = side * (g.half_length() - kKeeperStartDepth);
        t.y = 0.0;
      } else {
        // Rows parallel to the halfway line, filling the own half from the middle outwards.
        const int slot = field_robots++;
        const int per_row = std::max(1, static_cast<int>(g.field_width / kKickoffSpacing) - 2);
        const int row = slot / per_row;
        const int column = slot % per_row;
        const double offset = ((column + 1) / 2) * kKickoffSpacing * (column % 2 ? 1.0 : -1.0);
        t.x = side * (kKickoffLineGap + g.center_circle_radius + row * kKickoffSpacing);
        t.y = std::clamp(offset, -g.half_width() + g.max_robot_radius,
                         g.half_width() - g.max_robot_radius);
      }
      if (auto error = simulator_.teleport_robot(t)) throw std::logic_error(error->message);
      ++placed;
    }
  }
}

bool Match::finished() const {
  return ended_ || simulator_.time() >= config_.duration - 1e-9 ||
         referee_.message().stage() == Referee_Stage_POST_GAME;
}

void Match::build_observation(TeamColor team, Observation& observation) const {
  observation.own_color = team;
  const bool blue_positive = referee_.message().blue_team_on_positive_half();
  observation.own_goal_on_positive_x = team == TeamColor::kBlue ? blue_positive : !blue_positive;
  const std::span<const RobotFeedback> reports = radio_.feedback(team);
  observation.feedback.assign(reports.begin(), reports.end());
}

void Match::apply_commands(TeamColor team, const TeamCommand& command) {
  // Through the radio: without delay or loss each command reaches its robot at once.
  radio_.send(team, command.robots, simulator_.time(), simulator_, command_errors_);
}

void Match::collect_radio_events() {
  for (const SimEvent& event : radio_.events()) {
    tick_events_.push_back(event);
    summary_.commands_lost += event.type == SimEventType::kCommandLost;
  }
  radio_.clear_events();
  summary_.responses_lost = radio_.responses_lost();
}

bool Match::tick() {
  if (finished()) return false;

  tick_events_.clear();
  // Errors of the previous tick were reported with it; delayed commands add theirs below.
  command_errors_.clear();
  for (int i = 0; i < config_.steps_per_tick; ++i) {
    radio_.deliver(simulator_.time(), simulator_, command_errors_);
    simulator_.step();
    const auto events = simulator_.events();
    tick_events_.insert(tick_events_.end(), events.begin(), events.end());
    simulator_.clear_events();
  }
  const double t = simulator_.time();
  const BallState ball = simulator_.ball();
  const auto robots = simulator_.robots();

  referee_.update(t, ball, robots, tick_events_);
  while (auto teleport = referee_.take_teleport_request()) {
    if (auto error = simulator_.teleport_ball(*teleport)) command_errors_.push_back(error->message);
  }
  handle_robots();

  vision_.capture(t, simulator_.ball(), simulator_.robots());
  delivered_.clear();
  vision_.deliver(t, delivered_);

  // One observation for both teams: only the colour and side differ.
  observation_.time = t;
  observation_.geometry_is_new = false;
  std::size_t frames = 0;
  for (const SSL_WrapperPacket& packet : delivered_.packets()) {
    if (packet.has_detection()) ++frames;
  }
  if (observation_.detections.size() < frames) observation_.detections.resize(frames);
  observation_.detections.resize(frames);
  std::size_t next = 0;
  for (const SSL_WrapperPacket& packet : delivered_.packets()) {
    if (packet.has_detection()) observation_.detections[next++].CopyFrom(packet.detection());
    if (packet.has_geometry()) {
      if (!observation_.geometry) observation_.geometry.emplace();
      observation_.geometry->CopyFrom(packet.geometry());
      observation_.geometry_is_new = true;
    }
  }
  if (!observation_.referee) observation_.referee.emplace();
  observation_.referee->CopyFrom(referee_.message());

  blue_command_.clear();
  yellow_command_.clear();
  build_observation(TeamColor::kBlue, observation_);
  blue_.tick(observation_, blue_command_);
  build_observation(TeamColor::kYellow, observation_);
  yellow_.tick(observation_, yellow_command_);
  radio_.clear_feedback();
  apply_commands(TeamColor::kBlue, blue_command_);
  apply_commands(TeamColor::kYellow, yellow_command_);
  collect_radio_events();

  update_summary();
  const bool new_command = last_command_counter_ != referee_.message().command_counter();
  last_command_counter_ = referee_.message().command_counter();
  const MatchTick tick{t,
                       simulator_,
                       tick_events_,
                       referee_.message(),
                       referee_.new_game_events(),
                       delivered_.packets(),
                       blue_command_,
                       yellow_command_,
                       command_errors_,
                       new_command};
  for (MatchObserver* observer : observers_) observer->on_tick(tick);

  if (finished() && !ended_) {
    ended_ = true;
    for (MatchObserver* observer : observers_) observer->on_end();
  }
  return !ended_;
}

void Match::update_summary() {
  const Referee& message = referee_.message();
  const double t = simulator_.time();
  summary_.blue_score = message.blue().score();
  summary_.yellow_score = message.yellow().score();
  summary_.final_stage = Referee_Stage_Name(message.stage());
  summary_.sim_seconds = t;
  ++summary_.ticks;
  for (const GameEvent& event : referee_.new_game_events()) {
    ++summary_.events[GameEvent_Type_Name(event.type())];
    if (event.type() == GameEvent::UNSPORTING_BEHAVIOR_MINOR) {
      const auto team = event_team(event);
      char when[32];
      std::snprintf(when, sizeof when, "%.1f s ", t);
      summary_.not_ready.push_back(when + std::string(team ? to_string(*team) : "unknown") + ": " +
                                   event.unsporting_behavior_minor().reason());
    }
    if (event.type() == GameEvent::GOAL && message.stage() == Referee_Stage_PENALTY_SHOOTOUT) {
      const auto team = event_team(event);
      if (team == TeamColor::kBlue) ++summary_.blue_shootout_goals;
      if (team == TeamColor::kYellow) ++summary_.yellow_shootout_goals;
    }
  }
  summary_.shootout |= message.stage() == Referee_Stage_PENALTY_SHOOTOUT;
  // How long the game stays stopped in one command (the HALT of a break is the break).
  const std::uint32_t counter = message.command_counter();
  if (timed_command_counter_ != counter || finished()) {
    if (timed_command_counter_ && timed_command_is_stoppage_ &&
        t - timed_command_start_ > summary_.longest_stoppage) {
      summary_.longest_stoppage = t - timed_command_start_;
      summary_.longest_stoppage_command = Referee_Command_Name(timed_command_);
    }
    if (timed_command_counter_ != counter) {
      const Referee_Command c = message.command();
      const Referee_Stage stage = message.stage();
      const bool running = c == Referee_Command_NORMAL_START || c == Referee_Command_FORCE_START ||
                           c == Referee_Command_DIRECT_FREE_BLUE ||
                           c == Referee_Command_DIRECT_FREE_YELLOW;
      const bool break_halt = c == Referee_Command_HALT && is_paused_stage(stage);
      timed_command_counter_ = counter;
      timed_command_start_ = t;
      timed_command_ = c;
      timed_command_is_stoppage_ = !running && !break_halt && stage != Referee_Stage_POST_GAME;
    }
  }
  // How long a half or a break goes on after its clock ran out.
  const Referee_Stage stage = message.stage();
  if (stage != stage_clock_stage_) {
    stage_clock_stage_ = stage;
    stage_clock_out_since_.reset();
  }
  const bool timed_stage = is_playing_stage(stage) || is_paused_stage(stage);
  if (timed_stage && message.stage_time_left() <= 0) {
    if (!stage_clock_out_since_) stage_clock_out_since_ = t;
    summary_.longest_stage_overrun =
        std::max(summary_.longest_stage_overrun, t - *stage_clock_out_since_);
  }
  for (const SimEvent& event : tick_events_) {
    summary_.kicks += event.type == SimEventType::kKick;
    summary_.touches += event.type == SimEventType::kTouch;
  }
  summary_.command_errors += static_cast<int>(command_errors_.size());
  fold_hash(summary_.trace_hash, simulator_.state_hash());
}

MatchSummary Match::run() {
  while (tick()) {
  }
  return summary_;
}

}  // namespace susano::sim
