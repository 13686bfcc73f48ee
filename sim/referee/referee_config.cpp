// Division presets of the referee parameters and their validation.
#include "sim/referee/referee_config.h"

#include <cmath>
#include <utility>

#include "common/number_checks.h"

namespace susano::sim {

namespace {

// Division A is faster than B (rules 5.4, 8.1, 8.4.1 Keeper Held Ball) [s].
constexpr double kDivAFreeKickTimeout = 5.0;
constexpr double kDivANoProgressTimeout = 5.0;
constexpr double kDivAKeeperHeldBallTimeout = 5.0;
constexpr double kDivBFreeKickTimeout = 10.0;
constexpr double kDivBNoProgressTimeout = 10.0;
constexpr double kDivBKeeperHeldBallTimeout = 10.0;

// The largest turn of the ball's direction [degree].
constexpr double kMaxTurn = 180.0;

}  // namespace

RuleParams RuleParams::for_division(Division division) {
  RuleParams r;
  const bool a = division == Division::kA;
  r.free_kick_timeout = a ? kDivAFreeKickTimeout : kDivBFreeKickTimeout;
  r.no_progress_timeout = a ? kDivANoProgressTimeout : kDivBNoProgressTimeout;
  r.keeper_held_ball_timeout = a ? kDivAKeeperHeldBallTimeout : kDivBKeeperHeldBallTimeout;
  return r;
}

RefereeConfig RefereeConfig::for_division(Division division) {
  RefereeConfig c;
  c.geometry = FieldGeometry::for_division(division);
  c.rules = RuleParams::for_division(division);
  // Rules 5.2: ball placement by the teams is mandatory in division A and optional in B.
  c.automatic_ball_placement = division == Division::kB;
  return c;
}

std::optional<std::string> RefereeConfig::validate() const {
  const RuleParams& r = rules;
  const std::pair<const char*, double> positives[] = {
      {"half_duration", half_duration},
      {"half_time_duration", half_time_duration},
      {"extra_time_break_duration", extra_time_break_duration},
      {"extra_half_duration", extra_half_duration},
      {"extra_half_time_duration", extra_half_time_duration},
      {"shootout_break_duration", shootout_break_duration},
      {"not_ready_timeout", not_ready_timeout},
      {"max_placement_time", max_placement_time},
      {"penalty_save_window", penalty_save_window},
      {"rules.stop_max_speed", r.stop_max_speed},
      {"rules.placement_time", r.placement_time},
      {"rules.placement_tolerance", r.placement_tolerance},
      {"rules.ball_in_play_distance", r.ball_in_play_distance},
      {"rules.kickoff_timeout", r.kickoff_timeout},
      {"rules.free_kick_timeout", r.free_kick_timeout},
      {"rules.penalty_timeout", r.penalty_timeout},
      {"rules.no_progress_timeout", r.no_progress_timeout},
      {"rules.keeper_held_ball_timeout", r.keeper_held_ball_timeout},
      {"rules.max_ball_speed", r.max_ball_speed},
      {"rules.crash_speed", r.crash_speed},
      {"rules.yellow_card_duration", r.yellow_card_duration},
      {"ball_steady_speed", ball_steady_speed},
      {"ball_stationary_speed", ball_stationary_speed},
      {"no_progress_tolerance", no_progress_tolerance},
  };
  for (const auto& [name, value] : positives) {
    if (auto problem = positive_problem(name, value)) return problem;
  }
  const std::pair<const char*, double> non_negatives[] = {
      {"rules.stop_ball_distance", r.stop_ball_distance},
      {"rules.foul_grace_period", r.foul_grace_period},
      {"rules.placement_time_top_up", r.placement_time_top_up},
      {"rules.placement_min_duration", r.placement_min_duration},
      {"rules.defender_ball_distance", r.defender_ball_distance},
      {"rules.free_kick_line_offset", r.free_kick_line_offset},
      {"rules.free_kick_defense_area_offset", r.free_kick_defense_area_offset},
      {"rules.timeout_time", r.timeout_time},
      {"preparation_time", preparation_time},
      {"extra_time_timeout_time", extra_time_timeout_time},
      {"ball_stopped_speed", ball_stopped_speed},
      {"halt_resume_delay", halt_resume_delay},
      {"distance_tolerance", distance_tolerance},
      {"auto_placement_delay", auto_placement_delay},
      {"auto_placement_tolerance", auto_placement_tolerance},
  };
  for (const auto& [name, value] : non_negatives) {
    if (auto problem = non_negative_problem(name, value)) return problem;
  }
  if (r.fouls_per_yellow_card < 1) return std::string("rules.fouls_per_yellow_card must be >= 1");
  if (!(r.penalty_save_turn > 0.0 && r.penalty_save_turn <= kMaxTurn)) {
    return "rules.penalty_save_turn must be in (0, 180] degrees, got " +
           number_text(r.penalty_save_turn);
  }
  if (shootout_attempts < 1) return std::string("shootout_attempts must be >= 1");
  if (r.placement_failures_limit < 1) {
    return std::string("rules.placement_failures_limit must be >= 1");
  }
  if (const auto problem = field_geometry_problem(geometry))
    return "geometry." + to_string(*problem);
  for (const TeamColor color : kTeamColors) {
    if (team(color).goalkeeper > kMaxRobotId) {
      return "teams." + std::string(to_string(color)) + ".goalkeeper must be at most " +
             std::to_string(kMaxRobotId) + ", got " + std::to_string(team(color).goalkeeper);
    }
  }
  return std::nullopt;
}

}  // namespace susano::sim
