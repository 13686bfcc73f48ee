// Conformance: stopping and resuming the game. Each test pins one rule (section of the SSL rules,
// 2024 edition, or ssl-game-controller behaviour, named) with hand-made ground truth fed to the
// referee in lock step.
#include <gtest/gtest.h>

#include "referee_test_util.h"
#include "sim/referee/game_events.h"

namespace susano::sim {
namespace {

using testing::SyntheticHarness;

constexpr TeamColor kBlue = TeamColor::kBlue;
constexpr TeamColor kYellow = TeamColor::kYellow;

RefereeConfig division_b() {
  return RefereeConfig::for_division(Division::kB);
}

/// Blue and yellow robots far from the ball at the centre mark, the game in STOP with a free
/// kick for blue next.
void stopped_before_blue_free_kick(SyntheticHarness& h) {
  h.add_robot(kBlue, 1, -2.0, 0.0);
  h.add_robot(kYellow, 1, 2.0, 0.0);
  h.ball.position = {0.5, 0.5};
  ASSERT_TRUE(h.gc.set_command(Referee_Command_STOP));
  ASSERT_TRUE(h.gc.set_next_command(Referee_Command_DIRECT_FREE_BLUE));
}

TEST(ConformanceStop, RobotFasterThanOneAndAHalfMetresPerSecondAfterTwoSeconds) {
  // Rules 8.4.3 Robot Stop Speed: 1.5 m/s in STOP, a grace of 2 s, once per robot and
  // stoppage, and a second robot of the same team within 2 s does not count.
  SyntheticHarness h(division_b());
  h.add_robot(kBlue, 1, -2.0, 0.0).velocity = {1.6, 0.0};
  h.add_robot(kBlue, 2, -2.0, 1.0).velocity = {0.0, 1.6};
  h.add_robot(kYellow, 1, 2.0, 0.0).velocity = {1.4, 0.0};  // slow enough
  h.ball.position = {0.0, 0.0};
  ASSERT_TRUE(h.gc.set_command(Referee_Command_STOP));
  ASSERT_TRUE(h.gc.set_next_command(std::nullopt));  // the STOP lasts
  h.run_for(1.9);
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_TOO_FAST_IN_STOP), 0);
  h.run_for(0.2);
  ASSERT_EQ(h.recorder.count(GameEvent::BOT_TOO_FAST_IN_STOP), 1);
  EXPECT_EQ(h.recorder.first(GameEvent::BOT_TOO_FAST_IN_STOP)->bot_too_fast_in_stop().by_team(),
            ::Team::BLUE);
  h.run_for(1.5);  // within the team's grace: the second blue robot does not count yet
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_TOO_FAST_IN_STOP), 1);
  h.run_for(1.0);  // after it: the second robot counts, the first one never again
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_TOO_FAST_IN_STOP), 2);
  h.run_for(5.0);
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_TOO_FAST_IN_STOP), 2);
  EXPECT_EQ(h.gc.foul_count(kBlue), 2u);
  EXPECT_EQ(h.gc.foul_count(kYellow), 0u);
}

TEST(ConformanceStop, HalfAMetreFromTheBallBeforeTheGameGoesOn) {
  // Rules 5.1.1 and GC readyToContinueFromStop: every robot 0.5 m from the ball (robot side,
  // with the GC's 5 cm slack), steady for the GC's 2 s of preparation, before the next command.
  SyntheticHarness h(division_b());
  stopped_before_blue_free_kick(h);
  RobotState& defender = h.add_robot(kYellow, 2, 0.5 + 0.45, 0.5);  // side 0.36 from the ball
  h.run_for(8.0);
  EXPECT_EQ(h.gc.message().command(), Referee_Command_STOP);
  EXPECT_TRUE(h.recorder.events().empty());  // no foul for it (rules 8.4.3, note)
  defender.position = {0.5 + 0.6, 0.5};      // side 0.51 from the ball
  h.run_for(1.9);
  EXPECT_EQ(h.gc.message().command(), Referee_Command_STOP);
  ASSERT_TRUE(h.run_until(
      [&] { return h.gc.message().command() == Referee_Command_DIRECT_FREE_BLUE; }, 0.3));
}

TEST(ConformanceStop, TheKickerMayWaitAtTheBallBeforeItsFreeKick) {
  // GC readyToContinueFromStop: before a free kick only the defending team keeps its distance.
  SyntheticHarness h(division_b());
  stopped_before_blue_free_kick(h);
  h.add_robot(kBlue, 2, 0.5 - 0.12, 0.5);
  ASSERT_TRUE(h.run_until(
      [&] { return h.gc.message().command() == Referee_Command_DIRECT_FREE_BLUE; }, 2.5));
}

