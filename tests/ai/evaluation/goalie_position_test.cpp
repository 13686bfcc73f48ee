// Keeper positioning in Division B (our goal line at x = -4.5, posts at y = +-0.5): the bisector
// and covering depth with its clamps, a ball off to the side, behind the line; shots on goal and
// where to meet them; when to clear the ball.
#include <gtest/gtest.h>

#include <cmath>

#include "ai/evaluation/goalie_position.h"
#include "test_world.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-6;

FieldGeometry field() {
  return FieldGeometry::division_b();
}

TEST(GoaliePosition, BallStraightInFrontFarAway) {
  // Ball 3 m out: half angle atan(0.5 / 3) = 0.165149; covering needs 3 - 0.09 / sin(0.165149)
  // = 2.452551 m of depth, beyond max_depth 0.4: the keeper stands 0.4 m out, not covering.
  const GoaliePosition g = goalie_position(field(), Vec2(-1.5, 0.0));
  EXPECT_NEAR(g.half_angle, std::atan(0.5 / 3.0), kEps);
  EXPECT_NEAR(g.cover_depth, 2.452551, kEps);
  EXPECT_NEAR(g.aim.x(), -4.5, kEps);
  EXPECT_NEAR(g.aim.y(), 0.0, kEps);
  EXPECT_NEAR(g.position.x(), -4.1, kEps);
  EXPECT_NEAR(g.position.y(), 0.0, kEps);
  EXPECT_FALSE(g.covers);
}

TEST(GoaliePosition, BallCloseIsCovered) {
  // Ball 0.5 m out: half angle pi / 4; covering depth 0.5 - 0.09 / sin(pi / 4) = 0.372721,
  // within [0.1, min(0.4, 0.5 - 0.1115)]: the keeper covers the whole goal there.
  const GoaliePosition g = goalie_position(field(), Vec2(-4.0, 0.0));
  EXPECT_NEAR(g.cover_depth, 0.5 - 0.09 / std::sin(kPi / 4.0), kEps);
  EXPECT_NEAR(g.position.x(), -4.5 + 0.372721, kEps);
  EXPECT_TRUE(g.covers);
}

TEST(GoaliePosition, BallToTheSide) {
  // Ball at (-2.5, 2): the cone's bisector (-0.718065, -0.695976) meets the goal line at
  // y = 0.061524, 2.785263 m from the ball; the keeper 0.4 m up it from there.
  const GoaliePosition g = goalie_position(field(), Vec2(-2.5, 2.0));
  EXPECT_NEAR(g.half_angle, 0.126277, kEps);
  EXPECT_NEAR(g.aim.y(), 0.061524, kEps);
  EXPECT_NEAR(g.depth, 0.4, kEps);
  EXPECT_NEAR(g.position.x(), -4.212774, kEps);
  EXPECT_NEAR(g.position.y(), 0.339914, kEps);
  // On the bisector: the angles to the posts from the ball, split evenly by the keeper.
  const Vec2 b(-2.5, 2.0);
  const double to_keeper = angle_of(g.position - b);
  EXPECT_NEAR(angle_difference(angle_of(Vec2(-4.5, 0.5) - b), to_keeper),
              angle_difference(to_keeper, angle_of(Vec2(-4.5, -0.5) - b)), kEps);
}

TEST(GoaliePosition, BallOnOrBehindTheGoalLine) {
  const GoaliePosition behind = goalie_position(field(), Vec2(-4.6, 1.0));
  EXPECT_NEAR(behind.position.x(), -4.4, kEps);
  EXPECT_NEAR(behind.position.y(), 0.5, kEps);
  const GoaliePosition on = goalie_position(field(), Vec2(-4.5, -0.2));
  EXPECT_NEAR(on.position.y(), -0.2, kEps);
}

BallTrajectory rolling(Vec2 position, Vec2 velocity) {
  return BallTrajectory(fixture::model(), position, velocity,
                        {BallPhase::kRolling, velocity.norm()});
}

TEST(ShotOnGoal, CrossingPointTimeAndSpeed) {
  // Rolling at 4 m/s along -x from (-2.5, 0.3): crosses at (-4.5, 0.3) after 2 m, at
  // (4 - sqrt(16 - 1.32)) / 0.33 = 0.510761 s and sqrt(14.68) = 3.831449 m/s.
  const auto c = shot_on_goal(rolling(Vec2(-2.5, 0.3), Vec2(-4.0, 0.0)), field());
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->point.x(), -4.5, kEps);
  EXPECT_NEAR(c->point.y(), 0.3, kEps);
  EXPECT_NEAR(c->distance, 2.0, kEps);
  EXPECT_NEAR(c->time, 0.510761, kEps);
  EXPECT_NEAR(c->speed, 3.831449, kEps);
}

