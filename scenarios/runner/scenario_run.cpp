#include "scenarios/runner/scenario_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "common/geometry.h"
#include "scenarios/expectations/expectation_checker.h"
#include "scenarios/scripts/robot_script.h"

namespace susano::scenarios {

namespace sp = susano::scenario;

namespace {

// Runs without a whole game play one long half, so that no half-time HALT interrupts them.
constexpr double kHalfBeyondLimit = 1.0;  // [s] added to the time limit

std::optional<TeamColor> color_of(::Team team) {
  if (team == ::BLUE) return TeamColor::kBlue;
  if (team == ::YELLOW) return TeamColor::kYellow;
  return std::nullopt;
}

/// Every game event type: the automatic referee reports none of them when it is off.
std::vector<GameEvent::Type> all_game_event_types() {
  std::vector<GameEvent::Type> types;
  const auto* d = GameEvent::Type_descriptor();
  for (int i = 0; i < d->value_count(); ++i) {
    types.push_back(static_cast<GameEvent::Type>(d->value(i)->number()));
  }
  return types;
}

std::unique_ptr<Controller> make_team(const Scenario& scenario, TeamColor color,
                                      const ControllerRegistry& registry) {
  const TeamPlan& plan = scenario.team(color);
  if (plan.controller != nullptr) {
    const ControllerInfo* info = registry.find(plan.controller->name);
    if (info == nullptr) {
      throw std::invalid_argument("controller '" + plan.controller->name +
                                  "' is not in this registry");
    }
    return registry.make(info->name, color, plan.settings);
  }
  return std::make_unique<ScriptController>(color, plan.scripts);
}

}  // namespace

std::uint64_t first_seed(const Scenario& scenario) {
  return scenario.file.has_seed() ? scenario.file.seed() : 1;
}

std::string_view to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::kPass:
      return "PASS";
    case Verdict::kFail:
      return "FAIL";
    case Verdict::kError:
      return "ERROR";
  }
  return "?";
}

std::string RunResult::reason() const {
  if (verdict == Verdict::kError) return error;
  if (failures.empty()) return {};
  const ExpectationFailure& f = failures.front();
  std::string text = "expectation " + std::to_string(f.index + 1) + " \"" + f.name + "\"";
  if (f.line > 0) text += " (line " + std::to_string(f.line) + ")";
  text += ": " + f.message;
  if (failures.size() > 1) {
    text += " (and " + std::to_string(failures.size() - 1) + " more)";
  }
  return text;
}

sim::MatchConfig match_config(const Scenario& scenario, const RunOptions& options) {
  const sp::Scenario& file = scenario.file;
  const Division division = scenario.field.division;
  sim::MatchConfig config = sim::MatchConfig::for_division(division);
  config.sim.geometry = scenario.field;
  config.referee.geometry = scenario.field;
  config.sim.ball_model = scenario.ball_model;
  config.seed = first_seed(scenario) + options.seed - 1;
  config.duration = file.time_limit();

  config.realism = scenario.realism;
  // A pinned realism is what the scenario checks: --realism leaves it alone.
  if (options.realism_preset && !file.realism().pinned()) {
    auto preset = sim::realism_preset(*options.realism_preset);
    if (!preset)
      throw std::invalid_argument("unknown realism preset '" + *options.realism_preset + "'");
    config.realism = *preset;
    for (const auto& s : file.realism().set()) {
      (void)sim::set_realism_field(config.realism, s.name(), s.value());
    }
  }

  const sp::RefereeSetup& r = file.referee();
  const bool game = r.game();
  config.referee.automatic_ball_placement =
      !r.has_automatic_ball_placement() || r.automatic_ball_placement();
  config.referee.blue_on_positive_half = r.blue_on_positive_half();
  if (r.has_autoref() && !r.autoref()) config.referee.disabled_game_events = all_game_event_types();
  if (game) {
    if (r.has_half_duration()) config.referee.half_duration = r.half_duration();
    if (r.has_half_time_duration()) config.referee.half_time_duration = r.half_time_duration();
    if (r.has_first_kickoff_team()) {
      config.referee.first_kickoff_team = *color_of(r.first_kickoff_team());
    }
  } else {
    config.referee.half_duration =
        std::max(config.referee.half_duration, file.time_limit() + kHalfBeyondLimit);
  }
  for (TeamColor color : kTeamColors) {
    const sp::TeamSetup& t = color == TeamColor::kBlue ? file.blue() : file.yellow();
    sim::TeamConfig& team = config.referee.team(color);
    team.goalkeeper = t.goalkeeper();
    const TeamPlan& plan = scenario.team(color);
    team.name = t.has_name()                 ? t.name()
                : plan.controller != nullptr ? plan.controller->name
                                             : std::string("script");
  }
  // Robots: listed ones are placed by the run; a game without a list gets the kickoff lines.
  config.robots_per_team = 0;
  if (game) {
    int most = 0;
    for (TeamColor color : kTeamColors) {
      const sp::TeamSetup& t = color == TeamColor::kBlue ? file.blue() : file.yellow();
      if (t.robot_size() == 0) {
        most = std::max(
            most, t.has_count() ? static_cast<int>(t.count()) : scenario.field.max_robots_per_team);
      }
    }
    config.robots_per_team = most;
  }
  return config;
}

