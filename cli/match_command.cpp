// `susano match`: plays a match headless and prints its summary; optionally writes a trace, an
// SSL log file and rendered frames.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "ai/ai_config.h"
#include "ai/susano_ai.h"
#include "cli/command.h"
#include "cli/match_rendering.h"
#include "cli/parse_util.h"
#include "scenarios/controller_registry.h"
#include "sim/log_recorder.h"
#include "sim/match.h"
#include "sim/realism.h"
#include "sim/trace_recorder.h"

namespace susano::cli {

namespace {

struct MatchOptions {
  std::string division = "B";
  std::string blue = "chaser";
  std::string yellow = "chaser";
  double duration = 60.0;  // [s]
  double half = 300.0;     // [s]
  std::uint64_t seed = 1;
  std::string realism = "none";
  std::string trace;
  std::string log;
  std::string render;
  int render_every = 1;
  std::string render_size = "1280x960";
  std::string ball_placement;  // empty: the division's default (teams in A, automatic in B)
  bool knockout = false;
  std::vector<std::string> realism_overrides;  // NAME=VALUE
  std::vector<std::string> blue_settings;      // NAME=VALUE for the blue controller
  std::vector<std::string> yellow_settings;    // NAME=VALUE for the yellow controller
  std::string blue_config;                     // AI parameter file for the blue `ai`
  std::string yellow_config;                   // AI parameter file for the yellow `ai`
  bool json = false;
  bool list_controllers = false;
};

/// The controller `name` with its NAME=VALUE settings; throws CLI::ValidationError naming
/// `flag` when a setting is wrong.
std::unique_ptr<Controller> make_team(const std::string& name,
                                      const std::vector<std::string>& settings, TeamColor team,
                                      const std::string& flag) {
  const scenarios::ControllerRegistry& registry = scenarios::default_controllers();
  const scenarios::ControllerInfo* info = registry.find(name);
  if (info == nullptr) {
    throw CLI::ValidationError(
        flag, "unknown controller '" + name + "' (controllers: " + registry.names() + ")");
  }
  std::vector<scenarios::ParamSetting> parsed;
  for (const std::string& setting : settings) {
    std::string error;
    auto p = registry.parse_setting(*info, setting, error);
    if (!p) throw CLI::ValidationError(flag, error);
    parsed.push_back(std::move(*p));
  }
  try {
    return registry.make(name, team, parsed);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError(flag, e.what());
  }
}

/// The Susano AI with the parameters of the file at `path` (`flag` names the option in errors).
/// Throws CLI::ValidationError when the controller is not `ai`, ai::AiConfigError when the file
/// is wrong.
std::unique_ptr<Controller> make_ai(const std::string& name, const std::string& path,
                                    const std::string& flag) {
  if (name != "ai") {
    throw CLI::ValidationError(flag, "a config file is for the controller ai, not '" + name + "'");
  }
  return std::make_unique<ai::SusanoAi>(ai::load_ai_config(path));
}

std::string format_default(const scenarios::ParamValue& value) {
  if (const double* d = std::get_if<double>(&value)) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", *d);
    return text;
  }
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  return std::get<std::string>(value);
}

void list_controllers() {
  const auto& registry = scenarios::default_controllers();
  for (const scenarios::ControllerInfo& info : registry.controllers()) {
    std::printf("%-10s %s\n", info.name.c_str(), info.summary.c_str());
  }
}

void list_controller_params() {
  // `--list-controllers --json`: everything a tool needs to offer the parameters.
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const scenarios::ControllerInfo& info : scenarios::default_controllers().controllers()) {
    nlohmann::ordered_json c;
    c["name"] = info.name;
    c["summary"] = info.summary;
    c["params"] = nlohmann::ordered_json::array();
    for (const scenarios::ParamSpec& spec : info.params) {
      nlohmann::ordered_json p;
      p["name"] = spec.name;
      p["kind"] = std::string(scenarios::to_string(spec.kind()));
      p["default"] = format_default(spec.default_value);
      p["description"] = spec.description;
      c["params"].push_back(p);
    }
    j.push_back(c);
  }
  std::cout << j.dump(2) << "\n";
}

