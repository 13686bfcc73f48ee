// Conformance: goals (rules 7), penalty kicks (rules 5.3.5) and the ball leaving the field over
// a line or over the field's boundary (rules 6, 8.4.1 Boundary Crossing).
#include <gtest/gtest.h>

#include <functional>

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

void running(SyntheticHarness& h, const Vec2& ball) {
  h.ball.position = ball;
  ASSERT_TRUE(h.gc.set_command(Referee_Command_FORCE_START));
  h.tick();
}

/// Ticks until `done` or `seconds`, setting the ball's height from its position first.
bool run_with_height(SyntheticHarness& h, const std::function<double(const Vec2&)>& height,
                     const std::function<bool()>& done, double seconds) {
  const double end = h.time + seconds;
  while (h.time < end - 1e-9) {
    h.ball.z = height(h.ball.position);
    h.tick();
    if (done()) return true;
  }
  return false;
}

/// Blue shoots from (3.1, 0), in front of yellow's defense area, into yellow's goal at +x; the
/// ball rises to `apex` [m] on the way.
const GameEvent* shot_into_the_goal(SyntheticHarness& h, double apex) {
  h.add_robot(kBlue, 1, 3.0, 0.0);
  h.add_robot(kYellow, 1, 0.0, 2.0);
  running(h, {3.1, 0.0});
  h.touch(kBlue, 1);
  h.ball.velocity = {2.0, 0.0};
  const auto height = [&](const Vec2& p) { return p.x() < 4.3 ? apex : 0.0; };
  const auto decided = [&] {
    return h.recorder.count(GameEvent::GOAL) + h.recorder.count(GameEvent::INVALID_GOAL) > 0;
  };
  if (!run_with_height(h, height, decided, 2.0)) return nullptr;
  const GameEvent* goal = h.recorder.first(GameEvent::GOAL);
  return goal != nullptr ? goal : h.recorder.first(GameEvent::INVALID_GOAL);
}

TEST(ConformanceGoals, AGoalCountsOnlyIfTheBallStayedAtOrBelowFifteenCentimetres) {
  // Rules 7: after the scoring team's last touch the ball must not have been higher than 0.15 m.
  {
    SyntheticHarness h(division(Division::kB));
    const GameEvent* goal = shot_into_the_goal(h, 0.14);
    ASSERT_NE(goal, nullptr);
    EXPECT_EQ(goal->type(), GameEvent::GOAL);
    EXPECT_EQ(h.gc.score(kBlue), 1u);
  }
  {
    SyntheticHarness h(division(Division::kB));
    const GameEvent* goal = shot_into_the_goal(h, 0.155);
    ASSERT_NE(goal, nullptr);
    EXPECT_EQ(goal->type(), GameEvent::INVALID_GOAL);
    EXPECT_EQ(h.gc.score(kBlue), 0u);
    // As a ball over the goal line: goal kick for yellow (rules 7).
    EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
  }
}

TEST(ConformanceGoals, AGoalHaltsTheGameThenTheOtherTeamKicksOff) {
  // GC POSSIBLE_GOAL: the game is halted for the human referee, the goal auto-approved; the
  // game controller resumes with STOP and the other team's kickoff (rules 5.3.1).
  SyntheticHarness h(division(Division::kB));
  const std::uint32_t counter = h.gc.message().command_counter();
  ASSERT_NE(shot_into_the_goal(h, 0.0), nullptr);
  EXPECT_EQ(h.gc.message().command(), Referee_Command_HALT);
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_PREPARE_KICKOFF_YELLOW);
  ASSERT_TRUE(h.run_until(
      [&] { return h.gc.message().command() == Referee_Command_PREPARE_KICKOFF_YELLOW; }, 10.0));
  std::vector<Referee_Command> after;
  for (const auto& c : h.recorder.commands()) {
    if (c.counter > counter) after.push_back(c.command);
  }
  EXPECT_EQ(after, (std::vector<Referee_Command>{Referee_Command_FORCE_START, Referee_Command_HALT,
                                                 Referee_Command_STOP,
                                                 Referee_Command_PREPARE_KICKOFF_YELLOW}));
}

