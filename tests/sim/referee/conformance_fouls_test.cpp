// Conformance: fouls (rules 8.4) as the automatic referee detects them and the game controller
// counts them: cards, crashes, distances, the keeper holding the ball, kick speed.
#include <gtest/gtest.h>

#include "referee_test_util.h"
#include "sim/referee/game_events.h"

namespace susano::sim {
namespace {

using testing::SyntheticHarness;

constexpr TeamColor kBlue = TeamColor::kBlue;
constexpr TeamColor kYellow = TeamColor::kYellow;

RefereeConfig division(Division d) {
  return RefereeConfig::for_division(d);
}

void running(SyntheticHarness& h, const Vec2& ball) {
  h.ball.position = ball;
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  h.tick();
}

TEST(ConformanceFouls, EveryThirdFoulIsAYellowCard) {
  // Rules 8.4: every third foul of a team is a yellow card (MULTIPLE_FOULS), which lets it have
  // one robot less on the field for 120 s of playing time (rules 5.5.1).
  SyntheticHarness h(division(Division::kB));
  h.add_robot(kBlue, 1, -2.0, 0.0);
  h.add_robot(kYellow, 1, 2.0, 0.0);
  running(h, {0.0, 0.0});
  for (int i = 0; i < 3; ++i) {
    h.gc.add_game_event(game_events::bot_kicked_ball_too_fast(kBlue, 1, {0.0, 0.0}, 7.0, false));
    EXPECT_EQ(h.recorder.count(GameEvent::MULTIPLE_FOULS), 0) << i;
    h.tick();
  }
  EXPECT_EQ(h.recorder.count(GameEvent::MULTIPLE_FOULS), 1);
  EXPECT_EQ(h.gc.message().blue().yellow_cards(), 1u);
  EXPECT_EQ(h.gc.message().blue().max_allowed_bots(), 5u);
  ASSERT_EQ(h.gc.message().blue().yellow_card_times_size(), 1);
  EXPECT_NEAR(h.gc.message().blue().yellow_card_times(0), 120e6, 0.1e6);
}

TEST(ConformanceFouls, AThirdActiveYellowCardIsRed) {
  // Rules 5.5.1: with two yellow cards not yet expired, the next card is red.
  SyntheticHarness h(division(Division::kB));
  h.add_robot(kBlue, 1, -2.0, 0.0);
  running(h, {0.0, 0.0});
  for (int i = 0; i < 3; ++i) {
    h.gc.add_game_event(game_events::unsporting_behavior_minor(kBlue, "test"));
  }
  h.tick();
  EXPECT_EQ(h.gc.message().blue().yellow_cards(), 2u);
  EXPECT_EQ(h.gc.message().blue().red_cards(), 1u);
  EXPECT_EQ(h.recorder.count(GameEvent::MULTIPLE_CARDS), 1);
  EXPECT_EQ(h.gc.message().blue().max_allowed_bots(), 3u);
}

TEST(ConformanceFouls, TooCloseToTheDefenseAreaIsOneFoulPerTeamAndTheSecondHalts) {
  // Rules 8.4.1 Robot Too Close To Opponent Defense Area: 0.2 m in STOP after a 2 s grace. The
  // grace is per team ("no individual fouls per robot"): three robots at once are one foul, not
  // a yellow card in 30 ms; the second foul of the team before the ball is in play halts (here
  // during the free kick the first foul gave the other team).
  SyntheticHarness h(division(Division::kB));
  // Yellow defends +x; its defense area spans x 3.5 to 4.5, |y| up to 1.
  for (std::uint32_t id = 1; id <= 3; ++id) h.add_robot(kBlue, id, 3.3, -0.6 + 0.6 * (id - 1));
  h.add_robot(kYellow, 1, -2.0, 0.0);
  h.ball.position = {0.0, 2.0};
  ASSERT_TRUE(h.gc.set_command(Referee_Command_STOP));
  ASSERT_TRUE(h.gc.set_next_command(std::nullopt));
  h.run_for(2.1);
  EXPECT_EQ(h.recorder.count(GameEvent::ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA), 1);
  EXPECT_EQ(h.gc.foul_count(kBlue), 1u);
  EXPECT_EQ(h.gc.message().command(), Referee_Command_STOP);
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
  h.run_for(1.8);  // the team's grace starts again after its foul
  EXPECT_EQ(h.recorder.count(GameEvent::ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA), 1);
  ASSERT_TRUE(h.run_until(
      [&] { return h.recorder.count(GameEvent::ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA) == 2; }, 4.0));
  EXPECT_EQ(h.gc.message().command(), Referee_Command_HALT);
  EXPECT_EQ(h.gc.foul_count(kBlue), 2u);
  EXPECT_EQ(h.recorder.count(GameEvent::MULTIPLE_FOULS), 0);
}

TEST(ConformanceFouls, CrashesArePerRobotAndOnePerUpdate) {
  // Rules 8.4.2 Crashing, judged as the TIGERs autoref does: one crash per frame, and both robots
  // of a crash are not judged again for the grace period (2 s).
  SyntheticHarness h(division(Division::kB));
  const RobotId b1{kBlue, 1}, b2{kBlue, 2}, y1{kYellow, 1}, y2{kYellow, 2};
  h.add_robot(kBlue, 1, 0.0, 0.0);
  h.add_robot(kBlue, 2, 0.0, 1.0);
  h.add_robot(kYellow, 1, 0.18, 0.0);
  h.add_robot(kYellow, 2, 0.18, 1.0);
  running(h, {-2.0, -2.0});
  h.collide(b1, y1, 2.0, 0.0);  // blue 1 crashes into yellow 1
  h.collide(b2, y2, 2.0, 0.0);  // and blue 2 into yellow 2 in the same update
  h.tick();
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_CRASH_UNIQUE), 1);
  h.run_for(1.0);
  h.collide(b1, y2, 2.0, 0.0);  // blue 1 again within 2 s: not judged
  h.tick();
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_CRASH_UNIQUE), 1);
  h.collide(b2, y2, 2.0, 0.0);  // the pair left out above may be judged now
  h.tick();
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_CRASH_UNIQUE), 2);
  h.run_for(1.5);
  h.collide(b1, y1, 2.0, 0.0);  // blue 1 after 2 s: judged again
  h.tick();
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_CRASH_UNIQUE), 3);
  h.collide(b1, y1, 0.8, 0.8);  // similar speeds: both at fault (drawn), but blue 1 cooled
  h.tick();
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_CRASH_DRAWN), 0);
}

