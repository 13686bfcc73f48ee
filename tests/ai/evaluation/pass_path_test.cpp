// A pass's path and its interception risk: ground-ball times under the two-phase model, a chip's
// flights and the stretches robots can touch (hand-computed, 4 m/s at 45 degrees), and the risk
// of opponents near the path, under a chip, far away.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ai/evaluation/pass_path.h"
#include "ai/evaluation/pass_risk.h"
#include "allocation_counter.h"
#include "test_world.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-6;
constexpr double kWithin = 0.09 + 0.0215;  // robot radius + ball radius [m]
const double kDeg45 = to_radians(45.0);

TEST(PassPath, StraightTimesFollowTheModel) {
  // 4 m/s: slides 1.462366 m in 0.430108 s down to 2.8 m/s, then rolls (A_s = 0.33).
  const PassPath p = PassPath::straight(fixture::model(), Vec2::Zero(), Vec2(3.0, 0.0), 4.0);
  EXPECT_FALSE(p.chipped());
  EXPECT_NEAR(p.length(), 3.0, kEps);
  EXPECT_NEAR(p.time_at(1.0), 0.276702, kEps);  // (4 - sqrt(16 - 5.58)) / 2.79
  EXPECT_NEAR(p.time_at(1.5), 0.443559, kEps);
  EXPECT_NEAR(p.time_at(3.0), 0.998286, kEps);
  EXPECT_NEAR(p.speed_at(3.0), 2.612501, kEps);
  EXPECT_EQ(p.height_at(1.0), 0.0);
  ASSERT_EQ(p.touchable().size(), 1u);
  EXPECT_EQ(p.touchable()[0].to, 3.0);
  // It stops after 1.46 + 2.8^2 / 0.66 = 13.34 m: never at 20 m.
  EXPECT_TRUE(std::isinf(p.time_at(20.0)));
  EXPECT_EQ(p.speed_at(20.0), 0.0);
}

TEST(PassPath, ChipFlightsAndTouchableStretches) {
  // 4 m/s at 45 degrees: v_xy = v_z = 2.828427. First flight to 1.630989 m (apex 0.408 m), above
  // 0.15 m from 0.167125 to 1.463864 m; the second (v_xy 1.697056, v_z 1.979899, apex 0.200 m)
  // above it from 1.802505 to 2.144488 m; the third (apex 0.098 m) is low.
  const PassPath p =
      PassPath::chip(fixture::model(), Vec2::Zero(), Vec2(3.0, 0.0), 4.0, kDeg45, 0.15);
  EXPECT_TRUE(p.chipped());
  ASSERT_EQ(p.touchable().size(), 3u);
  EXPECT_NEAR(p.touchable()[0].from, 0.0, kEps);
  EXPECT_NEAR(p.touchable()[0].to, 0.167125, kEps);
  EXPECT_NEAR(p.touchable()[1].from, 1.463864, kEps);
  EXPECT_NEAR(p.touchable()[1].to, 1.802505, kEps);
  EXPECT_NEAR(p.touchable()[2].from, 2.144488, kEps);
  EXPECT_NEAR(p.touchable()[2].to, 3.0, kEps);
  // In flight the ball moves uniformly: 1 m in 1 / 2.828427 s, at height
  // 2.828427 * 0.353553 - 4.905 * 0.353553^2 = 0.386875 m.
  EXPECT_NEAR(p.time_at(1.0), 0.353553, kEps);
  EXPECT_NEAR(p.height_at(1.0), 0.386875, kEps);
  EXPECT_NEAR(p.speed_at(1.0), 2.828427, kEps);
  // 2.5 m is in the third flight (from 2.316004 m at 0.980291 s, v_xy 1.018234).
  EXPECT_NEAR(p.time_at(2.5), 1.160992, kEps);
  // After the sixth touchdown (2.796614 m, 1.696001 s) it rolls from 0.131963 m/s and stops
  // 0.131963^2 / 0.66 = 0.026 m later: it never reaches 3 m.
  EXPECT_TRUE(std::isinf(p.time_at(3.0)));
}