TEST(ConformanceGoals, AnAimlessKickOnlyInDivisionB) {
  // Rules 6.2.3 (division B only): touched on the own half, then over the opponent goal line
  // outside the goal without another touch: a free kick where it was kicked. In A it is a goal
  // kick as for any ball over the goal line.
  for (const Division d : {Division::kA, Division::kB}) {
    SyntheticHarness h(division(d));
    const FieldGeometry& g = h.gc.config().geometry;
    h.add_robot(kBlue, 1, -1.1, 1.2);
    h.add_robot(kYellow, 1, 0.0, -2.0);
    running(h, {-1.0, 1.2});
    h.touch(kBlue, 1);
    h.ball.velocity = {6.0, 0.0};
    ASSERT_TRUE(h.run_until([&] { return !h.recorder.events().empty(); }, 3.0));
    const GameEvent& e = h.recorder.events().front();
    if (d == Division::kB) {
      EXPECT_EQ(e.type(), GameEvent::AIMLESS_KICK);
      EXPECT_NEAR(designated(h.gc.message()).x(), -1.0, 0.02);
    } else {
      EXPECT_EQ(e.type(), GameEvent::BALL_LEFT_FIELD_GOAL_LINE);
      EXPECT_NEAR(designated(h.gc.message()).x(), g.half_length() - 1.0, 1e-3);
    }
    EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
  }
}

/// A penalty kick for blue (attacking +x) under way: the ball rolls from the mark to the goal.
void penalty_under_way(SyntheticHarness& h) {
  h.add_robot(kBlue, 1, -1.7, 0.0);    // the kicker
  h.add_robot(kYellow, 0, 4.45, 0.0);  // yellow's keeper on its goal line
  ASSERT_TRUE(h.gc.set_command(Referee_Command_STOP));
  h.ball.position = {-1.5, 0.0};
  ASSERT_TRUE(h.gc.set_command(Referee_Command_PREPARE_PENALTY_BLUE));
  h.tick();
  ASSERT_TRUE(h.gc.set_command(Referee_Command_NORMAL_START));
  h.kick(kBlue, 1, 4.0);
  h.run_for(0.3);
}

TEST(ConformanceGoals, APenaltyFailsWhenTheKeeperTurnsTheBallBack) {
  // Rules 5.3.5: no goal when the keeper touches the ball so that it turns by at least 90 deg.
  SyntheticHarness h(division(Division::kB));
  penalty_under_way(h);
  EXPECT_EQ(h.recorder.count(GameEvent::PENALTY_KICK_FAILED), 0);
  h.touch(kYellow, 0);
  h.ball.velocity = {-1.0, 1.5};  // 124 degrees off its path
  h.run_for(0.3);
  ASSERT_EQ(h.recorder.count(GameEvent::PENALTY_KICK_FAILED), 1);
  EXPECT_EQ(h.gc.message().command(), Referee_Command_STOP);
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
}

TEST(ConformanceGoals, APenaltyFailsWhenTheKeeperStopsTheBall) {
  SyntheticHarness h(division(Division::kB));
  penalty_under_way(h);
  h.touch(kYellow, 0);
  h.ball.velocity = Vec2::Zero();
  h.run_for(0.3);
  EXPECT_EQ(h.recorder.count(GameEvent::PENALTY_KICK_FAILED), 1);
}

TEST(ConformanceGoals, ABallThatTurnsWithoutTheKeeperIsStillInPlay) {
  // The turn is the keeper's only when a defender touched the ball last (TIGERs' autoref).
  SyntheticHarness h(division(Division::kB));
  penalty_under_way(h);
  h.ball.velocity = {-1.0, 1.5};
  h.run_for(0.5);
  EXPECT_EQ(h.recorder.count(GameEvent::PENALTY_KICK_FAILED), 0);
  EXPECT_EQ(h.gc.game_state().phase, GamePhase::kPenalty);
}

TEST(ConformanceGoals, ADefendersFoulDuringAPenaltyAwardsTheGoal) {
  // Rules 5.3.5: a goal is awarded if the defending team commits a foul; the game controller
  // awards it (no location, game_events::is_awarded_goal), and the trace says so.
  SyntheticHarness h(division(Division::kB));
  penalty_under_way(h);
  h.collide({kYellow, 0}, {kBlue, 1}, 2.5, 0.0);  // the keeper crashes into the kicker
  h.tick();
  ASSERT_EQ(h.recorder.count(GameEvent::GOAL), 1);
  const GameEvent& goal = *h.recorder.first(GameEvent::GOAL);
  EXPECT_TRUE(game_events::is_awarded_goal(goal));
  EXPECT_NE(goal.goal().message().find("BOT_CRASH_UNIQUE"), std::string::npos);
  EXPECT_EQ(h.gc.score(kBlue), 1u);
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_PREPARE_KICKOFF_YELLOW);
}