RunResult run_scenario(const Scenario& scenario, const ControllerRegistry& registry,
                       const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();  // wall time for reports only
  RunResult result;
  result.name = scenario.file.name();
  result.path = scenario.path;
  result.seed = first_seed(scenario) + options.seed - 1;
  result.expected_to_fail = scenario.expected_to_fail();
  const sp::Scenario& file = scenario.file;

  for (TeamColor color : kTeamColors) {
    if (!scenario.team(color).missing_controller.empty()) {
      result.verdict = Verdict::kFail;
      ExpectationFailure f;
      f.name = "controllers";
      f.message = "controller '" + scenario.team(color).missing_controller +
                  "' is not available in this build";
      result.failures.push_back(f);
      return result;
    }
  }

  try {
    const sim::MatchConfig config = match_config(scenario, options);
    auto blue = make_team(scenario, TeamColor::kBlue, registry);
    auto yellow = make_team(scenario, TeamColor::kYellow, registry);
    sim::Match match(config, *blue, *yellow);

    // The initial state: robots the file lists (a game without a list keeps the kickoff lines).
    for (TeamColor color : kTeamColors) {
      const sp::TeamSetup& t = color == TeamColor::kBlue ? file.blue() : file.yellow();
      if (file.referee().game() && t.robot_size() == 0) {
        // Keep `count` robots of the kickoff lines: take the others off.
        const int keep = t.has_count() ? static_cast<int>(t.count()) : config.robots_per_team;
        int seen = 0;
        for (const sim::RobotState& r : std::vector<sim::RobotState>(
                 match.simulator().robots().begin(), match.simulator().robots().end())) {
          if (r.id.team != color || seen++ < keep) continue;
          sim::RobotTeleport off;
          off.id = r.id;
          off.present = false;
          if (auto error = match.teleport_robot(off)) throw std::runtime_error(error->message);
        }
        continue;
      }
      for (const sp::Robot& r : t.robot()) {
        sim::RobotTeleport tp;
        tp.id = {color, r.id()};
        tp.present = true;
        tp.x = r.position().x();
        tp.y = r.position().y();
        tp.orientation = to_radians(r.orientation_deg());
        tp.v_x = r.velocity().x();
        tp.v_y = r.velocity().y();
        tp.v_angular = r.angular_velocity();
        if (auto error = match.teleport_robot(tp)) throw std::runtime_error(error->message);
      }
    }
    if (file.has_ball() || !file.referee().game()) {
      const sp::Ball& b = file.ball();
      sim::BallTeleport tb;
      tb.x = b.position().x();
      tb.y = b.position().y();
      tb.z = b.height();
      tb.vx = b.velocity().x();
      tb.vy = b.velocity().y();
      tb.vz = b.vertical_velocity();
      tb.roll = b.rolling();
      if (auto error = match.teleport_ball(tb)) throw std::runtime_error(error->message);
    }

    // The referee: as a match starts (game), or at the file's command.
    const sp::RefereeSetup& r = file.referee();
    if (!r.game()) {
      std::optional<Eigen::Vector2d> target;
      if (r.has_designated_position()) {
        target = Eigen::Vector2d(r.designated_position().x(), r.designated_position().y());
      }
      const Referee_Command command = r.has_command() ? r.command() : Referee_Command_FORCE_START;
      if (!match.referee().set_command(command, target)) {
        throw std::runtime_error("the referee refused the command " +
                                 Referee_Command_Name(command));
      }
      if (r.has_next_command() && !match.referee().set_next_command(r.next_command())) {
        throw std::runtime_error("the referee refused the next command " +
                                 Referee_Command_Name(r.next_command()));
      }
    }

    ExpectationChecker checker(scenario, match.config());
    match.add_observer(checker);
    for (sim::MatchObserver* o : options.observers) match.add_observer(*o);
    while (match.tick()) {
      if (options.stop_when_decided && checker.all_decided()) break;
    }
    result.failures = checker.failures();
    result.verdict = result.failures.empty() ? Verdict::kPass : Verdict::kFail;
    result.sim_time = match.simulator().time();
    result.blue_score = match.summary().blue_score;
    result.yellow_score = match.summary().yellow_score;
    result.trace_hash = match.summary().trace_hash;
    result.play = checker.play().statistics();
    // A run stopped early never reached the match's own end: tell the extra observers.
    if (!match.finished()) {
      for (sim::MatchObserver* o : options.observers) o->on_end();
    }
  } catch (const std::exception& e) {
    result.verdict = Verdict::kError;
    result.error = e.what();
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace susano::scenarios
