// Conformance: how the game restarts: where the ball goes for each restart, how long the kicking
// team has, and which restart wins when more happens while the game is stopped.
#include <gtest/gtest.h>

#include "referee_test_util.h"
#include "sim/referee/game_events.h"

namespace susano::sim {
namespace {

using testing::SyntheticHarness;

constexpr TeamColor kBlue = TeamColor::kBlue;
constexpr TeamColor kYellow = TeamColor::kYellow;
constexpr double kMm = 1000.0;

RefereeConfig division(Division d) {
  return RefereeConfig::for_division(d);
}

Vec2 designated(const Referee& m) {
  return {m.designated_position().x() / kMm, m.designated_position().y() / kMm};
}

/// The game running, the ball at `ball`, one robot per team far from it. Blue defends -x.
void running(SyntheticHarness& h, const Vec2& ball) {
  h.add_robot(kBlue, 1, -3.0, -2.0);
  h.add_robot(kYellow, 1, 3.0, -2.0);
  h.ball.position = ball;
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  h.tick();
}

TEST(ConformanceRestart, FreeKickMustBeTakenInFiveSecondsInAAndTenInB) {
  // Rules 5.4: after 5 s (A) or 10 s (B) the ball is in play even if the kicker did not touch it.
  for (const auto& [d, limit] : {std::pair{Division::kA, 5.0}, std::pair{Division::kB, 10.0}}) {
    SyntheticHarness h(division(d));
    h.add_robot(kBlue, 1, -1.0, 0.0);
    h.add_robot(kYellow, 1, 2.0, 0.0);
    h.ball.position = {0.5, 0.5};
    ASSERT_TRUE(h.gc.set_command(Referee_Command_DIRECT_FREE_BLUE));
    h.run_for(limit - 0.1);
    EXPECT_EQ(h.gc.game_state().phase, GamePhase::kFreeKick) << limit;
    h.run_for(0.2);
    EXPECT_EQ(h.gc.game_state().phase, GamePhase::kRunning) << limit;
  }
}

TEST(ConformanceRestart, ThrowInTwentyCentimetresInsideTheTouchLine) {
  // Rules 6.1.1 and 5.3.3: the throw-in is 0.2 m inside the touch line where the ball left, and
  // at least 0.2 m from the goal lines.
  SyntheticHarness h(division(Division::kB));
  running(h, {4.4, 2.9});
  h.gc.add_game_event(game_events::ball_left_field(GameEvent::BALL_LEFT_FIELD_TOUCH_LINE,
                                                   RobotId{kBlue, 1}, {4.45, 3.03}));
  const Vec2 p = designated(h.gc.message());
  EXPECT_NEAR(p.x(), 4.5 - 0.2, 1e-3);
  EXPECT_NEAR(p.y(), 3.0 - 0.2, 1e-3);
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
}

TEST(ConformanceRestart, GoalKickAndCornerKick) {
  // Rules 6.2.1: a goal kick 1 m from the goal line and 0.2 m from the touch line; rules 6.2.2:
  // a corner kick 0.2 m from both, on the side where the ball left.
  {
    SyntheticHarness h(division(Division::kB));
    running(h, {4.4, -1.0});
    // Blue (attacking +x) plays it over yellow's goal line: goal kick for yellow.
    h.gc.add_game_event(game_events::ball_left_field(GameEvent::BALL_LEFT_FIELD_GOAL_LINE,
                                                     RobotId{kBlue, 1}, {4.55, -1.0}));
    const Vec2 p = designated(h.gc.message());
    EXPECT_NEAR(p.x(), 4.5 - 1.0, 1e-3);
    EXPECT_NEAR(p.y(), -(3.0 - 0.2), 1e-3);
    EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
  }
  {
    SyntheticHarness h(division(Division::kB));
    running(h, {4.4, -1.0});
    // Yellow plays it over its own goal line: corner kick for blue.
    h.gc.add_game_event(game_events::ball_left_field(GameEvent::BALL_LEFT_FIELD_GOAL_LINE,
                                                     RobotId{kYellow, 1}, {4.55, -1.0}));
    const Vec2 p = designated(h.gc.message());
    EXPECT_NEAR(p.x(), 4.5 - 0.2, 1e-3);
    EXPECT_NEAR(p.y(), -(3.0 - 0.2), 1e-3);
    EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_BLUE);
  }
}

TEST(ConformanceRestart, FreeKickOneMetreFromTheDefenseAreas) {
  // Rules 5.3.3: a free kick position keeps 0.2 m from the field lines and 1 m from either
  // defense area; otherwise the closest valid position is used.
  SyntheticHarness h(division(Division::kB));
  running(h, {3.8, 0.2});
  h.gc.add_game_event(game_events::bot_dribbled_ball_too_far(kYellow, 1, {3.8, 0.2}, {3.8, 1.3}));
  const Vec2 p = designated(h.gc.message());
  // Yellow's defense area reaches x 3.5, |y| 1: the closest valid point is 1 m in front of it.
  EXPECT_NEAR(p.x(), 4.5 - 1.0 - 1.0, 1e-3);
  EXPECT_NEAR(p.y(), 0.2, 1e-3);
}

TEST(ConformanceRestart, KickoffFromTheCentreAfterAGoalAndPenaltyFromTheMark) {
  // Rules 5.3.1 and 5.3.5: the referee places the ball on the centre mark for a kickoff and on
  // the penalty mark for a penalty kick.
  {
    SyntheticHarness h(division(Division::kB));
    running(h, {2.0, 0.0});
    game_events::GoalInfo info;
    info.by_team = kBlue;
    info.location = Vec2(4.55, 0.0);
    h.gc.add_game_event(game_events::goal(GameEvent::GOAL, info));
    EXPECT_EQ(h.gc.message().next_command(), Referee_Command_PREPARE_KICKOFF_YELLOW);
    EXPECT_NEAR(designated(h.gc.message()).norm(), 0.0, 1e-6);
  }
  {
    SyntheticHarness h(division(Division::kB));
    running(h, {-4.0, 0.2});
    h.gc.add_game_event(game_events::defender_in_defense_area(kBlue, 2, {-4.0, 0.0}, 0.1));
    EXPECT_EQ(h.gc.message().next_command(), Referee_Command_PREPARE_PENALTY_YELLOW);
    // Yellow attacks blue's goal at -x; division B's mark is 6 m from the goal centre.
    EXPECT_NEAR(designated(h.gc.message()).x(), -4.5 + 6.0, 1e-3);
    EXPECT_NEAR(designated(h.gc.message()).y(), 0.0, 1e-3);
  }
}

TEST(ConformanceRestart, APendingKickoffIsKept) {
  // GC: once a goal made the next command a kickoff, a foul in the STOP before it does not turn
  // it into a free kick, nor move the ball off the centre mark.
  SyntheticHarness h(division(Division::kB));
  running(h, {2.0, 0.0});
  game_events::GoalInfo info;
  info.by_team = kBlue;
  info.location = Vec2(4.55, 0.0);
  h.gc.add_game_event(game_events::goal(GameEvent::GOAL, info));
  h.gc.add_game_event(
      game_events::attacker_too_close_to_defense_area(kYellow, 1, {-3.3, 0.5}, 0.1, {2.0, 0.0}));
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_PREPARE_KICKOFF_YELLOW);
  EXPECT_NEAR(designated(h.gc.message()).norm(), 0.0, 1e-6);
  EXPECT_EQ(h.gc.foul_count(kYellow), 1u);  // the foul still counts
}

