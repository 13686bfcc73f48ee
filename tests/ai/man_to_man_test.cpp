// The man-to-man marking position, TDP eq. (9)-(12), and its edges (Division B: our goal centre
// at (-4.5, 0), defense area 1.0 x 2.0, lines 0.01).
#include <gtest/gtest.h>

#include <cmath>

#include "ai/man_to_man.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-9;

FieldGeometry field() {
  return FieldGeometry::division_b();
}

TEST(ManToMan, Eq9PolarAroundOurGoal) {
  const Vec2 goal(-4.5, 0.0);
  const GoalPolar p = to_goal_polar(Vec2(-0.5, 3.0), goal);  // (4, 3) from the goal
  EXPECT_NEAR(p.r, 5.0, kEps);
  EXPECT_NEAR(p.theta, std::atan2(3.0, 4.0), kEps);
  const Vec2 back = from_goal_polar(p, goal);
  EXPECT_NEAR(back.x(), -0.5, kEps);
  EXPECT_NEAR(back.y(), 3.0, kEps);
}

TEST(ManToMan, OpponentOnTheCentreSpot) {
  // r = 4.5, theta = 0, x = 4.5 (eq. 10); delta_r = 0.077 * 4.5 + 0.53 = 0.8765 (eq. 11);
  // the marker at r = 3.6235 (eq. 12): (-0.8765, 0).
  const MarkerPosition m = marker_position(Vec2(0.0, 0.0), field());
  EXPECT_NEAR(m.opponent.r, 4.5, kEps);
  EXPECT_NEAR(m.opponent.theta, 0.0, kEps);
  EXPECT_NEAR(m.x_opponent, 4.5, kEps);
  EXPECT_NEAR(m.delta_r, 0.8765, kEps);
  EXPECT_NEAR(m.formula.r, 3.6235, kEps);
  EXPECT_NEAR(m.position.x(), -0.8765, kEps);
  EXPECT_NEAR(m.position.y(), 0.0, kEps);
  EXPECT_FALSE(m.angle_clamped || m.defense_area_clamped || m.field_clamped);
}

TEST(ManToMan, OpponentOffTheAxis) {
  // (4, 3) from the goal: r = 5, cos = 0.8, x = 4; delta_r = 0.308 + 0.53 = 0.838;
  // r_friend = 4.162: (-4.5 + 4.162 * 0.8, 4.162 * 0.6) = (-1.1704, 2.4972).
  const MarkerPosition m = marker_position(Vec2(-0.5, 3.0), field());
  EXPECT_NEAR(m.x_opponent, 4.0, kEps);
  EXPECT_NEAR(m.delta_r, 0.838, kEps);
  EXPECT_NEAR(m.clamped.r, 4.162, kEps);
  EXPECT_NEAR(m.clamped.theta, std::atan2(3.0, 4.0), kEps);
  EXPECT_NEAR(m.position.x(), -1.1704, kEps);
  EXPECT_NEAR(m.position.y(), 2.4972, kEps);
}

TEST(ManToMan, SeedConstantsAreTheDefaults) {
  const ManToManParams p;
  EXPECT_EQ(p.k, 0.077);
  EXPECT_EQ(p.l, 0.53);
  // Other constants move the marker by the formula: k = 0, l = 1: one metre in front.
  ManToManParams q;
  q.k = 0.0;
  q.l = 1.0;
  const MarkerPosition m = marker_position(Vec2(0.0, 0.0), field(), q);
  EXPECT_NEAR(m.position.x(), -1.0, kEps);
}

TEST(ManToMan, NeverInsideOurDefenseArea) {
  // (-3, 0): r = 1.5, delta_r = 0.1155 + 0.53 = 0.6455, formula r = 0.8545 is inside the area
  // (depth 1.0 + half a line 0.005 + margin 0.14 = 1.145): the marker goes to (-3.355, 0).
  const MarkerPosition m = marker_position(Vec2(-3.0, 0.0), field());
  EXPECT_NEAR(m.formula.r, 0.8545, kEps);
  EXPECT_TRUE(m.defense_area_clamped);
  EXPECT_NEAR(m.position.x(), -4.5 + 1.145, kEps);
  EXPECT_NEAR(m.position.y(), 0.0, kEps);
  EXPECT_FALSE(field().in_defense_area(-1, m.position, 0.14 - 1e-6));

  // An opponent right at the goal: the formula's radius is negative; the marker still stands on
  // the grown area's boundary, on the opponent's ray.
  const MarkerPosition close = marker_position(Vec2(-4.3, 0.1), field());
  EXPECT_TRUE(close.inside_goal_centre);
  EXPECT_TRUE(close.defense_area_clamped);
  EXPECT_NEAR(close.clamped.theta, std::atan2(0.1, 0.2), kEps);
  EXPECT_NEAR(close.position.x(), -4.5 + 1.145, kEps);  // the ray leaves through the front
  EXPECT_NEAR(close.position.y(), 1.145 * 0.5, kEps);   // tan(theta) = 0.5
}

