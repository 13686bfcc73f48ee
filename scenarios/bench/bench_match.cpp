#include "scenarios/bench/bench_match.h"

#include <chrono>
#include <stdexcept>

#include "scenarios/bench/bench_observer.h"
#include "sim/realism.h"
#include "sim/trace_recorder.h"

namespace susano::scenarios {

namespace {

/// The AI's parameters as settings of its controller; throws std::invalid_argument naming a bad
/// one.
std::vector<ParamSetting> ai_params(const BenchSettings& settings,
                                    const ControllerRegistry& registry) {
  const ControllerInfo* info = registry.find(settings.ai);
  if (info == nullptr) throw std::invalid_argument("unknown controller '" + settings.ai + "'");
  std::vector<ParamSetting> params;
  for (const std::string& text : settings.ai_settings) {
    std::string error;
    auto setting = registry.parse_setting(*info, text, error);
    if (!setting) throw std::invalid_argument(error);
    params.push_back(std::move(*setting));
  }
  return params;
}

}  // namespace

std::optional<std::string> check_bench_settings(const BenchSettings& settings,
                                                const ControllerRegistry& registry) {
  if (registry.find(settings.ai) == nullptr) {
    return "unknown AI controller '" + settings.ai + "' (controllers: " + registry.names() + ")";
  }
  if (settings.opponents.empty()) return std::string("no opponents given");
  for (const std::string& name : settings.opponents) {
    if (registry.find(name) == nullptr) {
      return "unknown opponent '" + name + "' (controllers: " + registry.names() + ")";
    }
  }
  for (std::size_t i = 0; i < settings.opponents.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (settings.opponents[i] == settings.opponents[j]) {
        return "opponent '" + settings.opponents[i] + "' is listed twice";
      }
    }
  }
  if (settings.matches < 1)
    return "matches must be at least 1, got " + std::to_string(settings.matches);
  if (!(settings.duration > 0.0)) return std::string("duration must be positive");
  if (!sim::realism_preset(settings.realism)) {
    return "unknown realism preset '" + settings.realism + "'";
  }
  try {
    const std::vector<ParamSetting> params = ai_params(settings, registry);
    registry.make(settings.ai, TeamColor::kBlue, params);
  } catch (const std::invalid_argument& e) {
    return "AI setting: " + std::string(e.what());
  }
  const BenchJob first = bench_job(settings, 0);
  if (auto problem = bench_match_config(settings, first).validate()) return *problem;
  return std::nullopt;
}

sim::MatchConfig bench_match_config(const BenchSettings& settings, const BenchJob& job) {
  sim::MatchConfig config = sim::MatchConfig::for_division(settings.division);
  config.seed = job.seed;
  config.referee.half_duration = settings.duration / 2.0;
  config.referee.half_time_duration = kBenchHalfTimeBreak;
  config.duration = settings.duration + kBenchHalfTimeBreak + kBenchOverrunAllowance;
  if (auto realism = sim::realism_preset(settings.realism)) config.realism = *realism;
  const bool ai_blue = job.ai_color == TeamColor::kBlue;
  config.referee.blue_on_positive_half = ai_blue == job.ai_on_positive_half;
  config.referee.first_kickoff_team = job.ai_kicks_off ? job.ai_color : opponent(job.ai_color);
  config.referee.team(job.ai_color).name = settings.ai;
  config.referee.team(opponent(job.ai_color)).name = settings.opponents.at(job.opponent);
  return config;
}

MatchRecord play_bench_match(const BenchSettings& settings, const BenchJob& job,
                             const ControllerRegistry& registry,
                             const std::optional<std::string>& trace_path) {
  const std::string& opponent_name = settings.opponents.at(job.opponent);
  std::unique_ptr<Controller> ai;
  std::unique_ptr<Controller> other;
  try {
    ai = registry.make(settings.ai, job.ai_color, ai_params(settings, registry));
    other = registry.make(opponent_name, opponent(job.ai_color));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
  if (!ai || !other) throw std::runtime_error("unknown controller in the benchmark settings");
  const bool ai_blue = job.ai_color == TeamColor::kBlue;
  sim::Match match(bench_match_config(settings, job), ai_blue ? *ai : *other,
                   ai_blue ? *other : *ai);
  BenchObserver observer(match.geometry(), job.ai_color);
  match.add_observer(observer);
  std::optional<sim::TraceRecorder> trace;
  if (trace_path) match.add_observer(trace.emplace(*trace_path, match.geometry()));

  const auto start = std::chrono::steady_clock::now();  // wall time for the report only
  const sim::MatchSummary summary = match.run();
  const auto end = std::chrono::steady_clock::now();

  MatchRecord record;
  record.job = job;
  record.opponent = opponent_name;
  record.ai.goals = static_cast<int>(ai_blue ? summary.blue_score : summary.yellow_score);
  record.opponent_team.goals =
      static_cast<int>(ai_blue ? summary.yellow_score : summary.blue_score);
  observer.fill(record);
  record.sim_seconds = summary.sim_seconds;
  record.trace_hash = summary.trace_hash;
  record.wall_seconds = std::chrono::duration<double>(end - start).count();
  return record;
}

}  // namespace susano::scenarios
