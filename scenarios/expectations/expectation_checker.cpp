#include "scenarios/expectations/expectation_checker.h"

#include <cstdio>

namespace susano::scenarios {

namespace {

// Failure messages tell the last few kicks.
constexpr std::size_t kRecentKicks = 3;
// The run's last tick is the first at or after the time limit (as Match::finished()).
constexpr double kTimeEpsilon = 1e-9;

PlayAnalysisParams analysis_params(const Scenario& scenario) {
  PlayAnalysisParams p;
  p.ball_model = scenario.ball_model;
  // Without the automatic referee a goal is the ball entering a goal.
  p.goals_from_referee = !scenario.file.has_referee() || !scenario.file.referee().has_autoref() ||
                         scenario.file.referee().autoref();
  return p;
}

std::string robot_text(const RobotId& id) {
  return std::string(to_string(id.team)) + " " + std::to_string(id.id);
}

}  // namespace

ExpectationChecker::ExpectationChecker(const Scenario& scenario, const sim::MatchConfig& config)
    : config_(config), analyzer_(scenario.field, analysis_params(scenario)) {
  expectations_.reserve(static_cast<std::size_t>(scenario.file.expect_size()));
  for (int i = 0; i < scenario.file.expect_size(); ++i) {
    const int line = i < static_cast<int>(scenario.expectation_lines.size())
                         ? scenario.expectation_lines[static_cast<std::size_t>(i)]
                         : 0;
    expectations_.emplace_back(scenario.file.expect(i), i, line);
  }
}

void ExpectationChecker::remember(const PlayEvent& e) {
  if (e.type != PlayEventType::kPass && e.type != PlayEventType::kInterception &&
      e.type != PlayEventType::kKickEnded) {
    return;
  }
  char text[160];
  const Kick& k = *e.kick;
  std::snprintf(text, sizeof text, "%s %s at %.2f s %s", robot_text(k.kicker).c_str(),
                k.shot ? "shot" : (k.chip() ? "chipped" : "kicked"), k.time,
                std::string(to_string(e.outcome)).c_str());
  std::string line = text;
  if (e.type != PlayEventType::kKickEnded) {
    std::snprintf(text, sizeof text, " by %s at %.2f s", robot_text(e.robot).c_str(), e.time);
    line += text;
  }
  recent_.push_back(line);
  if (recent_.size() > kRecentKicks) recent_.pop_front();
  recent_text_.clear();
  for (const std::string& r : recent_) recent_text_ += (recent_text_.empty() ? "" : "; ") + r;
}

void ExpectationChecker::on_tick(const sim::MatchTick& tick) {
  if (finished_) return;
  if (tick.new_referee_command) command_since_ = tick.time;
  const auto events = analyzer_.update(input_.read(tick));
  for (const PlayEvent& e : events) remember(e);
  const TickView view{tick, analyzer_, events, config_, command_since_, recent_text_};
  for (Expectation& e : expectations_) e.update(view);
  const bool last = tick.time >= config_.duration - kTimeEpsilon ||
                    tick.referee.stage() == Referee_Stage_POST_GAME;
  if (last) {
    for (Expectation& e : expectations_) e.finish(view);
    finished_ = true;
  }
}

bool ExpectationChecker::all_decided() const {
  for (const Expectation& e : expectations_) {
    if (!e.decided()) return false;
  }
  return true;
}

std::vector<ExpectationFailure> ExpectationChecker::failures() const {
  std::vector<ExpectationFailure> out;
  for (const Expectation& e : expectations_) {
    if (e.failure()) out.push_back(*e.failure());
  }
  return out;
}

}  // namespace susano::scenarios