void print_summary(const sim::MatchSummary& s, const MatchOptions& o, double wall_seconds) {
  const double factor = wall_seconds > 0.0 ? s.sim_seconds / wall_seconds : 0.0;
  std::printf("Division %s, %s (blue) vs %s (yellow), seed %llu\n", o.division.c_str(),
              o.blue.c_str(), o.yellow.c_str(), static_cast<unsigned long long>(o.seed));
  std::printf("score: blue %u - %u yellow   (%s)\n", s.blue_score, s.yellow_score,
              s.final_stage.c_str());
  if (s.shootout) {
    std::printf("penalty shoot-out: blue %u - %u yellow (counted in the score)\n",
                s.blue_shootout_goals, s.yellow_shootout_goals);
  }
  std::printf("kicks %d, touches %d\n", s.kicks, s.touches);
  std::printf("game events:%s\n", s.events.empty() ? " none" : "");
  for (const auto& [type, count] : s.events) std::printf("  %-40s %d\n", type.c_str(), count);
  if (!s.not_ready.empty()) {
    std::printf("not ready (booked for unsporting behaviour):\n");
    for (const std::string& line : s.not_ready) std::printf("  %s\n", line.c_str());
  }
  std::printf("longest stoppage: %.1f s (%s); longest stage overrun: %.1f s\n", s.longest_stoppage,
              s.longest_stoppage_command.empty() ? "none" : s.longest_stoppage_command.c_str(),
              s.longest_stage_overrun);
  if (s.command_errors > 0) std::printf("rejected robot commands: %d\n", s.command_errors);
  if (s.commands_lost > 0 || s.responses_lost > 0) {
    std::printf("radio: %d robot commands and %d reports lost\n", s.commands_lost,
                s.responses_lost);
  }
  std::printf("simulated %.1f s in %.2f s of wall time: %.0f times real time\n", s.sim_seconds,
              wall_seconds, factor);
}

void print_json(const sim::MatchSummary& s, const MatchOptions& o, double wall_seconds) {
  nlohmann::ordered_json j;
  j["score"] = {{"blue", s.blue_score}, {"yellow", s.yellow_score}};
  j["events"] = nlohmann::ordered_json::object();
  for (const auto& [type, count] : s.events) j["events"][type] = count;
  j["kicks"] = s.kicks;
  j["touches"] = s.touches;
  j["command_errors"] = s.command_errors;
  j["sim_seconds"] = s.sim_seconds;
  j["wall_seconds"] = wall_seconds;
  j["realtime_factor"] = wall_seconds > 0.0 ? s.sim_seconds / wall_seconds : 0.0;
  j["seed"] = o.seed;
  j["division"] = o.division;
  j["blue"] = o.blue;
  j["yellow"] = o.yellow;
  j["final_stage"] = s.final_stage;
  j["longest_stoppage"] = {{"seconds", s.longest_stoppage},
                           {"command", s.longest_stoppage_command}};
  j["longest_stage_overrun"] = s.longest_stage_overrun;
  j["not_ready"] = s.not_ready;
  if (s.shootout) {
    j["shootout"] = {{"blue", s.blue_shootout_goals}, {"yellow", s.yellow_shootout_goals}};
  }
  char hash[19];
  std::snprintf(hash, sizeof hash, "0x%016llx", static_cast<unsigned long long>(s.trace_hash));
  j["trace_hash"] = hash;
  std::cout << j.dump() << "\n";
}

int run_match(const MatchOptions& o) {
  if (o.list_controllers) {
    if (o.json) {
      list_controller_params();
    } else {
      list_controllers();
    }
    return 0;
  }
  const Division division = *division_from_string(o.division);
  sim::MatchConfig config = sim::MatchConfig::for_division(division);
  config.duration = o.duration;
  config.seed = o.seed;
  config.referee.half_duration = o.half;
  config.realism = *sim::realism_preset(o.realism);
  for (const std::string& setting : o.realism_overrides) {
    if (auto problem = sim::apply_realism_override(config.realism, setting)) {
      throw CLI::ValidationError("--realism-set", *problem);
    }
  }
  config.referee.teams[0].name = o.blue;
  config.referee.teams[1].name = o.yellow;
  // Without --ball-placement the division's default holds (RefereeConfig::for_division).
  if (!o.ball_placement.empty()) {
    config.referee.automatic_ball_placement = o.ball_placement == "automatic";
  }
  config.referee.knockout = o.knockout;

  std::unique_ptr<Controller> blue, yellow;
  try {
    blue = o.blue_config.empty()
               ? make_team(o.blue, o.blue_settings, TeamColor::kBlue, "--blue-set")
               : make_ai(o.blue, o.blue_config, "--blue-config");
    yellow = o.yellow_config.empty()
                 ? make_team(o.yellow, o.yellow_settings, TeamColor::kYellow, "--yellow-set")
                 : make_ai(o.yellow, o.yellow_config, "--yellow-config");
  } catch (const ai::AiConfigError& e) {
    std::cerr << "susano match: " << e.what() << "\n";
    return kExitUsage;
  }
  std::optional<sim::Match> built;
  try {
    built.emplace(config, *blue, *yellow);
  } catch (const std::invalid_argument& e) {
    std::cerr << "susano match: " << e.what() << "\n";
    return kExitUsage;
  }
  sim::Match& match = *built;

  std::optional<sim::TraceRecorder> trace;
  std::optional<sim::LogRecorder> log;
  std::unique_ptr<sim::MatchObserver> renderer;
  try {
    if (!o.trace.empty()) match.add_observer(trace.emplace(o.trace, match.geometry()));
    if (!o.log.empty()) match.add_observer(log.emplace(o.log));
    if (!o.render.empty()) {
      renderer = make_match_renderer(o.render, o.render_every, o.render_size, match.geometry());
      match.add_observer(*renderer);
    }
  } catch (const CLI::Error&) {
    throw;
  } catch (const std::exception& e) {
    std::cerr << "susano match: " << e.what() << "\n";
    return kExitFailure;
  }

  const auto start = std::chrono::steady_clock::now();  // wall time for the report only
  const sim::MatchSummary summary = match.run();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (o.json) {
    print_json(summary, o, wall);
  } else {
    print_summary(summary, o, wall);
  }
  return 0;
}

}  // namespace

