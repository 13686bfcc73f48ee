// Whole matches as the referee runs them: 10-minute division B matches (two halves of 300 s of
// playing time) between scripted teams that place the ball themselves reach POST_GAME, and the
// game never stays stopped in one command, nor a half or break past its time, for more than a
// minute. The rest of the 20 seeds is reported with `susano match` (docs/referee.md).
#include <gtest/gtest.h>

#include <string>

#include "scenarios/scripted/controller_registry.h"
#include "sim/match.h"
#include "sim/vision_realism.h"

namespace susano::sim {
namespace {

/// Longest a command may keep the game stopped, or a stage run past its time [s].
constexpr double kStuckLimit = 60.0;
/// Simulated time a 10-minute match may take at most [s]: the halves' playing time, the
/// half-time break and every stoppage (the match clock runs only while the ball is in play).
constexpr double kMatchTimeLimit = 3600.0;

MatchSummary play(const std::string& blue, const std::string& yellow, std::uint64_t seed) {
  MatchConfig config = MatchConfig::for_division(Division::kB);
  config.referee.automatic_ball_placement = false;  // --ball-placement teams
  config.duration = kMatchTimeLimit;
  // The seed drives the vision noise only: with the realistic preset it makes another match.
  config.realism = *realism_preset("realistic");
  config.seed = seed;
  auto b = scenarios::make_controller(blue, TeamColor::kBlue);
  auto y = scenarios::make_controller(yellow, TeamColor::kYellow);
  Match match(config, *b, *y);
  return match.run();
}

void expect_played_to_the_end(const MatchSummary& s) {
  EXPECT_EQ(s.final_stage, "POST_GAME");
  EXPECT_LE(s.longest_stoppage, kStuckLimit) << s.longest_stoppage_command;
  EXPECT_LE(s.longest_stage_overrun, kStuckLimit);
  // Two halves and the break at least.
  EXPECT_GT(s.sim_seconds, 2 * 300.0 + 300.0);
}

TEST(WholeMatch, ChaserAgainstChaserPlacingTheBallEndsInPostGame) {
  expect_played_to_the_end(play("chaser", "chaser", 1));
}

TEST(WholeMatch, ChaserAgainstIdlePlacingTheBallEndsInPostGame) {
  // The idle team never places the ball and never leaves the ball's path: its failures and
  // interference must not block the chaser's free kicks (a robot parked on the placement line
  // used to extend the placement for ever).
  const MatchSummary s = play("chaser", "idle", 2);
  expect_played_to_the_end(s);
  EXPECT_GT(s.blue_score, s.yellow_score);
}

}  // namespace
}  // namespace susano::sim
