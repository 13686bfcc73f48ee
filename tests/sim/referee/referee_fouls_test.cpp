// Fouls the automatic referee detects and what the game controller makes of them: STOP speed,
// kick speed, crashes, distances at free kicks, defense areas, double touch, dribbling, and the
// foul counter's yellow cards.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/geometry.h"
#include "referee_test_util.h"
#include "sim_test_util.h"

namespace susano::sim {
namespace {

using testing::SimHarness;
using testing::SyntheticHarness;

constexpr double kPi = std::numbers::pi;
constexpr RobotId kBlue0{TeamColor::kBlue, 0};
constexpr RobotId kBlue1{TeamColor::kBlue, 1};
constexpr RobotId kYellow1{TeamColor::kYellow, 1};
constexpr TeamColor kBlue = TeamColor::kBlue;
constexpr TeamColor kYellow = TeamColor::kYellow;

RefereeConfig division_b_referee() {
  return RefereeConfig::for_division(Division::kB);
}

SimEvent collision(RobotId a, RobotId b, double speed_a, double speed_b) {
  SimEvent e;
  e.type = SimEventType::kRobotCollision;
  e.robot = a;
  e.other = b;
  e.robot_speed = speed_a;
  e.other_speed = speed_b;
  e.speed = speed_a + speed_b;
  return e;
}

SimEvent kick_event(RobotId robot, double speed, double angle_deg = 0.0) {
  SimEvent e;
  e.type = SimEventType::kKick;
  e.robot = robot;
  e.speed = speed;
  e.kick_angle = angle_deg;
  return e;
}

// ---- STOP --------------------------------------------------------------------------------------

TEST(RefereeStop, RobotTooFastAfterTheGracePeriodOncePerStoppage) {
  SimHarness h(testing::division_b_config(), division_b_referee());
  h.place_robot(kBlue1, -3.5, -2.0, 0.0);
  h.place_robot(kYellow1, 2.0, 1.0, kPi);
  h.place_ball(0.0, 1.0);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  ASSERT_TRUE(h.gc.set_command(Referee_Command_STOP));  // no next command: STOP stays
  RobotCommand fast;
  fast.id = kBlue1.id;
  fast.move = GlobalVelocity{2.0, 0.0, 0.0};
  h.keep_commanding(kBlue, fast);
  h.run_for(1.95);
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_TOO_FAST_IN_STOP), 0);  // rules 8.4.3: 2 s grace
  ASSERT_TRUE(
      h.run_until([&] { return h.recorder.count(GameEvent::BOT_TOO_FAST_IN_STOP) > 0; }, 0.2));
  const GameEvent* e = h.recorder.first(GameEvent::BOT_TOO_FAST_IN_STOP);
  EXPECT_EQ(e->bot_too_fast_in_stop().by_team(), ::Team::BLUE);
  EXPECT_EQ(e->bot_too_fast_in_stop().by_bot(), 1u);
  EXPECT_NEAR(e->bot_too_fast_in_stop().speed(), 2.0, 0.05);
  h.run_for(2.5);
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_TOO_FAST_IN_STOP), 1);  // once per stoppage
  EXPECT_EQ(h.gc.message().blue().foul_counter(), 1u);
  EXPECT_EQ(h.gc.message().yellow().foul_counter(), 0u);
  EXPECT_EQ(h.gc.message().command(), Referee_Command_STOP);
}

TEST(RefereeStop, TooCloseToTheBallIsNoFoulButBlocksTheRestart) {
  // Rules 8.4.3 (note): no automatic sanction in STOP; the GC only waits for the distance.
  RefereeConfig rc = division_b_referee();
  rc.stop_timeout = 100.0;
  SyntheticHarness h(rc);
  h.add_robot(kBlue, 1, 0.3, 0.0);  // 0.3 from the centre mark
  h.add_robot(kYellow, 1, 1.0, 0.0);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_STOP));
  h.run_for(8.0);
  EXPECT_EQ(h.gc.message().command(), Referee_Command_STOP);
  EXPECT_TRUE(h.recorder.events().empty());
  h.robot(kBlue, 1).position = {-1.0, 0.0};
  ASSERT_TRUE(h.run_until(
      [&] { return h.gc.message().command() == Referee_Command_PREPARE_KICKOFF_BLUE; }, 3.0));
}

