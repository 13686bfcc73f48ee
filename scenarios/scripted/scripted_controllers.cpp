#include "scenarios/scripted/scripted_controllers.h"

#include <vector>

#include "scenarios/scripted/chaser_controller.h"
#include "scenarios/scripted/idle_controller.h"
#include "scenarios/scripted/marker_controller.h"
#include "scenarios/scripted/param_table.h"
#include "scenarios/scripted/passer_controller.h"
#include "scenarios/scripted/runner_controller.h"
#include "scenarios/scripted/shooter_controller.h"
#include "scenarios/scripted/wall_controller.h"

namespace susano::scenarios {

namespace {

constexpr double kMaxKick = 6.5;      // [m/s] the rules' ball speed limit
constexpr double kFieldScale = 20.0;  // [m] no distance on a field is longer
constexpr double kLongTime = 60.0;    // [s] no decision lasts longer
constexpr double kMaxRpm = 100000.0;  // [rpm] above any dribbler

/// The common team table followed by a controller's own numbers.
template <class P>
std::vector<NumberParam<P>> with_team(std::vector<NumberParam<P>> own) {
  std::vector<NumberParam<P>> table = team_param_table<P>();
  table.insert(table.end(), own.begin(), own.end());
  return table;
}

/// A registry entry for a ScriptedTeam subclass C built from a parameter struct P.
template <class C, class P>
ControllerInfo entry(std::string name, std::string summary, std::vector<NumberParam<P>> table) {
  auto shared = std::make_shared<const std::vector<NumberParam<P>>>(std::move(table));
  ControllerInfo info;
  info.name = std::move(name);
  info.summary = std::move(summary);
  info.params = param_specs<P>(*shared);
  info.make = [shared](TeamColor team, const ControllerParams& params) {
    return std::make_unique<C>(team, read_params<P>(*shared, params));
  };
  return info;
}

struct ChaserSettings {
  ScriptedTeamParams team;
};

/// A ChaserController built from its settings (its parameter struct is the team's).
class ChaserFromSettings : public ChaserController {
 public:
  ChaserFromSettings(TeamColor team, const ChaserSettings& s) : ChaserController(team, s.team) {}
};

struct IdleSettings {
  MotionLimits motion;
};

class IdleFromSettings : public IdleController {
 public:
  IdleFromSettings(TeamColor team, const IdleSettings& s) : IdleController(team, s.motion) {}
};

}  // namespace

void add_scripted_controllers(ControllerRegistry& registry) {
  registry.add(entry<IdleFromSettings, IdleSettings>(
      "idle", "holds a formation in its own half; the keeper follows the ball on its goal line",
      {{"max_speed", [](IdleSettings& p) -> double& { return p.motion.max_speed; },
        "top speed of the robots [m/s]", 0.1, 5.0}}));

  registry.add(entry<ChaserFromSettings, ChaserSettings>(
      "chaser", "every field robot goes for the ball and kicks it at the goal; a keeper",
      team_param_table<ChaserSettings>()));

  registry.add(entry<WallController, WallParams>(
      "wall", "a line of robots across the way from the ball to its goal; clears close balls",
      with_team<WallParams>({
          {"distance", [](WallParams& p) -> double& { return p.distance; },
           "goal centre to the middle of the wall [m]", 0.5, kFieldScale},
          {"spacing", [](WallParams& p) -> double& { return p.spacing; },
           "between the centres of neighbouring robots [m]", 0.18, 2.0},
          {"engage_distance", [](WallParams& p) -> double& { return p.engage_distance; },
           "a ball this close to a wall robot is cleared [m]", 0.0, kFieldScale},
      })));

  registry.add(entry<MarkerController, MarkerParams>(
      "marker", "each field robot marks the nearest opponent, goal side; tackles a free ball",
      with_team<MarkerParams>({
          {"distance", [](MarkerParams& p) -> double& { return p.distance; },
           "from the marked robot's centre towards the goal [m]", 0.18, kFieldScale},
          {"lookahead", [](MarkerParams& p) -> double& { return p.lookahead; },
           "mark where the opponent will be after this long [s]", 0.0, kLongTime},
          {"ball_margin", [](MarkerParams& p) -> double& { return p.ball_margin; },
           "go for the ball when this much nearer to it than any opponent [m]", 0.0, kFieldScale},
          {"swap_gain", [](MarkerParams& p) -> double& { return p.swap_gain; },
           "two markers swap opponents when that shortens their ways by this much [m]", 0.0,
           kFieldScale},
      })));

  registry.add(entry<PasserController, PasserParams>(
      "passer", "passes between its robots along open lanes and shoots when the goal is open",
      with_team<PasserParams>({
          {"receive_speed", [](PasserParams& p) -> double& { return p.receive_speed; },
           "speed at which a pass arrives [m/s]", 0.1, kMaxKick},
          {"min_pass", [](PasserParams& p) -> double& { return p.min_pass; }, "shortest pass [m]",
           0.2, kFieldScale},
          {"max_pass", [](PasserParams& p) -> double& { return p.max_pass; }, "longest pass [m]",
           0.2, kFieldScale},
          {"pass_clearance", [](PasserParams& p) -> double& { return p.pass_clearance; },
           "no opponent this close to a passing lane [m]", 0.0, kFieldScale},
          {"shoot_range", [](PasserParams& p) -> double& { return p.shoot_range; },
           "shoot from closer than this to the goal centre [m]", 0.0, kFieldScale},
          {"shot_clearance", [](PasserParams& p) -> double& { return p.shot_clearance; },
           "no opponent this close to the shot lane [m]", 0.0, kFieldScale},
          {"shot_speed", [](PasserParams& p) -> double& { return p.shot_speed; },
           "kick speed of a shot [m/s]", 0.5, kMaxKick},
          {"max_pass_speed", [](PasserParams& p) -> double& { return p.max_pass_speed; },
           "passes are never kicked harder [m/s]", 0.5, kMaxKick},
          {"decision_time", [](PasserParams& p) -> double& { return p.decision_time; },
           "a chosen receiver is kept this long [s]", 0.0, kLongTime},
          {"receive_dribbler_rpm",
           [](PasserParams& p) -> double& { return p.receive_dribbler_rpm; },
           "dribbler speed of the receiver [rpm]", 0.0, kMaxRpm},
          {"support_distance", [](PasserParams& p) -> double& { return p.support_distance; },
           "supporting robots stand up to this far ahead of the ball [m]", 0.0, kFieldScale},
          {"restart_patience", [](PasserParams& p) -> double& { return p.restart_patience; },
           "at a restart, wait this long for an open receiver [s]", 0.0, kLongTime},
          {"advance_distance", [](PasserParams& p) -> double& { return p.advance_distance; },
           "with nobody open, the ball is kicked this far ahead into space [m]", 0.1,
           kFieldScale},
          {"advance_arrival", [](PasserParams& p) -> double& { return p.advance_arrival; },
           "... to arrive there this fast [m/s]", 0.0, kMaxKick},
      })));

  registry.add(entry<RunnerController, RunnerParams>(
      "runner", "field robots run at full speed between random waypoints (seeded)",
      with_team<RunnerParams>({
          {"seed", [](RunnerParams& p) -> double& { return p.seed; },
           "the waypoints' random sequence (an integer)", 0.0, 1e15},
          {"margin", [](RunnerParams& p) -> double& { return p.margin; },
           "waypoints stay this far inside the field lines [m]", 0.0, kFieldScale},
          {"arrival", [](RunnerParams& p) -> double& { return p.arrival; },
           "a waypoint this close counts as reached [m]", 0.01, kFieldScale},
          {"max_leg_time", [](RunnerParams& p) -> double& { return p.max_leg_time; },
           "a waypoint not reached in this time is replaced [s]", 0.1, kLongTime},
      })));

  registry.add(entry<ShooterController, ShooterParams>(
      "shooter", "takes the ball and shoots at the open corner from distance; others wait",
      with_team<ShooterParams>({
          {"shoot_range", [](ShooterParams& p) -> double& { return p.shoot_range; },
           "shoot from closer than this to the goal centre [m]", 0.0, kFieldScale},
          {"shot_speed", [](ShooterParams& p) -> double& { return p.shot_speed; },
           "kick speed of a shot [m/s]", 0.5, kMaxKick},
          {"advance_speed", [](ShooterParams& p) -> double& { return p.advance_speed; },
           "kick speed when pushing the ball ahead out of range [m/s]", 0.5, kMaxKick},
          {"aim_inset", [](ShooterParams& p) -> double& { return p.aim_inset; },
           "aim this far inside the post [m]", 0.0, 1.0},
          {"rebound_depth", [](ShooterParams& p) -> double& { return p.rebound_depth; },
           "waiting robots stand this far from the opponent goal line [m]", 0.0, kFieldScale},
          {"penalty_range", [](ShooterParams& p) -> double& { return p.penalty_range; },
           "a penalty is shot from closer than this to the goal centre [m]", 0.0, kFieldScale},
          {"penalty_shot_speed", [](ShooterParams& p) -> double& { return p.penalty_shot_speed; },
           "kick speed of a penalty shot [m/s]", 0.5, kMaxKick},
          {"penalty_tap_beyond", [](ShooterParams& p) -> double& { return p.penalty_tap_beyond; },
           "a penalty tap sends the ball this far into penalty_range [m]", 0.0, kFieldScale},
          {"penalty_tap_arrival",
           [](ShooterParams& p) -> double& { return p.penalty_tap_arrival; },
           "arriving there this fast [m/s]", 0.0, kMaxKick},
      })));
}

}  // namespace susano::scenarios