TEST(ShotOnGoal, NotAShot) {
  // Wide: y = 0.3 + 0.5 = 0.8 at the line, beyond 0.5 + 0.1.
  EXPECT_FALSE(shot_on_goal(rolling(Vec2(-2.5, 0.3), Vec2(-4.0, 1.0)), field()));
  // Just inside the widened post: 0.3 + 0.25 = 0.55.
  EXPECT_TRUE(shot_on_goal(rolling(Vec2(-2.5, 0.3), Vec2(-4.0, 0.5)), field()));
  // Away from our goal, too slow, or stopping short (1 m/s rolls 1 / 0.66 = 1.52 m < 2 m).
  EXPECT_FALSE(shot_on_goal(rolling(Vec2(-2.5, 0.0), Vec2(4.0, 0.0)), field()));
  EXPECT_FALSE(shot_on_goal(rolling(Vec2(-2.5, 0.0), Vec2(-0.4, 0.0)), field()));
  EXPECT_FALSE(shot_on_goal(rolling(Vec2(-2.5, 0.0), Vec2(-1.0, 0.0)), field()));
}

TEST(ShotOnGoal, BlockPointNearestTheKeeperInFrontOfTheGoal) {
  // The shot runs along y = 0.3. The keeper at (-4.2, -0.3) meets it at (-4.2, 0.3); one at
  // (-3, 0) is held to 0.4 m in front of the line; one behind it to 0.1 m.
  const BallTrajectory ball = rolling(Vec2(-2.5, 0.3), Vec2(-4.0, 0.0));
  const GoalCrossing c = *shot_on_goal(ball, field());
  EXPECT_NEAR(shot_block_point(ball, c, Vec2(-4.2, -0.3), field()).x(), -4.2, kEps);
  EXPECT_NEAR(shot_block_point(ball, c, Vec2(-4.2, -0.3), field()).y(), 0.3, kEps);
  EXPECT_NEAR(shot_block_point(ball, c, Vec2(-3.0, 0.0), field()).x(), -4.1, kEps);
  EXPECT_NEAR(shot_block_point(ball, c, Vec2(-4.6, 0.0), field()).x(), -4.4, kEps);
}

TEST(ClearBall, SlowBallInOurDefenseArea) {
  TrackedBall ball;
  ball.visible = true;
  ball.position = Vec2(-4.2, 0.3);
  ball.velocity = Vec2(0.1, 0.0);
  EXPECT_TRUE(ball_to_clear(field(), ball).clear);
  ball.velocity = Vec2(1.0, 0.0);  // moving: not yet
  EXPECT_FALSE(ball_to_clear(field(), ball).clear);
  EXPECT_TRUE(ball_to_clear(field(), ball).in_area);
  ball.velocity = Vec2::Zero();
  ball.position = Vec2(-3.0, 0.0);  // outside the area (depth 1 m)
  EXPECT_FALSE(ball_to_clear(field(), ball).clear);
  EXPECT_TRUE(ball_to_clear(field(), ball).slow);
  ball.position = Vec2(-4.2, 0.3);
  ball.visible = false;
  EXPECT_FALSE(ball_to_clear(field(), ball).clear);
  ball.visible = true;
  ball.flying = true;  // a chip coming down over the area: not yet
  EXPECT_FALSE(ball_to_clear(field(), ball).clear);
}

TEST(ClearBall, ABallOnOurGoalLineSeenJustBehindItIsStillTheKeepers) {
  // On the line is in (rules); the tracker sees such a ball a little off, here 1.6 cm behind
  // the line's outer edge beside the goal: the referee counts it in our area.
  TrackedBall ball;
  ball.visible = true;
  const double line = -field().half_length() - field().line_thickness / 2.0;
  ball.position = Vec2(line - 0.016, 0.8);
  ASSERT_FALSE(field().ball_out(ball.position));
  EXPECT_TRUE(ball_to_clear(field(), ball).clear);
  // Out: not the keeper's to clear.
  ball.position = Vec2(line - field().ball_radius - 0.01, 0.8);
  ASSERT_TRUE(field().ball_out(ball.position));
  EXPECT_FALSE(ball_to_clear(field(), ball).in_area);
}

}  // namespace
}  // namespace susano::ai