TEST(ConformanceRestart, APendingPenaltyIsKept) {
  // GC: one ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA in the STOP before a penalty kick used to turn
  // it into a free kick for the other team.
  SyntheticHarness h(division(Division::kB));
  running(h, {-4.0, 0.2});
  h.gc.add_game_event(game_events::defender_in_defense_area(kBlue, 2, {-4.0, 0.0}, 0.1));
  h.gc.add_game_event(
      game_events::attacker_too_close_to_defense_area(kYellow, 1, {-3.3, 0.5}, 0.1, {-4.0, 0.2}));
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_PREPARE_PENALTY_YELLOW);
  EXPECT_NEAR(designated(h.gc.message()).x(), 1.5, 1e-3);
}

TEST(ConformanceRestart, DoubleTouchRestartsFromTheSpotOfTheKick) {
  // Rules 8.2: the kicker touched the ball again before anybody else: a free kick for the other
  // team from the same ball position, the spot of the free kick.
  SyntheticHarness h(division(Division::kB));
  h.ball.position = {1.0, -1.0};
  h.add_robot(kBlue, 1, 0.9, -1.0);
  h.add_robot(kYellow, 1, 3.0, 1.0);
  ASSERT_TRUE(h.gc.set_command(Referee_Command_DIRECT_FREE_BLUE));
  h.tick();
  h.kick(kBlue, 1, 1.0);
  h.run_for(0.5);  // the ball rolled 0.5 m: in play
  h.ball.velocity = Vec2::Zero();
  h.touch(kBlue, 1);
  h.tick();
  ASSERT_EQ(h.recorder.count(GameEvent::ATTACKER_DOUBLE_TOUCHED_BALL), 1);
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
  EXPECT_NEAR(designated(h.gc.message()).x(), 1.0, 1e-3);
  EXPECT_NEAR(designated(h.gc.message()).y(), -1.0, 1e-3);
}

TEST(ConformanceRestart, FailedPenaltyIsAGoalKickAtTheDefendedGoal) {
  // Rules 5.3.5: a penalty kick that does not score continues with a goal kick for the
  // defending team, on its half, wherever the ball ended (here back over the halfway line).
  SyntheticHarness h(division(Division::kB));
  h.add_robot(kBlue, 1, -3.0, 0.0);
  h.add_robot(kYellow, 0, 4.45, 0.0);  // yellow's keeper on its goal line
  ASSERT_TRUE(h.gc.set_command(Referee_Command_STOP));
  ASSERT_TRUE(h.gc.set_next_command(Referee_Command_PREPARE_PENALTY_BLUE));
  h.gc.set_command(Referee_Command_PREPARE_PENALTY_BLUE);
  h.ball.position = {-1.5, 0.0};
  h.gc.set_command(Referee_Command_NORMAL_START);
  h.ball.position = {-2.5, 0.4};  // the ball went the wrong way
  ASSERT_TRUE(
      h.run_until([&] { return h.recorder.count(GameEvent::PENALTY_KICK_FAILED) > 0; }, 11.0));
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
  EXPECT_NEAR(designated(h.gc.message()).x(), 4.5 - 1.0, 1e-3);
  EXPECT_NEAR(designated(h.gc.message()).y(), 3.0 - 0.2, 1e-3);
}

}  // namespace
}  // namespace susano::sim
