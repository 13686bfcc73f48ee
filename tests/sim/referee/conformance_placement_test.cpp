// Conformance: ball placement by the teams (rules 5.2) and its interference (rules 8.4.3), and
// who places by default in each division.
#include <gtest/gtest.h>

#include "referee_test_util.h"
#include "sim/referee/game_events.h"

namespace susano::sim {
namespace {

using testing::SyntheticHarness;

constexpr TeamColor kBlue = TeamColor::kBlue;
constexpr TeamColor kYellow = TeamColor::kYellow;
constexpr double kMm = 1000.0;

RefereeConfig teams_place() {
  RefereeConfig rc = RefereeConfig::for_division(Division::kB);
  rc.automatic_ball_placement = false;
  return rc;
}

Vec2 designated(const Referee& m) {
  return {m.designated_position().x() / kMm, m.designated_position().y() / kMm};
}

/// Yellow played the ball over the touch line at (1, 3.1); the ball lies out there. Blue is to
/// place it for its free kick at the throw-in position (1, 2.8).
class ConformancePlacement : public ::testing::Test {
 protected:
  ConformancePlacement() : h(teams_place()) {
    h.add_robot(kBlue, 1, -1.0, 0.0);
    h.add_robot(kYellow, 1, 2.0, -1.0);
    h.ball.position = {1.0, 2.0};
  }
  void start_placement() {
    ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
    h.tick();
    h.ball.position = {1.0, 3.1};
    h.gc.add_game_event(game_events::ball_left_field(GameEvent::BALL_LEFT_FIELD_TOUCH_LINE,
                                                     RobotId{kYellow, 1}, {1.0, 3.05}));
    ASSERT_TRUE(h.run_until(
        [&] { return h.gc.message().command() == Referee_Command_BALL_PLACEMENT_BLUE; }, 1.0));
    target = designated(h.gc.message());
    start = h.time;
  }
  SyntheticHarness h;
  Vec2 target = Vec2::Zero();
  double start = 0.0;
};

TEST_F(ConformancePlacement, SucceedsWithinFifteenCentimetresOnceTheBallIsStill) {
  // Rules 5.2: placed when the ball is stationary within 0.15 m of the target, no robot within
  // 0.05 m of it before the placing team's own free kick, and not before 2 s.
  start_placement();
  EXPECT_NEAR(target.x(), 1.0, 1e-3);
  EXPECT_NEAR(target.y(), 2.8, 1e-3);
  EXPECT_NEAR(h.gc.message().current_action_time_remaining(), 30e6, 0.05e6);  // 30 s
  h.ball.position = target + Vec2(0.16, 0.0);                                 // just outside
  h.robot(kBlue, 1).position = target + Vec2(0.0, -0.25);
  h.run_for(3.0);
  EXPECT_EQ(h.recorder.count(GameEvent::PLACEMENT_SUCCEEDED), 0);
  h.ball.position = target + Vec2(0.14, 0.0);
  ASSERT_TRUE(
      h.run_until([&] { return h.recorder.count(GameEvent::PLACEMENT_SUCCEEDED) == 1; }, 0.1));
  EXPECT_GT(h.time - start, 2.0);
  ASSERT_TRUE(h.run_until(
      [&] { return h.gc.message().command() == Referee_Command_DIRECT_FREE_BLUE; }, 1.0));
}

TEST_F(ConformancePlacement, NotWhileTheBallRollsOrARobotIsAtTheBall) {
  start_placement();
  h.ball.position = target;
  h.ball.velocity = {0.0, 0.1};  // rolling
  h.robot(kBlue, 1).position = target + Vec2(0.0, -0.25);
  h.run_for(3.0);
  h.ball.velocity = Vec2::Zero();
  h.ball.position = target;
  h.robot(kBlue, 1).position = target + Vec2(0.0, -0.12);  // its side 0.03 from the ball
  h.run_for(1.0);
  EXPECT_EQ(h.recorder.count(GameEvent::PLACEMENT_SUCCEEDED), 0);
  h.robot(kBlue, 1).position = target + Vec2(0.0, -0.2);
  ASSERT_TRUE(
      h.run_until([&] { return h.recorder.count(GameEvent::PLACEMENT_SUCCEEDED) == 1; }, 0.1));
}

TEST_F(ConformancePlacement, FailsAfterThirtySecondsAndTheOtherTeamPlaces) {
  // Rules 5.2: 30 s to place; a failure counts against the team, and the other team places.
  start_placement();
  h.run_for(29.9);
  EXPECT_EQ(h.gc.message().command(), Referee_Command_BALL_PLACEMENT_BLUE);
  ASSERT_TRUE(h.run_until(
      [&] { return h.gc.message().command() == Referee_Command_BALL_PLACEMENT_YELLOW; }, 0.5));
  EXPECT_EQ(h.recorder.count(GameEvent::PLACEMENT_FAILED), 1);
  EXPECT_EQ(h.gc.message().blue().ball_placement_failures(), 1u);
}

TEST_F(ConformancePlacement, AParkedRobotInterferesOnceAndThePlacementStillEnds) {
  // Rules 8.4.3 Ball Placement Interference: more than 2 s within 0.5 m of the line from the
  // ball to the target is a foul and adds 10 s; a robot is reported once per stay (TIGERs'
  // autoref), so a robot parked on the line gives the placing team 40 s, not for ever.
  start_placement();
  h.robot(kYellow, 1).position = (h.ball.position + target) / 2.0;
  h.run_for(2.5);
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_INTERFERED_PLACEMENT), 1);
  EXPECT_EQ(h.gc.foul_count(kYellow), 1u);
  h.run_for(35.0);
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_INTERFERED_PLACEMENT), 1);
  ASSERT_TRUE(h.run_until([&] { return h.recorder.count(GameEvent::PLACEMENT_FAILED) > 0; }, 5.0));
  EXPECT_NEAR(h.time - start, 40.0, 0.1);
}