// ---- kick speed --------------------------------------------------------------------------------

TEST(RefereeKickSpeed, SevenMetresPerSecondIsFlagged) {
  SimConfig sc = testing::division_b_config();
  sc.specs(kBlue).max_linear_kick_speed = 8.0;
  SimHarness h(sc, division_b_referee());
  h.place_robot(kBlue0, 0.0, 0.0, 0.0);
  h.place_ball(sc.specs(kBlue).center_to_dribbler + sc.ball_radius, 0.0);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  RobotCommand c = testing::local_command(0, 0.0, 0.0, 0.0);
  c.kick_speed = 7.0;
  h.keep_commanding(kBlue, c);
  h.tick();
  h.stop_commanding();
  h.tick();
  ASSERT_EQ(h.recorder.count(GameEvent::BOT_KICKED_BALL_TOO_FAST), 1);
  const auto& e = h.recorder.first(GameEvent::BOT_KICKED_BALL_TOO_FAST)->bot_kicked_ball_too_fast();
  EXPECT_EQ(e.by_team(), ::Team::BLUE);
  EXPECT_EQ(e.by_bot(), 0u);
  EXPECT_NEAR(e.initial_ball_speed(), 7.0, 0.01);
  EXPECT_FALSE(e.chipped());
  // A non-stopping foul (rules 8.4.2): the game goes on.
  EXPECT_EQ(h.gc.message().command(), Referee_Command_FORCE_START);
  EXPECT_EQ(h.gc.message().blue().foul_counter(), 1u);
}

TEST(RefereeKickSpeed, LegalKickIsNotFlagged) {
  SyntheticHarness h(division_b_referee());
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  h.events.push_back(kick_event(kBlue0, 6.4));
  h.tick();
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_KICKED_BALL_TOO_FAST), 0);
}

// ---- crashing ----------------------------------------------------------------------------------

TEST(RefereeCrash, UniqueForTheFasterRobotDrawnForSimilarSpeeds) {
  SyntheticHarness h(division_b_referee());
  h.add_robot(kBlue, 1, 0.0, 0.0);
  h.add_robot(kYellow, 1, 0.18, 0.0);
  h.add_robot(kBlue, 2, 1.0, 1.0);
  h.add_robot(kYellow, 2, 1.18, 1.0);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  // Relative speed below 1.5 m/s: no foul.
  h.events.push_back(collision(kBlue1, kYellow1, 0.8, 0.5));
  h.tick();
  EXPECT_TRUE(h.recorder.events().empty());
  // Yellow 2 m/s into a resting blue robot: yellow's foul.
  h.events.push_back(collision(kBlue1, kYellow1, 0.0, 2.0));
  h.tick();
  ASSERT_EQ(h.recorder.count(GameEvent::BOT_CRASH_UNIQUE), 1);
  const auto& unique = h.recorder.first(GameEvent::BOT_CRASH_UNIQUE)->bot_crash_unique();
  EXPECT_EQ(unique.by_team(), ::Team::YELLOW);
  EXPECT_EQ(unique.violator(), 1u);
  EXPECT_EQ(unique.victim(), 1u);
  EXPECT_NEAR(unique.crash_speed(), 2.0, 1e-6);
  EXPECT_NEAR(unique.speed_diff(), 2.0, 1e-6);
  // Both at 1 m/s and 0.9 m/s towards each other: both at fault.
  h.events.push_back(collision(RobotId{kBlue, 2}, RobotId{kYellow, 2}, 1.0, 0.9));
  h.tick();
  ASSERT_EQ(h.recorder.count(GameEvent::BOT_CRASH_DRAWN), 1);
  const auto& drawn = h.recorder.first(GameEvent::BOT_CRASH_DRAWN)->bot_crash_drawn();
  EXPECT_EQ(drawn.bot_blue(), 2u);
  EXPECT_EQ(drawn.bot_yellow(), 2u);
  EXPECT_NEAR(drawn.speed_diff(), 0.1, 1e-6);
  // A drawn crash is a foul of both teams; non-stopping.
  EXPECT_EQ(h.gc.message().blue().foul_counter(), 1u);
  EXPECT_EQ(h.gc.message().yellow().foul_counter(), 2u);
  EXPECT_EQ(h.gc.message().command(), Referee_Command_FORCE_START);
  // The same pair again within the grace period is the same crash.
  h.events.push_back(collision(kBlue1, kYellow1, 0.0, 2.0));
  h.tick();
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_CRASH_UNIQUE), 1);
  // Same-team contacts are no crash.
  h.events.push_back(collision(kBlue1, RobotId{kBlue, 2}, 3.0, 0.0));
  h.tick();
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_CRASH_UNIQUE), 1);
}