TEST(PassRisk, OpponentAtTheFootOfThePath) {
  // Straight 4 m/s to (3, 0); an opponent at rest at (1.5, 0.4). With one sample (its nearest
  // point only): the ball there at 0.443559 s, the opponent at 0.1 + sqrt(2 (0.4 - 0.1115) / 3)
  // = 0.538558 s: 0.094999 s late, risk 1 - 0.094999 / 0.2 = 0.525004.
  const PassPath p = PassPath::straight(fixture::model(), Vec2::Zero(), Vec2(3.0, 0.0), 4.0);
  const std::vector<TrackedRobot> opponents = {fixture::robot(4, false, Vec2(1.5, 0.4))};
  PassRiskParams params;
  params.samples = 1;
  const PassRisk r = pass_risk(p, opponents, kWithin, params);
  EXPECT_EQ(r.robot, 0);
  EXPECT_NEAR(r.margin, -0.094999, kEps);
  EXPECT_NEAR(r.risk, 0.525004, kEps);
  EXPECT_NEAR(r.point.x(), 1.5, kEps);
  // More samples can only find a better point for it (the ball slows down the path).
  EXPECT_GE(pass_risk(p, opponents, kWithin).margin, r.margin);
  // Ignored: no risk.
  EXPECT_EQ(pass_risk(p, opponents, kWithin, params, 4u).risk, 0.0);
}

TEST(PassRisk, OnThePathIsCertainFarAwayIsNone) {
  const PassPath p = PassPath::straight(fixture::model(), Vec2::Zero(), Vec2(3.0, 0.0), 4.0);
  const std::vector<TrackedRobot> on = {fixture::robot(1, false, Vec2(0.8, 0.0))};
  EXPECT_EQ(pass_risk(p, on, kWithin).risk, 1.0);
  const std::vector<TrackedRobot> far = {fixture::robot(1, false, Vec2(1.5, 3.0))};
  const PassRisk r = pass_risk(p, far, kWithin);
  EXPECT_EQ(r.risk, 0.0);
  EXPECT_EQ(r.robot, -1);  // out of reach within the ball's time: not even evaluated
}

TEST(PassRisk, AChipPassesOverAnOpponent) {
  // The opponent at (0.8, 0) stands under the first flight (above 0.15 m from 0.167 to 1.464
  // m) of a chip received at 1.6 m. Its best chance is where the ball comes down through robot
  // height, 1.463864 m at 0.517554 s: it needs 0.1 + sqrt(2 (0.663864 - 0.1115) / 3) = 0.706830
  // s to get there (later samples up to 1.6 m are worse for it). A ground ball runs into it.
  const std::vector<TrackedRobot> opponents = {fixture::robot(1, false, Vec2(0.8, 0.0))};
  const PassPath chip =
      PassPath::chip(fixture::model(), Vec2::Zero(), Vec2(1.6, 0.0), 4.0, kDeg45, 0.15);
  const PassRisk r = pass_risk(chip, opponents, kWithin);
  EXPECT_NEAR(r.margin, 0.517554 - 0.706830, kEps);
  EXPECT_NEAR(r.point.x(), 1.463864, kEps);
  EXPECT_NEAR(r.risk, 1.0 + (0.517554 - 0.706830) / 0.2, kEps);
  const PassPath ground = PassPath::straight(fixture::model(), Vec2::Zero(), Vec2(1.6, 0.0), 4.0);
  EXPECT_EQ(pass_risk(ground, opponents, kWithin).risk, 1.0);
}

TEST(PassRisk, TheMostDangerousOpponentCounts) {
  const PassPath p = PassPath::straight(fixture::model(), Vec2::Zero(), Vec2(3.0, 0.0), 4.0);
  const std::vector<TrackedRobot> opponents = {fixture::robot(1, false, Vec2(1.5, 1.0)),
                                               fixture::robot(2, false, Vec2(2.0, 0.3)),
                                               fixture::robot(3, false, Vec2(1.0, -0.8))};
  const PassRisk all = pass_risk(p, opponents, kWithin);
  EXPECT_EQ(all.robot, 1);
  double best = -1e9;
  for (const TrackedRobot& o : opponents) {
    best = std::max(best, pass_risk(p, std::vector<TrackedRobot>{o}, kWithin).margin);
  }
  EXPECT_EQ(all.margin, best);
  const test::AllocationCounter counter;
  (void)pass_risk(p, opponents, kWithin);
  (void)PassPath::chip(fixture::model(), Vec2::Zero(), Vec2(3.0, 0.0), 4.0, kDeg45, 0.15);
  EXPECT_EQ(counter.allocations(), 0u);
}

}  // namespace
}  // namespace susano::ai