TEST(ManToMan, DefenseAreaExitRadius) {
  const double m = 0.14;
  // Straight out: depth 1.0 + 0.005 + margin. Along the goal line: half width 1.0 + 0.005 + m.
  EXPECT_NEAR(defense_area_exit_radius(field(), 0.0, m), 1.145, kEps);
  EXPECT_NEAR(defense_area_exit_radius(field(), kPi / 2.0, m), 1.145, kEps);
  EXPECT_NEAR(defense_area_exit_radius(field(), -kPi / 2.0, m), 1.145, kEps);
  // The diagonal runs through the rounded corner's centre (1.005, 1.005): 1.005 sqrt(2) + m.
  EXPECT_NEAR(defense_area_exit_radius(field(), kPi / 4.0, m), 1.005 * std::sqrt(2.0) + m, kEps);
  // Every exit point lies on the boundary of FieldGeometry's grown area.
  const Vec2 goal(-4.5, 0.0);
  for (double deg = -90.0; deg <= 90.0; deg += 7.5) {
    const double theta = to_radians(deg);
    const double r = defense_area_exit_radius(field(), theta, m);
    const Vec2 p = from_goal_polar({r, theta}, goal);
    EXPECT_TRUE(field().in_defense_area(-1, p, m + 1e-6)) << deg;
    EXPECT_FALSE(field().in_defense_area(-1, p, m - 1e-6)) << deg;
  }
}

TEST(ManToMan, OpponentBehindOurGoalLine) {
  // (-4.6, 1.5): theta = 93.8 degrees, clamped to 90; r = 1.50333, x = -0.1,
  // delta_r = 0.5223, formula r = 0.98103 < 1.145: the marker on the goal line at y = 1.145.
  const MarkerPosition m = marker_position(Vec2(-4.6, 1.5), field());
  EXPECT_TRUE(m.angle_clamped);
  EXPECT_TRUE(m.defense_area_clamped);
  EXPECT_NEAR(m.x_opponent, -0.1, kEps);
  EXPECT_NEAR(m.delta_r, 0.5223, kEps);
  EXPECT_NEAR(m.formula.r, std::sqrt(0.01 + 2.25) - 0.5223, kEps);
  EXPECT_NEAR(m.position.x(), -4.5, kEps);
  EXPECT_NEAR(m.position.y(), 1.145, kEps);
}

TEST(ManToMan, StaysOnTheField) {
  // With field_margin -1 the marker keeps 1 m inside the field lines' outer edges (|y| <=
  // 2.005): the off-axis example's y = 2.4972 is clamped, x kept.
  ManToManParams p;
  p.field_margin = -1.0;
  const MarkerPosition m = marker_position(Vec2(-0.5, 3.0), field(), p);
  EXPECT_TRUE(m.field_clamped);
  EXPECT_NEAR(m.position.x(), -1.1704, kEps);
  EXPECT_NEAR(m.position.y(), 2.005, kEps);
}

TEST(ManToMan, MarksThePredictedPosition) {
  WorldState w;
  w.field = field();
  TrackedRobot opponent;
  opponent.position = Vec2(-1.0, 0.0);
  opponent.velocity = Vec2(2.0, 0.0);
  opponent.acceleration = Vec2(0.0, 0.0);
  ManToManParams p;
  p.prediction_time = 0.5;  // predicted at (0, 0): the centre-spot example
  const MarkerPosition m = marker_position_for(opponent, w, p);
  EXPECT_NEAR(m.position.x(), -0.8765, kEps);
  EXPECT_NEAR(m.position.y(), 0.0, kEps);
}

}  // namespace
}  // namespace susano::ai