TEST(RefereeCrash, SimulatedCrashIntoAStandingRobot) {
  SimHarness h(testing::division_b_config(), division_b_referee());
  h.place_robot(kBlue1, -1.5, 1.0, 0.0);
  h.place_robot(kYellow1, 0.0, 1.0, kPi);
  h.place_ball(0.0, -2.0);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  RobotCommand drive;
  drive.id = 1;
  drive.move = GlobalVelocity{3.0, 0.0, 0.0};
  h.keep_commanding(kBlue, drive);
  ASSERT_TRUE(h.run_until([&] { return h.recorder.count(GameEvent::BOT_CRASH_UNIQUE) > 0; }, 2.0));
  const auto& e = h.recorder.first(GameEvent::BOT_CRASH_UNIQUE)->bot_crash_unique();
  EXPECT_EQ(e.by_team(), ::Team::BLUE);
  EXPECT_EQ(e.violator(), 1u);
  EXPECT_GT(e.crash_speed(), 1.5);
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_CRASH_DRAWN), 0);
}

// ---- distances at free kicks -------------------------------------------------------------------

TEST(RefereeFreeKick, DefenderTooCloseResetsTheKickersTime) {
  SyntheticHarness h(division_b_referee());
  h.ball.position = {0.0, 1.0};
  h.add_robot(kBlue, 1, -0.3, 1.0);   // the kicker's team may be close
  h.add_robot(kYellow, 1, 0.3, 1.0);  // 0.3 centre to ball: 0.21 from its side (rules 8.4.3)
  ASSERT_TRUE(h.gc.set_command(Referee_Command_DIRECT_FREE_BLUE));
  h.run_for(3.0);
  const GameEvent* e = h.recorder.first(GameEvent::DEFENDER_TOO_CLOSE_TO_KICK_POINT);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->defender_too_close_to_kick_point().by_team(), ::Team::YELLOW);
  EXPECT_NEAR(e->defender_too_close_to_kick_point().distance(), 0.21, 1e-3);
  // Reported again only after the grace period (rules 8.4.3): at 0, 2 s.
  EXPECT_EQ(h.recorder.count(GameEvent::DEFENDER_TOO_CLOSE_TO_KICK_POINT), 2);
  // The kicking team's 10 s start again with every report.
  EXPECT_GT(h.gc.message().current_action_time_remaining(), 8.9e6);
  EXPECT_EQ(h.gc.message().yellow().foul_counter(), 2u);
  EXPECT_EQ(h.gc.message().command(), Referee_Command_DIRECT_FREE_BLUE);
}

TEST(RefereeFreeKick, DoubleTouchGivesTheOpponentAFreeKick) {
  SyntheticHarness h(division_b_referee());
  h.ball.position = {0.0, 1.0};
  RobotState& kicker = h.add_robot(kBlue, 1, -0.1, 1.0);
  kicker.touching_ball = true;
  h.add_robot(kYellow, 1, 1.5, 1.0);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_DIRECT_FREE_BLUE));
  h.touch(kBlue, 1);
  h.tick();
  h.robot(kBlue, 1).touching_ball = false;
  h.ball.velocity = {1.0, 0.0};
  h.run_for(0.3);  // the ball moved 0.3: in play
  EXPECT_EQ(h.gc.game_state().phase, GamePhase::kRunning);
  h.ball.velocity = {0.0, 0.0};
  h.touch(kBlue, 1);  // the kicker again, before anybody else
  h.tick();
  ASSERT_EQ(h.recorder.count(GameEvent::ATTACKER_DOUBLE_TOUCHED_BALL), 1);
  EXPECT_EQ(h.gc.message().command(), Referee_Command_STOP);
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
  EXPECT_NEAR(h.gc.message().designated_position().x(), 300.0, 20.0);  // where the ball is
}