TEST(ConformanceFouls, CrashOfSimilarSpeedsIsDrawnAndSlowOnesAreNoCrash) {
  // Rules 8.4.2: above 1.5 m/s along the centre line; speeds within 0.3 m/s: both at fault.
  SyntheticHarness h(division(Division::kB));
  const RobotId b1{kBlue, 1}, y1{kYellow, 1};
  h.add_robot(kBlue, 1, 0.0, 0.0);
  h.add_robot(kYellow, 1, 0.18, 0.0);
  running(h, {-2.0, -2.0});
  h.collide(b1, y1, 0.7, 0.7);  // 1.4 m/s: no crash
  h.tick();
  EXPECT_TRUE(h.recorder.events().empty());
  h.collide(b1, y1, 0.9, 0.8);  // 1.7 m/s, 0.1 apart
  h.tick();
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_CRASH_DRAWN), 1);
  EXPECT_EQ(h.gc.foul_count(kBlue), 1u);
  EXPECT_EQ(h.gc.foul_count(kYellow), 1u);
}

TEST(ConformanceFouls, KeeperHeldBallCountsTheBallsTimeInTheDefenseAreaMovingOrNot) {
  // Rules 8.4.1 Keeper Held Ball and the GC's KeeperHeldBallDetector: the ball must not stay in
  // a defense area longer than 5 s (A) or 10 s (B), even while the keeper moves it about (it is
  // not the no-progress rule, which wants the ball still).
  for (const auto& [d, limit] : {std::pair{Division::kA, 5.0}, std::pair{Division::kB, 10.0}}) {
    SyntheticHarness h(division(d));
    const FieldGeometry& g = h.gc.config().geometry;
    h.add_robot(kBlue, 0, -g.half_length() + 0.2, 0.0);  // blue's keeper, blue defends -x
    h.add_robot(kYellow, 1, 2.0, 0.0);
    running(h, {-g.half_length() + 0.5, -0.4});
    const double start = h.time;
    h.ball.velocity = {0.0, 0.1};  // rolls slowly across the defense area
    ASSERT_TRUE(
        h.run_until([&] { return h.recorder.count(GameEvent::KEEPER_HELD_BALL) > 0; }, 12.0));
    EXPECT_NEAR(h.time - start, limit, 0.05) << limit;
    EXPECT_EQ(h.recorder.first(GameEvent::KEEPER_HELD_BALL)->keeper_held_ball().by_team(),
              ::Team::BLUE);
    EXPECT_EQ(h.recorder.count(GameEvent::NO_PROGRESS_IN_GAME), 0);
    EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
  }
}

TEST(ConformanceFouls, KickFasterThanSixAndAHalfMetresPerSecond) {
  // Rules 8.4.2 Ball Speed: 6.5 m/s in 3D, a non-stopping foul.
  SyntheticHarness h(division(Division::kB));
  h.add_robot(kBlue, 1, -0.1, 0.0);
  h.add_robot(kYellow, 1, 2.0, 2.0);
  running(h, {0.0, 0.0});
  h.kick(kBlue, 1, 6.4);
  h.tick();
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_KICKED_BALL_TOO_FAST), 0);
  h.ball.position = {0.0, 0.0};
  h.kick(kBlue, 1, 6.6);
  h.tick();
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_KICKED_BALL_TOO_FAST), 1);
  EXPECT_EQ(h.gc.message().command(), Referee_Command_FORCE_START);  // the game goes on
}

TEST(ConformanceFouls, NoFoulsInTheHalfTimeBreak) {
  // Susano: robots change ends in the break (the match carries them over); nothing there is a
  // foul, not even when the operator stops the game in it (a crash in STOP is a foul while a
  // half is played, and so is a robot too fast).
  RefereeConfig rc = division(Division::kB);
  rc.half_duration = 1.0;
  SyntheticHarness h(rc);
  const RobotId b1{kBlue, 1}, y1{kYellow, 1};
  h.add_robot(kBlue, 1, 0.0, 0.0).velocity = {2.5, 0.0};
  h.add_robot(kYellow, 1, 0.18, 0.0);
  running(h, {-2.0, -2.0});
  ASSERT_TRUE(h.run_until([&] { return h.gc.stage() == Referee_Stage_NORMAL_HALF_TIME; }, 5.0));
  ASSERT_TRUE(h.gc.set_command(Referee_Command_STOP));
  h.recorder.clear();
  for (int i = 0; i < 300; ++i) {
    h.collide(b1, y1, 2.5, 0.0);
    h.tick();
  }
  EXPECT_TRUE(h.recorder.events().empty());
  EXPECT_EQ(h.gc.foul_count(kBlue), 0u);
}

}  // namespace
}  // namespace susano::sim
