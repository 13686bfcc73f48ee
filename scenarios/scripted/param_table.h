// Binds a scripted controller's parameter struct to the registry's parameter specs: one table
// lists each number's name, field, description and range, and gives both the specs (with the
// struct's defaults) and the struct filled from checked values.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "scenarios/controller_registry.h"
#include "scenarios/scripted/scripted_team.h"

namespace susano::scenarios {

/// One number of a parameter struct P.
template <class P>
struct NumberParam {
  std::string_view name;         // as in scenario files and --blue-set
  double& (*field)(P&);          // the member it sets
  std::string_view description;  // one line, with the unit
  double min;                    // smallest accepted value
  double max;                    // largest accepted value
};

/// The specs of a table, with the defaults of a default-constructed P.
template <class P>
std::vector<ParamSpec> param_specs(std::span<const NumberParam<P>> table) {
  P defaults;
  std::vector<ParamSpec> specs;
  specs.reserve(table.size());
  for (const NumberParam<P>& p : table) {
    specs.push_back(ParamSpec{std::string(p.name), std::string(p.description), p.field(defaults),
                              p.min, p.max});
  }
  return specs;
}

/// A P with every number of the table read from `params` (which check_params filled).
template <class P>
P read_params(std::span<const NumberParam<P>> table, const ControllerParams& params) {
  P values;
  for (const NumberParam<P>& p : table) p.field(values) = params.number(p.name);
  return values;
}

/// The parameters every scripted team has (ScriptedTeamParams), for a struct P that holds them
/// in a member `team`.
template <class P>
std::vector<NumberParam<P>> team_param_table() {
  constexpr double kMaxRobotSpeed = 5.0;  // [m/s] above any robot spec
  constexpr double kMaxKickSpeed = 6.5;   // [m/s] the rules' limit
  constexpr double kMaxDistance = 3.0;    // [m] STOP distances beyond this make no sense
  return {
      {"max_speed", [](P& p) -> double& { return p.team.motion.max_speed; },
       "top speed of the robots [m/s]", 0.1, kMaxRobotSpeed},
      {"braking", [](P& p) -> double& { return p.team.motion.braking; },
       "planned deceleration towards a target [m/s^2]", 0.1, 20.0},
      {"kick_speed", [](P& p) -> double& { return p.team.kick_speed; },
       "straight kick speed towards the goal (restarts, clears) [m/s]", 0.5, kMaxKickSpeed},
      {"stop_distance", [](P& p) -> double& { return p.team.stop_distance; },
       "distance kept from the ball during STOP, centre to ball [m]", 0.3, kMaxDistance},
      {"stop_speed", [](P& p) -> double& { return p.team.stop_speed; },
       "speed during STOP [m/s] (rules: below 1.5)", 0.1, kMaxRobotSpeed},
  };
}

}  // namespace susano::scenarios
