// Reach distance and time (flat out, no stop) with hand-computed values: from rest, moving along,
// moving away, above the cap; and a robot's reach time with its reaction.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ai/evaluation/reach.h"
#include "test_world.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-9;
const BangBangLimits kLimits{3.0, 6.0, 3.0};  // up, brake [m/s^2], cap [m/s]

TEST(Reach, FromRest) {
  // s = 1.5 t^2 until 3 m/s at t = 1 s (1.5 m), then 3 m/s.
  EXPECT_NEAR(reach_distance(1.0, 0.0, kLimits), 1.5, kEps);
  EXPECT_NEAR(reach_distance(2.0, 0.0, kLimits), 4.5, kEps);
  EXPECT_NEAR(reach_distance(0.5, 0.0, kLimits), 0.375, kEps);
  EXPECT_NEAR(reach_time(1.5, 0.0, kLimits), 1.0, kEps);
  EXPECT_NEAR(reach_time(4.5, 0.0, kLimits), 2.0, kEps);
  EXPECT_EQ(reach_distance(-1.0, 0.0, kLimits), 0.0);
  EXPECT_EQ(reach_time(-1.0, 0.0, kLimits), 0.0);
}

TEST(Reach, MovingAlong) {
  // From 1 m/s: 1.333 m to the cap; 1 m takes (sqrt(1 + 6) - 1) / 3 = 0.548583 s.
  EXPECT_NEAR(reach_time(1.0, 1.0, kLimits), (std::sqrt(7.0) - 1.0) / 3.0, kEps);
  EXPECT_NEAR(reach_distance((std::sqrt(7.0) - 1.0) / 3.0, 1.0, kLimits), 1.0, kEps);
  // Above the cap (4 m/s) counts as the cap: 3 m in 1 s.
  EXPECT_NEAR(reach_distance(1.0, 4.0, kLimits), 3.0, kEps);
}

TEST(Reach, MovingAwayBrakesFirst) {
  // From -1.2 m/s: 0.2 s braking (0.12 m away), then from rest: 1.38 m in 0.2 + 1 s.
  EXPECT_NEAR(reach_time(1.38, -1.2, kLimits), 1.2, kEps);
  EXPECT_NEAR(reach_distance(1.2, -1.2, kLimits), 1.38, kEps);
  EXPECT_NEAR(reach_distance(0.1, -1.2, kLimits), -0.12 + 0.03, kEps);  // -v t + a_b t^2 / 2
}

TEST(Reach, UnusableLimits) {
  EXPECT_EQ(reach_time(1.0, 0.0, BangBangLimits{0.0, 6.0, 3.0}),
            std::numeric_limits<double>::infinity());
  EXPECT_EQ(reach_distance(1.0, 0.0, BangBangLimits{3.0, 6.0, 0.0}), 0.0);
}

TEST(Reach, RobotWithReaction) {
  const ReachParams params;  // 0.1 s, 3 m/s^2, 3 m/s
  // At rest at the origin, to within 0.5 m of (2, 0): 0.1 + reach_time(1.5) = 1.1 s.
  EXPECT_NEAR(robot_reach_time(fixture::robot(1, false, Vec2::Zero()), Vec2(2.0, 0.0), 0.5, params),
              1.1, kEps);
  // Moving at 1 m/s towards it: coasts to x = 0.1, then 1.4 m from 1 m/s: 1.3333 m to the cap
  // in 0.6667 s, 0.0667 m at 3 m/s in 0.0222 s: 0.1 + 0.68889 s.
  const TrackedRobot moving = fixture::robot(1, false, Vec2::Zero(), Vec2(1.0, 0.0));
  EXPECT_NEAR(robot_reach_time(moving, Vec2(2.0, 0.0), 0.5, params),
              0.1 + 2.0 / 3.0 + (1.4 - 4.0 / 3.0) / 3.0, kEps);
  // Already within: 0; within after coasting: the reaction time.
  EXPECT_EQ(robot_reach_time(moving, Vec2(0.4, 0.0), 0.5, params), 0.0);
  EXPECT_NEAR(robot_reach_time(moving, Vec2(0.55, 0.0), 0.5, params), 0.1, kEps);
}

}  // namespace
}  // namespace susano::ai