TEST(ConformanceGoals, AHalfDoesNotEndBeforeADuePenaltyIsTaken) {
  // Rules 5.3.5: additional time is allowed for a penalty kick at the end of a half.
  RefereeConfig rc = division(Division::kB);
  rc.half_duration = 3.0;
  SyntheticHarness h(rc);
  h.add_robot(kBlue, 0, -4.45, 0.0);   // blue's keeper on its goal line
  h.add_robot(kYellow, 0, 4.45, 0.0);  // yellow's
  running(h, {-4.0, 0.3});
  h.run_for(1.0);
  h.gc.add_game_event(game_events::defender_in_defense_area(kBlue, 3, {-4.0, 0.0}, 0.1));
  ASSERT_TRUE(h.run_until([&] { return h.gc.game_state().phase == GamePhase::kPenalty; }, 10.0));
  h.run_for(5.0);  // 2 s of the half were left
  EXPECT_LT(h.gc.message().stage_time_left(), 0);
  EXPECT_EQ(h.gc.stage(), Referee_Stage_NORMAL_FIRST_HALF);
  ASSERT_TRUE(
      h.run_until([&] { return h.recorder.count(GameEvent::PENALTY_KICK_FAILED) > 0; }, 6.0));
  h.tick();
  EXPECT_EQ(h.gc.stage(), Referee_Stage_NORMAL_HALF_TIME);
}

TEST(ConformanceGoals, AChipOverTheBoundaryIsABoundaryCrossing) {
  // Rules 8.4.1 Boundary Crossing: a robot must not kick the ball over the field boundary (the
  // walls). A free kick for the other team where the ball left the field.
  SyntheticHarness h(division(Division::kB));
  h.add_robot(kBlue, 1, 3.0, 2.4);
  h.add_robot(kYellow, 1, 0.0, -2.0);
  running(h, {3.0, 2.5});
  h.touch(kBlue, 1);
  h.ball.velocity = {0.0, 3.0};
  const auto over_everything = [](const Vec2&) { return 0.3; };
  ASSERT_TRUE(run_with_height(
      h, over_everything, [&] { return !h.recorder.events().empty(); }, 1.0));
  const GameEvent& e = h.recorder.events().front();
  ASSERT_EQ(e.type(), GameEvent::BOUNDARY_CROSSING);
  EXPECT_EQ(e.boundary_crossing().by_team(), ::Team::BLUE);
  EXPECT_NEAR(e.boundary_crossing().location().x(), 3.0, 1e-3);
  EXPECT_GT(h.ball.position.y(), 3.3);  // reported once beyond the wall, not at the line
  EXPECT_EQ(h.recorder.count(GameEvent::BALL_LEFT_FIELD_TOUCH_LINE), 0);
  EXPECT_EQ(h.gc.message().next_command(), Referee_Command_DIRECT_FREE_YELLOW);
  EXPECT_NEAR(designated(h.gc.message()).y(), 3.0 - 0.2, 1e-3);
  EXPECT_EQ(h.gc.foul_count(kBlue), 1u);
}

TEST(ConformanceGoals, AChipThatLandsInsideTheWallsLeftTheFieldAsUsual) {
  SyntheticHarness h(division(Division::kB));
  h.add_robot(kBlue, 1, 3.0, 2.4);
  h.add_robot(kYellow, 1, 0.0, -2.0);
  running(h, {3.0, 2.5});
  h.touch(kBlue, 1);
  h.ball.velocity = {0.0, 1.0};
  const auto lands_at = [](const Vec2& p) { return p.y() < 3.15 ? 0.3 : 0.0; };
  ASSERT_TRUE(run_with_height(
      h, lands_at, [&] { return !h.recorder.events().empty(); }, 2.0));
  const GameEvent& e = h.recorder.events().front();
  ASSERT_EQ(e.type(), GameEvent::BALL_LEFT_FIELD_TOUCH_LINE);
  EXPECT_NEAR(e.ball_left_field_touch_line().location().y(), 3.0 + 0.005 + 0.0215, 0.02);
  EXPECT_EQ(h.recorder.count(GameEvent::BOUNDARY_CROSSING), 0);
  EXPECT_EQ(h.gc.foul_count(kBlue), 0u);
}

}  // namespace
}  // namespace susano::sim
