// The scripted opponents: every one plays against the chaser without breaking STOP or HALT, keeps
// a keeper on its goal line, and does what its name says (passes, marks, walls, runs, shoots).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "scenarios/analysis/match_play_input.h"
#include "scenarios/controller_registry.h"
#include "sim/match.h"

namespace susano::scenarios {
namespace {

/// Watches STOP and HALT at every tick, after the rules' grace period: the STOP speed and
/// distance (as the game controller measures them) and, in HALT, no movement.
class RuleWatch : public sim::MatchObserver {
 public:
  RuleWatch(TeamColor team, const sim::MatchConfig& config) : team_(team), config_(config) {}

  void on_tick(const sim::MatchTick& tick) override {
    const Referee_Command command = tick.referee.command();
    if (tick.new_referee_command) since_ = tick.time;
    const bool settled = tick.time - since_ > config_.referee.rules.foul_grace_period;
    if (!settled) return;
    const sim::BallState ball = tick.simulator.ball();
    const double min_distance = config_.referee.rules.stop_ball_distance +
                                config_.sim.geometry.max_robot_radius -
                                config_.referee.distance_tolerance;
    for (const sim::RobotState& r : tick.simulator.robots()) {
      if (r.id.team != team_) continue;
      const double speed = r.velocity.norm();
      if (command == Referee_Command_HALT && speed > kHaltSpeed) {
        ++halt_moves;
        if (first_problem.empty()) first_problem = describe(tick, r, "moves in HALT");
      }
      if (command == Referee_Command_STOP) {
        if (speed > config_.referee.rules.stop_max_speed) {
          ++stop_speeding;
          if (first_problem.empty()) first_problem = describe(tick, r, "too fast in STOP");
        }
        if ((r.position - ball.position).norm() < min_distance) {
          ++stop_too_close;
          if (first_problem.empty()) first_problem = describe(tick, r, "too close in STOP");
        }
      }
    }
  }

  int halt_moves = 0;      // robot-ticks moving in HALT
  int stop_speeding = 0;   // robot-ticks above the STOP speed
  int stop_too_close = 0;  // robot-ticks too close to the ball in STOP
  std::string first_problem;

 private:
  /// Faster than this [m/s] counts as moving (noise-free truth; braking is over after 2 s).
  static constexpr double kHaltSpeed = 0.05;

  static std::string describe(const sim::MatchTick& tick, const sim::RobotState& r,
                              const char* what) {
    char text[160];
    std::snprintf(text, sizeof text, "t=%.2f s: %s %u %s (speed %.2f m/s)", tick.time,
                  std::string(to_string(r.id.team)).c_str(), r.id.id, what, r.velocity.norm());
    return text;
  }

  TeamColor team_;
  const sim::MatchConfig& config_;
  double since_ = 0.0;
};

struct Played {
  sim::MatchSummary summary;
  PlayStatistics stats;
  int halt_moves = 0, stop_speeding = 0, stop_too_close = 0;
  std::string first_problem;
};

Played play(const std::string& blue, const std::string& yellow, double duration,
            std::uint64_t seed) {
  sim::MatchConfig config = sim::MatchConfig::for_division(Division::kB);
  config.duration = duration;
  config.seed = seed;
  auto b = default_controllers().make(blue, TeamColor::kBlue);
  auto y = default_controllers().make(yellow, TeamColor::kYellow);
  sim::Match match(config, *b, *y);
  RuleWatch watch(TeamColor::kBlue, match.config());
  PlayAnalysisObserver analysis(match.geometry());
  match.add_observer(watch);
  match.add_observer(analysis);
  Played p;
  p.summary = match.run();
  p.stats = analysis.analyzer().statistics();
  p.halt_moves = watch.halt_moves;
  p.stop_speeding = watch.stop_speeding;
  p.stop_too_close = watch.stop_too_close;
  p.first_problem = watch.first_problem;
  return p;
}

class Opponent : public testing::TestWithParam<const char*> {};

TEST_P(Opponent, PlaysTheChaserWithinTheRules) {
  const Played p = play(GetParam(), "chaser", 200.0, 1);
  const TeamPlayStatistics& s = p.stats.team(TeamColor::kBlue);
  std::printf("%s vs chaser: %u-%u, kicks %d, passes %d/%d, shots %d (%d on target)\n", GetParam(),
              p.summary.blue_score, p.summary.yellow_score, s.kicks, s.passes_completed,
              s.passes_attempted, s.shots, s.shots_on_target);
  EXPECT_EQ(p.halt_moves, 0) << p.first_problem;
  EXPECT_EQ(p.stop_speeding, 0) << p.first_problem;
  EXPECT_EQ(p.stop_too_close, 0) << p.first_problem;
  EXPECT_EQ(p.summary.events.count("BOT_TOO_FAST_IN_STOP"), 0u);
}

TEST(Passer, CompletesPassesAgainstIdle) {
  // Nobody takes the ball from it: the passer should pass, not only shoot.
  const Played p = play("passer", "idle", 60.0, 1);
  const TeamPlayStatistics& s = p.stats.team(TeamColor::kBlue);
  EXPECT_GE(s.passes_completed, 2) << "kicks " << s.kicks << ", shots " << s.shots;
  EXPECT_GE(p.summary.blue_score, 1u);
}

TEST(Shooter, ScoresAgainstIdle) {
  const Played p = play("shooter", "idle", 60.0, 1);
  EXPECT_GE(p.summary.blue_score, 1u);
  EXPECT_GE(p.stats.team(TeamColor::kBlue).shots_on_target, 1);
}

TEST(Runner, NeverWinsTheBallInRunningPlay) {
  // The runner plays the ball only at its own restarts: against idle it has few kicks.
  const Played p = play("runner", "idle", 60.0, 1);
  EXPECT_LE(p.stats.team(TeamColor::kBlue).kicks, 6);
}

INSTANTIATE_TEST_SUITE_P(Scripted, Opponent,
                         testing::Values("idle", "chaser", "wall", "marker", "passer", "runner",
                                         "shooter"));

}  // namespace
}  // namespace susano::scenarios