TEST(ConformanceStop, WaitsForLegalPositionsThenBooksTheTeamThatIsNotReady) {
  // Susano, where the GC waits for its operator: no continuation while a yellow robot stays too
  // close (the old 10 s limit is gone); after not_ready_timeout (30 s) the game goes on and
  // yellow is booked for unsporting behaviour (rules 8.3 disrespecting procedures), without a
  // yellow card by default.
  SyntheticHarness h(division_b());
  stopped_before_blue_free_kick(h);
  h.add_robot(kYellow, 2, 0.5 + 0.3, 0.5);
  h.run_for(29.9);
  EXPECT_EQ(h.gc.message().command(), Referee_Command_STOP);
  ASSERT_TRUE(h.run_until(
      [&] { return h.gc.message().command() == Referee_Command_DIRECT_FREE_BLUE; }, 0.3));
  ASSERT_EQ(h.recorder.count(GameEvent::UNSPORTING_BEHAVIOR_MINOR), 1);
  const auto& booking =
      h.recorder.first(GameEvent::UNSPORTING_BEHAVIOR_MINOR)->unsporting_behavior_minor();
  EXPECT_EQ(booking.by_team(), ::Team::YELLOW);
  EXPECT_NE(booking.reason().find("closer than 0.5 m to the ball"), std::string::npos);
  EXPECT_EQ(h.gc.message().yellow().yellow_cards(), 0u);
  EXPECT_EQ(h.gc.message().blue().yellow_cards(), 0u);
}

TEST(ConformanceStop, ABookingCanCarryAYellowCard) {
  RefereeConfig rc = division_b();
  rc.not_ready_yellow_card = true;
  rc.not_ready_timeout = 5.0;
  SyntheticHarness h(rc);
  stopped_before_blue_free_kick(h);
  h.add_robot(kYellow, 2, 0.5 + 0.3, 0.5);
  h.run_for(5.2);
  EXPECT_EQ(h.recorder.count(GameEvent::UNSPORTING_BEHAVIOR_MINOR), 1);
  EXPECT_EQ(h.gc.message().yellow().yellow_cards(), 1u);
  EXPECT_EQ(h.gc.message().yellow().max_allowed_bots(), 5u);
}

TEST(ConformanceStop, KickoffWaitsUntilEveryRobotIsInItsOwnHalf) {
  // GC readyToContinueKickoff (rules 5.3.1): the kickoff is taken once every robot is in its own
  // half; a team that stays in the other half is booked when the referee gives up waiting.
  SyntheticHarness h(division_b());
  h.add_robot(kBlue, 1, -1.0, 0.0);
  RobotState& intruder = h.add_robot(kYellow, 1, -0.5, 1.0);  // yellow defends +x
  h.run_for(12.0);  // HALT, STOP, PREPARE_KICKOFF_BLUE, and no NORMAL_START after 10 s
  EXPECT_EQ(h.gc.message().command(), Referee_Command_PREPARE_KICKOFF_BLUE);
  ASSERT_TRUE(
      h.run_until([&] { return h.gc.message().command() == Referee_Command_NORMAL_START; }, 30.0));
  ASSERT_EQ(h.recorder.count(GameEvent::UNSPORTING_BEHAVIOR_MINOR), 1);
  EXPECT_EQ(
      h.recorder.first(GameEvent::UNSPORTING_BEHAVIOR_MINOR)->unsporting_behavior_minor().by_team(),
      ::Team::YELLOW);
  (void)intruder;
}

TEST(ConformanceStop, KickoffGoesOnAsSoonAsTheRobotsAreInPlace) {
  SyntheticHarness h(division_b());
  h.add_robot(kBlue, 1, -1.0, 0.0);
  RobotState& late = h.add_robot(kYellow, 1, -0.5, 1.0);
  ASSERT_TRUE(h.run_until(
      [&] { return h.gc.message().command() == Referee_Command_PREPARE_KICKOFF_BLUE; }, 10.0));
  h.run_for(15.0);
  EXPECT_EQ(h.gc.message().command(), Referee_Command_PREPARE_KICKOFF_BLUE);
  late.position = {1.0, 1.0};
  ASSERT_TRUE(
      h.run_until([&] { return h.gc.message().command() == Referee_Command_NORMAL_START; }, 2.5));
  EXPECT_EQ(h.recorder.count(GameEvent::UNSPORTING_BEHAVIOR_MINOR), 0);
}

TEST(ConformanceStop, NoProgressTenSecondsAfterAForceStartThatFollowsAPlacement) {
  // Rules 8.1 (division B: 10 s): the no-progress time counts from the force start. HALT, STOP
  // and FORCE_START leave no action time over from an earlier command (a placement's 30 s).
  SyntheticHarness h(division_b());
  h.add_robot(kBlue, 1, -1.0, 0.0);
  h.add_robot(kYellow, 1, 1.0, 0.0);
  h.ball.position = {0.5, 0.5};
  ASSERT_TRUE(h.gc.set_command(Referee_Command_BALL_PLACEMENT_BLUE, Vec2(0.5, 0.5)));
  h.run_for(2.0);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_STOP));
  EXPECT_EQ(h.gc.message().current_action_time_remaining(), 0);
  h.tick();
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  const double start = h.time;
  ASSERT_TRUE(
      h.run_until([&] { return h.recorder.count(GameEvent::NO_PROGRESS_IN_GAME) > 0; }, 12.0));
  EXPECT_NEAR(h.time - start, 10.0, 0.1);
}

}  // namespace
}  // namespace susano::sim
