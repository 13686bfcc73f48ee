// Division presets of the referee parameters and their validation.
#include "sim/referee/referee_config.h"

#include <cmath>
#include <utility>

namespace susano::sim {

namespace {

// Division A is faster than B (rules 5.4, 8.1, 8.4.1 Keeper Held Ball) [s].
constexpr double kDivAFreeKickTimeout = 5.0;
constexpr double kDivANoProgressTimeout = 5.0;
constexpr double kDivAKeeperHeldBallTimeout = 5.0;
constexpr double kDivBFreeKickTimeout = 10.0;
constexpr double kDivBNoProgressTimeout = 10.0;
constexpr double kDivBKeeperHeldBallTimeout = 10.0;

bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}
bool non_negative(double v) {
  return std::isfinite(v) && v >= 0.0;
}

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
  return c;
}

std::optional<std::string> RefereeConfig::validate() const {
  const RuleParams& r = rules;
  const std::pair<const char*, double> positives[] = {
      {"half_duration", half_duration},
      {"half_time_duration", half_time_duration},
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
      {"geometry.field_length", geometry.field_length},
      {"geometry.field_width", geometry.field_width},
  };
  for (const auto& [name, value] : positives) {
    if (!positive(value)) {
      return std::string(name) + " must be positive and finite, got " + std::to_string(value);
    }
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
      {"prepare_timeout", prepare_timeout},
      {"stop_timeout", stop_timeout},
      {"halt_resume_delay", halt_resume_delay},
      {"distance_tolerance", distance_tolerance},
      {"auto_placement_delay", auto_placement_delay},
      {"auto_placement_tolerance", auto_placement_tolerance},
  };
  for (const auto& [name, value] : non_negatives) {
    if (!non_negative(value)) {
      return std::string(name) + " must be non-negative and finite, got " + std::to_string(value);
    }
  }
  if (r.fouls_per_yellow_card < 1) return std::string("rules.fouls_per_yellow_card must be >= 1");
  if (r.placement_failures_limit < 1) {
    return std::string("rules.placement_failures_limit must be >= 1");
  }
  if (geometry.max_robots_per_team < 1) {
    return std::string("geometry.max_robots_per_team must be >= 1");
  }
  for (const TeamColor color : kTeamColors) {
    if (team(color).goalkeeper > kMaxRobotId) {
      return "teams." + std::string(to_string(color)) + ".goalkeeper must be at most " +
             std::to_string(kMaxRobotId) + ", got " + std::to_string(team(color).goalkeeper);
    }
  }
  return std::nullopt;
}

}  // namespace susano::sim