TEST(RefereeFreeKick, TouchByAnotherRobotEndsTheDoubleTouchRule) {
  SyntheticHarness h(division_b_referee());
  h.ball.position = {0.0, 1.0};
  h.add_robot(kBlue, 1, -0.1, 1.0);
  h.add_robot(kBlue, 2, 1.5, 1.0);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_DIRECT_FREE_BLUE));
  h.touch(kBlue, 1);
  h.tick();
  h.ball.velocity = {1.0, 0.0};
  h.run_for(0.3);
  h.touch(kBlue, 2);
  h.tick();
  h.touch(kBlue, 1);
  h.tick();
  EXPECT_EQ(h.recorder.count(GameEvent::ATTACKER_DOUBLE_TOUCHED_BALL), 0);
}

// ---- defense areas -----------------------------------------------------------------------------

TEST(RefereeDefenseArea, AttackerTouchingTheBallInTheOpponentDefenseArea) {
  SyntheticHarness h(division_b_referee());
  // Blue attacks the goal at +x; yellow's defense area spans x 3.5..4.5, |y| <= 1.
  h.add_robot(kBlue, 1, 4.0, 0.2);
  h.ball.position = {4.1, 0.2};
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  h.touch(kBlue, 1);
  h.tick();
  ASSERT_EQ(h.recorder.count(GameEvent::ATTACKER_TOUCHED_BALL_IN_DEFENSE_AREA), 1);
  EXPECT_EQ(h.recorder.first(GameEvent::ATTACKER_TOUCHED_BALL_IN_DEFENSE_AREA)
                ->attacker_touched_ball_in_defense_area()
                .by_team(),
            ::Team::BLUE);
  EXPECT_EQ(h.gc.message().command(), Referee_Command_FORCE_START);  // non-stopping
  EXPECT_EQ(h.gc.message().blue().foul_counter(), 1u);
}

TEST(RefereeDefenseArea, SecondDefenderTouchingTheBallGivesAPenalty) {
  RefereeConfig rc = division_b_referee();
  rc.team(kYellow).goalkeeper = 0;
  SyntheticHarness h(rc);
  h.add_robot(kYellow, 0, 4.3, 0.0);  // the keeper may
  h.add_robot(kYellow, 2, 4.0, 0.3);  // entirely inside its own defense area
  h.ball.position = {4.1, 0.3};
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  h.touch(kYellow, 0);
  h.tick();
  EXPECT_TRUE(h.recorder.events().empty());
  h.touch(kYellow, 2);
  h.tick();
  ASSERT_EQ(h.recorder.count(GameEvent::DEFENDER_IN_DEFENSE_AREA), 1);
  const Referee& m = h.gc.message();
  EXPECT_EQ(m.command(), Referee_Command_STOP);
  EXPECT_EQ(m.next_command(), Referee_Command_PREPARE_PENALTY_BLUE);
  // Blue shoots at the goal at +x from the mark 6 m in front of it (rules 2.1.3, division B).
  EXPECT_FLOAT_EQ(m.designated_position().x(), -1500.0f);
  EXPECT_FLOAT_EQ(m.designated_position().y(), 0.0f);
  EXPECT_EQ(m.yellow().foul_counter(), 0u);  // rules 8.4.1: no foul counted
}

