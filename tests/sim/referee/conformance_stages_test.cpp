// Conformance: the stages of a match (rules 4.4): the end of the game, overtime and the penalty
// shoot-out of a drawn knockout game, as ssl-game-controller runs them.
#include <gtest/gtest.h>

#include <vector>

#include "referee_test_util.h"
#include "sim/referee/game_events.h"

namespace susano::sim {
namespace {

using testing::SyntheticHarness;

constexpr TeamColor kBlue = TeamColor::kBlue;
constexpr TeamColor kYellow = TeamColor::kYellow;

/// Short stages, so that a whole match takes a minute of simulated time.
RefereeConfig short_match(bool knockout) {
  RefereeConfig rc = RefereeConfig::for_division(Division::kB);
  rc.knockout = knockout;
  rc.half_duration = 2.0;
  rc.half_time_duration = 1.0;
  rc.extra_time_break_duration = 1.0;
  rc.extra_half_duration = 2.0;
  rc.extra_half_time_duration = 1.0;
  rc.shootout_break_duration = 1.0;
  return rc;
}

/// Only the keepers, on their goal lines: every kickoff and penalty kick is ready at once.
void keepers_only(SyntheticHarness& h) {
  h.add_robot(kBlue, 0, -4.45, 0.0);
  h.add_robot(kYellow, 0, 4.45, 0.0);
}

/// Plays on, keeping the keepers on their own goal lines when the teams change ends, and records
/// every stage the match goes through.
std::vector<Referee_Stage> play(SyntheticHarness& h, double seconds,
                                Referee_Stage until = Referee_Stage_POST_GAME) {
  std::vector<Referee_Stage> stages{h.gc.stage()};
  const double end = h.time + seconds;
  while (h.time < end && h.gc.stage() != until) {
    h.tick();
    if (h.gc.stage() != stages.back()) stages.push_back(h.gc.stage());
    const double x = h.gc.blue_on_positive_half() ? 4.45 : -4.45;
    h.robot(kBlue, 0).position = {x, 0.0};
    h.robot(kYellow, 0).position = {-x, 0.0};
  }
  return stages;
}

TEST(ConformanceStages, ADrawnGameEndsAfterTheSecondHalf) {
  // Rules 4.4.1: without overtime the match ends after the second half, drawn or not.
  SyntheticHarness h(short_match(false));
  keepers_only(h);
  const auto stages = play(h, 60.0);
  EXPECT_EQ(stages, (std::vector<Referee_Stage>{
                        Referee_Stage_NORMAL_FIRST_HALF_PRE, Referee_Stage_NORMAL_FIRST_HALF,
                        Referee_Stage_NORMAL_HALF_TIME, Referee_Stage_NORMAL_SECOND_HALF_PRE,
                        Referee_Stage_NORMAL_SECOND_HALF, Referee_Stage_POST_GAME}));
}

TEST(ConformanceStages, AKnockoutGameThatIsNotDrawnEndsAfterTheSecondHalf) {
  SyntheticHarness h(short_match(true));
  keepers_only(h);
  play(h, 60.0, Referee_Stage_NORMAL_SECOND_HALF);
  game_events::GoalInfo info;
  info.by_team = kYellow;
  h.gc.add_game_event(game_events::goal(GameEvent::GOAL, info));
  const auto stages = play(h, 60.0);
  EXPECT_EQ(stages.back(), Referee_Stage_POST_GAME);
  EXPECT_EQ(std::count(stages.begin(), stages.end(), Referee_Stage_EXTRA_TIME_BREAK), 0);
}

TEST(ConformanceStages, ADrawnKnockoutGameGoesIntoOvertimeThenToAShootout) {
  // Rules 4.4.1: an elimination match drawn after the regular time adds a break, two overtime
  // halves with a break between them, and when still drawn a break and the shoot-out. Teams
  // change ends for the second half of overtime (Susano: overtime starts on the ends of the
  // second half) and have 2 timeouts of 150 s in total for overtime (rules 4.4.2).
  SyntheticHarness h(short_match(true));
  keepers_only(h);
  std::vector<bool> blue_positive;
  std::vector<Referee_Stage> stages{h.gc.stage()};
  while (h.time < 120.0 && h.gc.stage() != Referee_Stage_PENALTY_SHOOTOUT) {
    play(h, 0.015);
    if (h.gc.stage() != stages.back()) {
      stages.push_back(h.gc.stage());
      blue_positive.push_back(h.gc.blue_on_positive_half());
    }
  }
  EXPECT_EQ(stages, (std::vector<Referee_Stage>{
                        Referee_Stage_NORMAL_FIRST_HALF_PRE, Referee_Stage_NORMAL_FIRST_HALF,
                        Referee_Stage_NORMAL_HALF_TIME, Referee_Stage_NORMAL_SECOND_HALF_PRE,
                        Referee_Stage_NORMAL_SECOND_HALF, Referee_Stage_EXTRA_TIME_BREAK,
                        Referee_Stage_EXTRA_FIRST_HALF_PRE, Referee_Stage_EXTRA_FIRST_HALF,
                        Referee_Stage_EXTRA_HALF_TIME, Referee_Stage_EXTRA_SECOND_HALF_PRE,
                        Referee_Stage_EXTRA_SECOND_HALF, Referee_Stage_PENALTY_SHOOTOUT_BREAK,
                        Referee_Stage_PENALTY_SHOOTOUT}));
  // Sides as each stage began: changed at half time and at overtime's half time only.
  EXPECT_EQ(blue_positive, (std::vector<bool>{false, true, true, true, true, true, true, false,
                                              false, false, false, false}));
  EXPECT_EQ(h.gc.message().blue().timeouts(), 2u);
  EXPECT_EQ(h.gc.message().yellow().timeout_time(), 150'000'000u);
  // The team that kicked off first takes the first penalty kick.
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_PREPARE_PENALTY_BLUE);
}

/// In the shoot-out: takes the next penalty kick, scoring or missing it. Returns the kicking
/// team.
TeamColor take_penalty(SyntheticHarness& h, bool score) {
  EXPECT_TRUE(h.run_until([&] { return h.gc.game_state().phase == GamePhase::kPenalty; }, 40.0));
  const TeamColor kicker = *h.gc.game_state().team;
  // The kicker attacks the goal of the other team.
  const bool kicker_positive = (kicker == kBlue) == h.gc.blue_on_positive_half();
  const double goal_x = kicker_positive ? -4.6 : 4.6;
  const Vec2 target(goal_x, score ? 0.0 : 1.5);
  h.touch(kicker, 0);
  h.ball.velocity = 6.0 * (target - h.ball.position).normalized();
  EXPECT_TRUE(h.run_until([&] { return h.gc.game_state().phase != GamePhase::kPenalty; }, 3.0));
  h.ball.velocity = Vec2::Zero();
  return kicker;
}

TEST(ConformanceStages, TheShootoutAlternatesAndEndsWhenDecidedAfterFiveKicksEach) {
  // Rules, shoot-out: both teams alternately kick penalties until each took 5; still level,
  // they go on kick for kick until the score differs. GC ShootoutState: the kicks alternate
  // whatever happened, goals count in the score, the match ends once both kicked equally often.
  SyntheticHarness h(short_match(true));
  keepers_only(h);
  play(h, 200.0, Referee_Stage_PENALTY_SHOOTOUT);
  ASSERT_EQ(h.gc.stage(), Referee_Stage_PENALTY_SHOOTOUT);
  // Blue scores every kick, yellow the first five and not the sixth.
  std::vector<TeamColor> kickers;
  for (int kick = 0; kick < 12 && h.gc.stage() == Referee_Stage_PENALTY_SHOOTOUT; ++kick) {
    const bool yellow_sixth = kick == 11;
    kickers.push_back(take_penalty(h, !yellow_sixth));
    h.run_for(3.0);  // HALT after a goal, STOP
  }
  ASSERT_EQ(kickers.size(), 12u);
  for (std::size_t i = 0; i < kickers.size(); ++i) {
    EXPECT_EQ(kickers[i], i % 2 == 0 ? kBlue : kYellow) << i;
  }
  EXPECT_EQ(h.gc.score(kBlue), 6u);
  EXPECT_EQ(h.gc.score(kYellow), 5u);
  EXPECT_EQ(h.gc.stage(), Referee_Stage_POST_GAME);
}

TEST(ConformanceStages, TheShootoutIsNotDecidedBeforeBothTeamsTookTheirKicks) {
  SyntheticHarness h(short_match(true));
  keepers_only(h);
  play(h, 200.0, Referee_Stage_PENALTY_SHOOTOUT);
  take_penalty(h, true);  // blue 1 - 0
  h.run_for(3.0);
  take_penalty(h, false);  // yellow misses
  // Not over: 5 kicks each first, and blue kicks next.
  ASSERT_TRUE(h.run_until(
      [&] { return h.gc.message().command() == Referee_Command_PREPARE_PENALTY_BLUE; }, 6.0));
  EXPECT_EQ(h.gc.stage(), Referee_Stage_PENALTY_SHOOTOUT);
}

}  // namespace
}  // namespace susano::sim
