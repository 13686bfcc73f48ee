#include "ai_match.h"

#include <array>
#include <optional>
#include <sstream>
#include <string_view>

#include "sim/realism.h"
#include "sim/referee/game_events.h"

namespace susano::ai::testing {

namespace {
constexpr double kStopMaxSpeed = 1.5;      // [m/s] rules 5.1.1
constexpr double kStopBallDistance = 0.5;  // [m] rules 5.1.1, robot side to ball
/// [m] the referee's tolerance on distances (RefereeConfig::distance_tolerance is 0.05; this
/// judges tighter).
constexpr double kDistanceTolerance = 0.02;

constexpr std::array<std::string_view, 9> kAvoidable = {"ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA",
                                                        "BOT_TOO_FAST_IN_STOP",
                                                        "DEFENDER_TOO_CLOSE_TO_KICK_POINT",
                                                        "ATTACKER_TOUCHED_BALL_IN_DEFENSE_AREA",
                                                        "DEFENDER_IN_DEFENSE_AREA",
                                                        "BOT_CRASH_UNIQUE",
                                                        "BOT_INTERFERED_PLACEMENT",
                                                        "ATTACKER_DOUBLE_TOUCHED_BALL",
                                                        "BOT_KICKED_BALL_TOO_FAST"};

/// The robot a foul is against, for the fouls that name one.
std::optional<std::uint32_t> foul_bot(const GameEvent& e) {
  if (e.has_defender_too_close_to_kick_point())
    return e.defender_too_close_to_kick_point().by_bot();
  if (e.has_bot_interfered_placement()) return e.bot_interfered_placement().by_bot();
  if (e.has_bot_crash_unique()) return e.bot_crash_unique().violator();
  if (e.has_bot_too_fast_in_stop()) return e.bot_too_fast_in_stop().by_bot();
  if (e.has_attacker_too_close_to_defense_area()) {
    return e.attacker_too_close_to_defense_area().by_bot();
  }
  if (e.has_defender_in_defense_area()) return e.defender_in_defense_area().by_bot();
  if (e.has_attacker_double_touched_ball()) return e.attacker_double_touched_ball().by_bot();
  if (e.has_bot_kicked_ball_too_fast()) return e.bot_kicked_ball_too_fast().by_bot();
  return std::nullopt;
}

/// The tactic `id` runs in `a`, "?" when it has none.
std::string tactic_of(const Annotations& a, std::uint32_t id) {
  for (const RobotAnnotation& r : a.robots) {
    if (r.id == id) return r.tactic;
  }
  return "?";
}

}  // namespace

int RuleReport::avoidable_fouls() const {
  int n = 0;
  for (const std::string_view t : kAvoidable) {
    const auto it = fouls.find(std::string(t));
    if (it != fouls.end()) n += it->second;
  }
  return n;
}

std::string RuleReport::describe() const {
  std::ostringstream out;
  out << "fouls:";
  for (const auto& [k, v] : fouls) out << " " << k << "=" << v;
  out << "; halt moving ticks " << halt_moving << ", stop too fast ticks " << stop_too_fast
      << ", stop too close ticks " << stop_too_close << " (closest " << worst_stop_distance
      << " m, fastest " << worst_stop_speed << " m/s); placements " << placements_succeeded << "/"
      << placements << " (failed " << placements_failed << ", " << placements_off_carpet
      << " beyond the walls not counted); goals " << goals
      << "; rejected commands " << command_errors << " (" << first_command_error
      << "); unannotated ticks " << unannotated << "/" << ticks;
  if (!stop_too_close_tactics.empty()) {
    out << "; too close in STOP:";
    for (const auto& [k, v] : stop_too_close_tactics) out << " " << k << "=" << v;
  }
  for (const std::string& f : failed_placements) out << "; failed placement " << f;
  if (!foul_tactics.empty()) {
    out << "; fouls by tactic:";
    for (const auto& [k, v] : foul_tactics) out << " " << k << "=" << v;
  }
  return out.str();
}

void RuleObserver::on_tick(const sim::MatchTick& tick) {
  const Referee& ref = tick.referee;
  if (!started_ || ref.command_counter() != last_command_) {
    started_ = true;
    last_command_ = ref.command_counter();
    command_since_ = tick.time;
    const Referee_Command c = ref.command();
    if ((team_ == TeamColor::kBlue && c == Referee_Command_BALL_PLACEMENT_BLUE) ||
        (team_ == TeamColor::kYellow && c == Referee_Command_BALL_PLACEMENT_YELLOW)) {
      placement_from_ = tick.simulator.ball().position;
      placement_off_carpet_ =
          !tick.simulator.config().geometry.playing_area().contains(placement_from_);
      ++(placement_off_carpet_ ? report_.placements_off_carpet : report_.placements);
      placement_to_ = Vec2(ref.designated_position().x(), ref.designated_position().y()) / 1000.0;
    }
  }
  ++report_.ticks;
  const Annotations& a = tick.command(team_).annotations;
  int on_field = 0;
  for (const sim::RobotState& r : tick.simulator.robots()) on_field += r.id.team == team_;
  bool tactics = true;
  for (const RobotAnnotation& r : a.robots)
    tactics = tactics && !r.tactic.empty() && !r.play.empty();
  if (a.strategy.empty() || a.possession.empty() || !tactics) ++report_.unannotated;
  // A robot the tracker has not seen yet (the first ticks, one back from a card) has no plan.
  if (static_cast<int>(a.robots.size()) < on_field) ++report_.robots_unannotated;
  // The simulator names the robot's team ("command for yellow robot 5: ..."); errors that name
  // no robot count for both teams.
  const std::string_view own = team_ == TeamColor::kBlue ? "for blue " : "for yellow ";
  const std::string_view other = team_ == TeamColor::kBlue ? "for yellow " : "for blue ";
  for (const std::string& e : tick.command_errors) {
    if (e.find(other) != std::string::npos && e.find(own) == std::string::npos) continue;
    if (report_.command_errors++ == 0) report_.first_command_error = e;
  }
  for (const GameEvent& e : tick.game_events) {
    if (sim::event_team(e) != team_) continue;
    const std::string type = GameEvent_Type_Name(e.type());
    const bool placement_result =
        e.type() == GameEvent::PLACEMENT_SUCCEEDED || e.type() == GameEvent::PLACEMENT_FAILED;
    if (placement_result && placement_off_carpet_) {
      continue;
    } else if (e.type() == GameEvent::PLACEMENT_SUCCEEDED) {
      ++report_.placements_succeeded;
    } else if (e.type() == GameEvent::PLACEMENT_FAILED) {
      ++report_.placements_failed;
      std::ostringstream f;
      f.precision(3);
      f << "from (" << placement_from_.x() << ", " << placement_from_.y() << ") to ("
        << placement_to_.x() << ", " << placement_to_.y() << "), "
        << e.placement_failed().remaining_distance() << " m left";
      report_.failed_placements.push_back(f.str());
    } else if (e.type() == GameEvent::GOAL) {
      ++report_.goals;
    } else {
      ++report_.fouls[type];
      if (const std::optional<std::uint32_t> bot = foul_bot(e)) {
        ++report_.foul_tactics[type + " " + tactic_of(a, *bot)];
      }
    }
  }
  if (tick.time - command_since_ < kGrace) return;
  const Referee_Command c = ref.command();
  const bool halt = c == Referee_Command_HALT;
  const bool stop = c == Referee_Command_STOP;
  if (!halt && !stop) return;
  const Vec2 ball = tick.simulator.ball().position;
  bool moving = false, fast = false, close = false;
  for (const sim::RobotState& r : tick.simulator.robots()) {
    if (r.id.team != team_) continue;
    const double speed = r.velocity.norm();
    if (halt && speed > kHaltSpeed) moving = true;
    if (stop) {
      const double side = (r.position - ball).norm() - radius_;
      report_.worst_stop_distance = std::min(report_.worst_stop_distance, side);
      report_.worst_stop_speed = std::max(report_.worst_stop_speed, speed);
      if (speed > kStopMaxSpeed) fast = true;
      if (side < kStopBallDistance - kDistanceTolerance) {
        if (!close) ++report_.stop_too_close_tactics[tactic_of(a, r.id.id)];
        close = true;
      }
    }
  }
  report_.halt_moving += moving;
  report_.stop_too_fast += fast;
  report_.stop_too_close += close;
}

sim::MatchConfig ai_match_config(Division division, double duration, std::uint64_t seed) {
  sim::MatchConfig config = sim::MatchConfig::for_division(division);
  config.referee.automatic_ball_placement = false;  // --ball-placement teams
  config.duration = duration;
  config.realism = *sim::realism_preset("realistic");
  config.seed = seed;
  return config;
}

}  // namespace susano::ai::testing
