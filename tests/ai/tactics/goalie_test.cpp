// The keeper's clearance: where it lines up behind the ball (in front of our goal line, clear of
// opponents) and where the chip comes down (in the field, never towards our goal line).
#include "ai/tactics/goalie.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "evaluation/test_world.h"

namespace susano::ai {
namespace {

using fixture::robot;

const FieldGeometry kField = FieldGeometry::division_b();
/// [m] behind the ball's centre: the front's 0.0965 and the kick play's 0.12.
constexpr double kBehind = 0.2165;
constexpr double kClearance = 0.28;  // [m] two radii, the navigation's 0.06 and 0.04

TEST(ClearAim, FreeBallGoesToTheBallsSideTowardsTheCentreLine) {
  const Vec2 ball(-3.8, 0.3);
  const ClearAim c = clear_aim(kField, ball, {}, kBehind, kClearance);
  EXPECT_TRUE(c.free);
  const Vec2 d = (c.aim - ball).normalized();
  const Vec2 wanted = (clear_target(kField, ball) - ball).normalized();
  EXPECT_NEAR(d.dot(wanted), 1.0, 1e-9);
  EXPECT_NEAR((c.behind - ball).norm(), kBehind, 1e-9);
  EXPECT_NEAR((c.behind - ball).normalized().dot(d), -1.0, 1e-9);
}

TEST(ClearAim, ABallOnTheGoalLineIsClearedAlongIt) {
  // Lined up towards the centre line, the keeper would stand behind the goal line, in the goal.
  const Vec2 ball(-4.45, -0.55);
  const ClearAim c = clear_aim(kField, ball, {}, kBehind, kClearance);
  ASSERT_TRUE(c.free);
  const bool in_goal = c.behind.x() < -kField.half_length() + 0.1 &&
                       std::abs(c.behind.y()) < kField.goal_width / 2.0 + 0.1;
  EXPECT_FALSE(in_goal);
  EXPECT_GE(c.aim.x(), ball.x());  // never towards our goal line
  EXPECT_TRUE(kField.field_area().contains(c.aim));
}

TEST(ClearAim, AnOpponentOnTheLiningUpPointTurnsTheClearance) {
  const Vec2 ball(-3.7, 0.0);
  const ClearAim plain = clear_aim(kField, ball, {}, kBehind, kClearance);
  const std::vector<TrackedRobot> theirs{robot(1, false, plain.behind)};
  const ClearAim c = clear_aim(kField, ball, theirs, kBehind, kClearance);
  ASSERT_TRUE(c.free);
  EXPECT_GE((c.behind - theirs[0].position).norm(), kClearance);
  EXPECT_GE(c.aim.x(), ball.x());
  // A held direction that is still free is kept; one that is taken is not.
  const Vec2 held = (c.aim - ball).normalized();
  EXPECT_NEAR((clear_aim(kField, ball, theirs, kBehind, kClearance, &held).aim - c.aim).norm(), 0.0,
              1e-9);
  const Vec2 taken = (plain.aim - ball).normalized();
  EXPECT_TRUE(clear_aim(kField, ball, theirs, kBehind, kClearance, &taken).free);
}

}  // namespace
}  // namespace susano::ai