TEST(RefereeDefenseArea, PenaltyKickIsPreparedTakenAndTimesOut) {
  RefereeConfig rc = division_b_referee();
  rc.team(kYellow).goalkeeper = 0;
  SyntheticHarness h(rc);
  h.add_robot(kYellow, 0, 4.3, 0.0);
  h.add_robot(kYellow, 2, 4.0, 0.3);
  h.add_robot(kBlue, 1, -2.0, 1.0);
  h.ball.position = {4.1, 0.3};
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  h.touch(kYellow, 2);
  h.tick();
  // Everybody but the keeper and the kicker 1 m behind the ball, the keeper on its goal line.
  h.robot(kYellow, 2).position = {-3.0, 1.0};
  h.robot(kYellow, 0).position = {4.45, 0.0};
  h.robot(kBlue, 1).position = {-2.1, 0.0};  // the kicker, 0.5 from the ball in STOP
  ASSERT_TRUE(h.run_until(
      [&] { return h.gc.message().command() == Referee_Command_PREPARE_PENALTY_BLUE; }, 6.0));
  EXPECT_LT((h.ball.position - Vec2(-1.5, 0.0)).norm(), 1e-6);  // on the mark
  ASSERT_TRUE(
      h.run_until([&] { return h.gc.message().command() == Referee_Command_NORMAL_START; }, 3.0));
  EXPECT_EQ(h.gc.game_state().phase, GamePhase::kPenalty);
  // Rules 5.3.5: not decided after 10 s, the penalty kick failed; goal kick for yellow.
  ASSERT_TRUE(
      h.run_until([&] { return h.recorder.count(GameEvent::PENALTY_KICK_FAILED) > 0; }, 10.5));
  EXPECT_EQ(h.gc.message().command(), Referee_Command_STOP);
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
}

TEST(RefereeDefenseArea, TooCloseToTheOpponentDefenseAreaInStop) {
  SyntheticHarness h(division_b_referee());
  h.add_robot(kBlue, 1, 3.3, 0.0);  // 0.105 from yellow's defense area
  h.ball.position = {1.0, 1.0};
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  ASSERT_TRUE(h.gc.set_command(Referee_Command_STOP));
  h.run_for(1.9);
  EXPECT_TRUE(h.recorder.events().empty());  // rules 8.4.1: 2 s grace
  h.run_for(0.2);
  ASSERT_EQ(h.recorder.count(GameEvent::ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA), 1);
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
}

// ---- dribbling ---------------------------------------------------------------------------------

TEST(RefereeDribbling, MoreThanOneMetreStopsTheGame) {
  SyntheticHarness h(division_b_referee());
  RobotState& r = h.add_robot(kBlue, 1, -0.1, 0.0);
  r.touching_ball = true;
  h.ball.position = {0.0, 0.0};
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  h.ball.velocity = {1.0, 0.0};
  h.run_for(0.95);
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_DRIBBLED_BALL_TOO_FAR), 0);
  h.run_for(0.15);
  ASSERT_EQ(h.recorder.count(GameEvent::BOT_DRIBBLED_BALL_TOO_FAR), 1);
  EXPECT_EQ(h.gc.message().command(), Referee_Command_STOP);
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
}

// ---- foul counter ------------------------------------------------------------------------------

TEST(RefereeFouls, EveryThirdFoulIsAYellowCard) {
  SyntheticHarness h(division_b_referee());
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  for (int i = 0; i < 3; ++i) {
    h.events.push_back(kick_event(kBlue0, 7.0));
    h.tick();
  }
  ASSERT_EQ(h.recorder.count(GameEvent::MULTIPLE_FOULS), 1);
  EXPECT_EQ(h.recorder.first(GameEvent::MULTIPLE_FOULS)->multiple_fouls().caused_game_events_size(),
            3);
  const Referee& m = h.gc.message();
  EXPECT_EQ(m.blue().foul_counter(), 3u);
  EXPECT_EQ(m.blue().yellow_cards(), 1u);
  ASSERT_EQ(m.blue().yellow_card_times_size(), 1);
  EXPECT_NEAR(m.blue().yellow_card_times(0), 120e6, 0.05e6);  // rules 5.5.1
  EXPECT_EQ(m.blue().max_allowed_bots(), 5u);
  h.run_for(1.0);  // card time counts while the ball is in play
  EXPECT_NEAR(m.blue().yellow_card_times(0), 119e6, 0.05e6);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_STOP));
  h.run_for(1.0);
  EXPECT_NEAR(m.blue().yellow_card_times(0), 119e6, 0.05e6);
}

TEST(RefereeFouls, DisabledEventsAreNotReported) {
  RefereeConfig rc = division_b_referee();
  rc.disabled_game_events = {GameEvent::BOT_KICKED_BALL_TOO_FAST};
  SyntheticHarness h(rc);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  h.events.push_back(kick_event(kBlue0, 7.0));
  h.tick();
  EXPECT_TRUE(h.recorder.events().empty());
}

}  // namespace
}  // namespace susano::sim