TEST_F(ConformancePlacement, ARobotThatLeavesAndComesBackInterferesAgain) {
  start_placement();
  RobotState& parked = h.robot(kYellow, 1);
  const Vec2 on_line = (h.ball.position + target) / 2.0;
  parked.position = on_line;
  h.run_for(2.5);
  parked.position = on_line + Vec2(2.0, 0.0);  // leaves
  h.run_for(1.0);
  parked.position = on_line;  // and comes back
  h.run_for(2.5);
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_INTERFERED_PLACEMENT), 2);
  EXPECT_EQ(h.gc.foul_count(kYellow), 1u);  // one foul per placement (rules 8.4.3)
  EXPECT_NEAR(h.gc.message().current_action_time_remaining(), (50.0 - 6.0) * 1e6, 0.1e6);
}

TEST_F(ConformancePlacement, TheRefereeTakesOverAPlacementThatInterferenceKeepsGoing) {
  // Rules 8.4.3, note: a robot that keeps interfering is the human referee's to handle, by
  // placing the ball manually. Susano stops the placement after max_placement_time (50 s) and
  // places the ball itself; the placing team has not failed, its free kick follows.
  start_placement();
  const Vec2 on_line = (h.ball.position + target) / 2.0;
  for (std::uint32_t id = 2; id <= 4; ++id) h.add_robot(kYellow, id, on_line.x() + 2.0, 0.0);
  for (std::uint32_t id = 2; id <= 4; ++id) {
    h.robot(kYellow, id).position = on_line + Vec2(0.05 * id, 0.0);  // one more on the line
    h.run_for(2.5);
  }
  EXPECT_EQ(h.recorder.count(GameEvent::BOT_INTERFERED_PLACEMENT), 3);
  ASSERT_TRUE(h.run_until([&] { return h.gc.message().command() == Referee_Command_STOP; }, 50.0));
  EXPECT_NEAR(h.time - start, 50.0, 0.1);
  EXPECT_EQ(h.recorder.count(GameEvent::PLACEMENT_FAILED), 0);
  EXPECT_EQ(h.gc.message().blue().ball_placement_failures(), 0u);
  for (std::uint32_t id = 1; id <= 4; ++id) h.robot(kYellow, id).position = {-2.0, -0.5 * id};
  ASSERT_TRUE(h.run_until(
      [&] { return h.gc.message().command() == Referee_Command_DIRECT_FREE_BLUE; }, 5.0));
  EXPECT_LT((h.ball.position - target).norm(), 0.01);  // placed by the referee
}

TEST(ConformancePlacementDefaults, TeamsPlaceInDivisionAAndTheSimulatorInB) {
  // Rules 5.2: ball placement by the teams is mandatory in division A, optional in B.
  EXPECT_FALSE(RefereeConfig::for_division(Division::kA).automatic_ball_placement);
  EXPECT_TRUE(RefereeConfig::for_division(Division::kB).automatic_ball_placement);
  RefereeEngine a(RefereeConfig::for_division(Division::kA));
  EXPECT_TRUE(a.message().blue().can_place_ball());
  RefereeEngine b(RefereeConfig::for_division(Division::kB));
  EXPECT_FALSE(b.message().blue().can_place_ball());
}

}  // namespace
}  // namespace susano::sim