void add_match_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<MatchOptions>();
  CLI::App* sub = app.add_subcommand("match", "Play a match headless and print its summary");
  std::vector<std::string> controllers;
  for (const scenarios::ControllerInfo& info : scenarios::default_controllers().controllers()) {
    controllers.push_back(info.name);
  }
  sub->add_option("--division", o->division, "Field and team size: A or B")
      ->check(CLI::IsMember({"A", "B"}))
      ->capture_default_str();
  sub->add_option("--blue", o->blue, "Controller of the blue team (see --list-controllers)")
      ->check(CLI::IsMember(controllers))
      ->capture_default_str();
  sub->add_option("--yellow", o->yellow, "Controller of the yellow team (see --list-controllers)")
      ->check(CLI::IsMember(controllers))
      ->capture_default_str();
  sub->add_option("--duration", o->duration, "Simulated time to play [s]")
      ->check(finite_number())
      ->check(CLI::Range(0.001, 36000.0))
      ->capture_default_str();
  sub->add_option("--half", o->half, "Length of a half [s]")
      ->check(finite_number())
      ->check(CLI::Range(1.0, 3600.0))
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "Seed of every random choice (vision, radio, robots)")
      ->check(unsigned_integer())
      ->capture_default_str();
  std::vector<std::string> realisms;
  for (std::string_view name : sim::realism_preset_names()) realisms.emplace_back(name);
  sub->add_option("--realism", o->realism,
                  "Realism preset of vision, radio and robots (docs/realism.md)")
      ->check(CLI::IsMember(realisms))
      ->capture_default_str();
  std::string fields;
  for (const sim::RealismField& f : sim::realism_fields()) {
    fields += (fields.empty() ? "" : ", ") + std::string(f.name);
  }
  sub->add_option("--realism-set", o->realism_overrides,
                  "Override one realism field by its protocol name (or short alias), NAME=VALUE "
                  "(repeatable; flags true or false); fields: " +
                      fields);
  sub->add_option("--ball-placement", o->ball_placement,
                  "Who places the ball for free kicks: the simulator, or the teams (as in a real "
                  "match, falling back to the simulator when both fail). Default: teams in "
                  "division A (mandatory there), automatic in B (optional there)")
      ->check(CLI::IsMember({"automatic", "teams"}));
  sub->add_flag("--knockout", o->knockout,
                "An elimination game: a draw goes into overtime, then a penalty shoot-out");
  sub->add_option("--trace", o->trace, "Write a JSON Lines trace of the ground truth to FILE");
  sub->add_option("--log", o->log, "Write an SSL log file (vision and referee) to FILE");
  sub->add_option("--render", o->render, "Render PNG frames into DIR while playing");
  sub->add_option("--render-every", o->render_every, "Render every Nth tick")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub->add_option("--render-size", o->render_size, "Frame size WxH")->capture_default_str();
  sub->add_option("--blue-set", o->blue_settings,
                  "Set a parameter of the blue controller, NAME=VALUE (repeatable; see "
                  "--list-controllers --json)");
  sub->add_option("--yellow-set", o->yellow_settings,
                  "Set a parameter of the yellow controller, NAME=VALUE (repeatable)");
  sub->add_option("--blue-config", o->blue_config,
                  "Parameters of the blue ai from a protobuf text file (common/proto/"
                  "ai_config.proto; example: configs/ai_default.txt)");
  sub->add_option("--yellow-config", o->yellow_config,
                  "Parameters of the yellow ai from a protobuf text file");
  sub->add_flag("--list-controllers", o->list_controllers,
                "List the controllers --blue and --yellow accept, one line each (with --json: "
                "their parameters too), and exit");
  sub->add_flag("--json", o->json, "Print the summary as one JSON object");
  sub->callback([o, &exit_code] { exit_code = run_match(*o); });
}

}  // namespace susano::cli
