// Placement positions by the rules (5.2, 5.3.3, 6.1.1, 6.2) for both divisions.
#include <gtest/gtest.h>

#include "common/geometry.h"
#include "sim/referee/ball_placement.h"
#include "sim/referee/game_events.h"

namespace susano::sim {
namespace {

constexpr double kTol = 1e-9;

struct Division_ {
  FieldGeometry g;
  RuleParams r;
};

Division_ division(Division d) {
  return {FieldGeometry::for_division(d), RuleParams::for_division(d)};
}

TEST(BallPlacement, ThrowInIsPointTwoInsideTheTouchLine) {
  const auto [g, r] = division(Division::kB);
  const Vec2 p = throw_in_position({1.3, 3.1}, g, r);
  EXPECT_NEAR(p.x(), 1.3, kTol);
  EXPECT_NEAR(p.y(), 2.8, kTol);
  // Near a corner: at least 0.2 from the goal line as well (rules 6.1.1).
  const Vec2 q = throw_in_position({-4.49, -3.05}, g, r);
  EXPECT_NEAR(q.x(), -4.3, kTol);
  EXPECT_NEAR(q.y(), -2.8, kTol);
}

TEST(BallPlacement, GoalKickAndCornerKickPositions) {
  for (const Division d : {Division::kA, Division::kB}) {
    const auto [g, r] = division(d);
    const Vec2 goal_kick = goal_line_restart_position({g.half_length() + 0.1, -0.8}, true, g, r);
    EXPECT_NEAR(goal_kick.x(), g.half_length() - 1.0, kTol);  // rules 6.2.1
    EXPECT_NEAR(goal_kick.y(), -(g.half_width() - 0.2), kTol);
    const Vec2 corner = goal_line_restart_position({-g.half_length() - 0.1, 0.8}, false, g, r);
    EXPECT_NEAR(corner.x(), -(g.half_length() - 0.2), kTol);  // rules 6.2.2
    EXPECT_NEAR(corner.y(), g.half_width() - 0.2, kTol);
  }
}

TEST(BallPlacement, GoalKickForTheTeamWhoseGoalLineWasCrossed) {
  // Blue on the negative half: a ball over the -x goal line is a goal kick for blue.
  EXPECT_TRUE(is_goal_kick(TeamColor::kBlue, -4.6, false));
  EXPECT_FALSE(is_goal_kick(TeamColor::kBlue, 4.6, false));
  EXPECT_TRUE(is_goal_kick(TeamColor::kYellow, 4.6, false));
  EXPECT_TRUE(is_goal_kick(TeamColor::kBlue, 4.6, true));
}

TEST(BallPlacement, FreeKickPositionKeepsAwayFromLinesAndDefenseAreas) {
  const auto [g, r] = division(Division::kA);
  // Rules 5.3.3: 0.2 from the field lines.
  const Vec2 a = valid_free_kick_position({-5.95, 4.49}, g, r);
  EXPECT_NEAR(a.x(), -5.8, kTol);
  EXPECT_NEAR(a.y(), 4.3, kTol);
  // 1 m from the defense area (depth 1.8, width 3.6): moved along the shorter way.
  const Vec2 b = valid_free_kick_position({5.0, 0.5}, g, r);
  EXPECT_NEAR(b.x(), 6.0 - 1.8 - 1.0, kTol);
  EXPECT_NEAR(b.y(), 0.5, kTol);
  const Vec2 c = valid_free_kick_position({5.5, 2.5}, g, r);
  EXPECT_NEAR(c.x(), 5.5, kTol);
  EXPECT_NEAR(c.y(), 1.8 + 1.0, kTol);
  // A valid position stays.
  const Vec2 d = valid_free_kick_position({1.0, -2.0}, g, r);
  EXPECT_NEAR((d - Vec2(1.0, -2.0)).norm(), 0.0, kTol);
}

TEST(BallPlacement, PenaltyMarkInFrontOfTheAttackedGoal) {
  const auto [g, r] = division(Division::kA);
  // Blue on the negative half attacks +x: the mark 8 m in front of that goal (rules 2.1.3).
  EXPECT_NEAR(penalty_kick_position(TeamColor::kBlue, false, g).x(), 6.0 - 8.0, kTol);
  EXPECT_NEAR(penalty_kick_position(TeamColor::kYellow, false, g).x(), -6.0 + 8.0, kTol);
}

TEST(BallPlacement, PositionPerEvent) {
  const auto [g, r] = division(Division::kB);
  const std::optional<Vec2> none;
  const GameEvent out = game_events::ball_left_field(GameEvent::BALL_LEFT_FIELD_GOAL_LINE,
                                                     RobotId{TeamColor::kBlue, 2}, {4.53, 1.0});
  // Blue touched last, yellow defends +x: goal kick for yellow.
  const auto p = placement_position_for_event(out, none, g, r, false);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x(), 3.5, kTol);
  EXPECT_NEAR(p->y(), 2.8, kTol);
  // A goal: the centre mark.
  game_events::GoalInfo info;
  const auto centre =
      placement_position_for_event(game_events::goal(GameEvent::GOAL, info), none, g, r, false);
  EXPECT_NEAR(centre->norm(), 0.0, kTol);
  // A non-stopping foul keeps what there is.
  const Vec2 current(1.0, 1.0);
  const auto kept = placement_position_for_event(
      game_events::bot_kicked_ball_too_fast(TeamColor::kBlue, 1, {0.0, 0.0}, 7.0, false), current,
      g, r, false);
  EXPECT_NEAR((*kept - current).norm(), 0.0, kTol);
}

TEST(BallPlacement, NoPlacementNeededForAStillBallNearTheTarget) {
  const auto [g, r] = division(Division::kB);
  constexpr double kSteady = 0.2;
  BallState ball;
  ball.position = {1.0, 1.0};
  EXPECT_FALSE(placement_required(ball, {1.5, 1.2}, g, r, kSteady));
  EXPECT_TRUE(placement_required(ball, {2.5, 1.0}, g, r, kSteady));  // more than 1 m (rules 5.2)
  ball.velocity = {0.5, 0.0};
  EXPECT_TRUE(placement_required(ball, {1.5, 1.2}, g, r, kSteady));  // moving
  ball.velocity.setZero();
  ball.position = {4.6, 2.0};
  EXPECT_TRUE(placement_required(ball, {4.3, 2.2}, g, r, kSteady));  // outside the field
  ball.position = {3.0, 0.5};
  EXPECT_TRUE(placement_required(ball, {2.5, 0.5}, g, r, kSteady));  // 0.5 from a defense area
}

}  // namespace
}  // namespace susano::sim
