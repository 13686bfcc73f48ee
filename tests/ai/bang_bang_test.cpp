// Bang-bang (trapezoidal) robot times: one axis by hand, two axes by the synchronized split.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ai/bang_bang.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-9;

/// 3 m/s^2 both ways, 3 m/s: the interception example's robot.
BangBangLimits symmetric() {
  return {3.0, 3.0, 3.0};
}

RobotLimits robot_limits(double speedup, double brake, double max_speed) {
  RobotLimits l;
  l.acc_speedup_absolute_max = speedup;
  l.acc_brake_absolute_max = brake;
  l.vel_absolute_max = max_speed;
  return l;
}

TEST(BangBang, RestToRestTriangle) {
  // 1 m at 3 m/s^2: half the way speeding up, half braking: 2 sqrt(d / a) = 1.1547 s.
  EXPECT_NEAR(bang_bang_time(1.0, 0.0, symmetric()), 2.0 * std::sqrt(1.0 / 3.0), kEps);
  // Direction does not matter.
  EXPECT_NEAR(bang_bang_time(-1.0, 0.0, symmetric()), 2.0 * std::sqrt(1.0 / 3.0), kEps);
}

TEST(BangBang, RestToRestTrapezoid) {
  // 5 m: 1 s up (1.5 m), 1 s down (1.5 m), 2 m cruising at 3 m/s: 2.6667 s.
  EXPECT_NEAR(bang_bang_time(5.0, 0.0, symmetric()), 2.0 + 2.0 / 3.0, kEps);
}

TEST(BangBang, DifferentSpeedUpAndBraking) {
  // 0.1 m, 3 up and 6 down: v_p^2 = 2 * 3 * 6 * 0.1 / 9 = 0.4; t = v_p / 3 + v_p / 6 = 0.3162 s.
  const double vp = std::sqrt(0.4);
  EXPECT_NEAR(bang_bang_time(0.1, 0.0, BangBangLimits{3.0, 6.0, 3.0}), vp / 3.0 + vp / 6.0, kEps);
  EXPECT_NEAR(bang_bang_time(0.1, 0.0, robot_limits(3.0, 6.0, 3.0)), 0.316228, 1e-6);
}

TEST(BangBang, MovingTowards) {
  // 1 m from 1 m/s: v_p^2 = (2 * 3 * 3 * 1 + 3 * 1) / 6 = 3.5; t = (v_p - 1) / 3 + v_p / 3.
  const double vp = std::sqrt(3.5);
  EXPECT_NEAR(bang_bang_time(1.0, 1.0, symmetric()), (vp - 1.0) / 3.0 + vp / 3.0, kEps);
  EXPECT_NEAR(bang_bang_time(1.0, 1.0, symmetric()), 0.913886, 1e-6);
}

TEST(BangBang, TooFastOvershootsAndComesBack) {
  // 0.1 m from 2 m/s: stopping takes 2/3 s and 2/3 m, then 0.5667 m back from rest.
  const double back = 2.0 / 3.0 - 0.1;
  EXPECT_NEAR(bang_bang_time(0.1, 2.0, symmetric()), 2.0 / 3.0 + 2.0 * std::sqrt(back / 3.0), kEps);
  // Stopping exactly on the point: 1.5 m from 3 m/s, 1 s.
  EXPECT_NEAR(bang_bang_time(1.5, 3.0, symmetric()), 1.0, kEps);
}

TEST(BangBang, MovingAwayBrakesFirst) {
  // 1 m ahead while moving away at 1 m/s: 1/3 s to stop, 1/6 m further away, then 7/6 m.
  EXPECT_NEAR(bang_bang_time(1.0, -1.0, symmetric()),
              1.0 / 3.0 + 2.0 * std::sqrt((1.0 + 1.0 / 6.0) / 3.0), kEps);
  // A negative distance with a positive speed is the same situation mirrored.
  EXPECT_NEAR(bang_bang_time(-1.0, 1.0, symmetric()), bang_bang_time(1.0, -1.0, symmetric()), kEps);
}

TEST(BangBang, AboveMaxSpeedSlowsDownFirst) {
  // 10 m from 4 m/s with a 3 m/s cap, braking at 6: 1/6 s (0.5833 m) down to 3 m/s, cruise,
  // 0.5 s (0.75 m) braking: 1/6 + (10 - 0.5833 - 0.75) / 3 + 0.5 = 3.5556 s.
  const double t = bang_bang_time(10.0, 4.0, BangBangLimits{3.0, 6.0, 3.0});
  EXPECT_NEAR(t, 1.0 / 6.0 + (10.0 - 7.0 / 12.0 - 0.75) / 3.0 + 0.5, kEps);
}

TEST(BangBang, DegenerateInputs) {
  EXPECT_EQ(bang_bang_time(0.0, 0.0, symmetric()), 0.0);
  EXPECT_EQ(bang_bang_time(0.0, 0.0, BangBangLimits{0.0, 0.0, 0.0}), 0.0);
  EXPECT_TRUE(std::isinf(bang_bang_time(1.0, 0.0, BangBangLimits{0.0, 3.0, 3.0})));
  EXPECT_TRUE(std::isinf(bang_bang_time(1.0, 0.0, BangBangLimits{3.0, 3.0, 0.0})));
  EXPECT_EQ(bang_bang_time(std::nan(""), 0.0, symmetric()), 0.0);
  EXPECT_NEAR(bang_bang_time(1.0, std::numeric_limits<double>::infinity(), symmetric()),
              bang_bang_time(1.0, 0.0, symmetric()), kEps);
}

TEST(BangBang2d, StandingRobotMovesInAStraightLine) {
  const RobotLimits l = robot_limits(3.0, 3.0, 3.0);
  const double straight = 2.0 * std::sqrt(1.0 / 3.0);  // 1 m
  EXPECT_NEAR(bang_bang_time_2d(Vec2(1.0, 1.0), Vec2(1.6, 1.8), Vec2::Zero(), l), straight, 1e-6);
  EXPECT_NEAR(bang_bang_time_2d(Vec2(0.0, 0.0), Vec2(0.0, -1.0), Vec2::Zero(), l), straight, kEps);
  EXPECT_NEAR(bang_bang_time_2d(Vec2(0.0, 0.0), Vec2(1.0, 1.0), Vec2::Zero(), l),
              2.0 * std::sqrt(std::sqrt(2.0) / 3.0), 1e-6);
  EXPECT_EQ(bang_bang_time_2d(Vec2(2.0, 3.0), Vec2(2.0, 3.0), Vec2::Zero(), l), 0.0);
}

TEST(BangBang2d, VelocityAlongTheLineIsTheOneAxisCase) {
  const RobotLimits l = robot_limits(3.0, 3.0, 3.0);
  EXPECT_NEAR(bang_bang_time_2d(Vec2::Zero(), Vec2(1.0, 0.0), Vec2(1.0, 0.0), l), 0.913886, 1e-6);
}

TEST(BangBang2d, CrossVelocityCostsTime) {
  // 1 m along x while moving 1 m/s along y: slower than from rest, and never faster than either
  // axis alone with the full limits.
  const RobotLimits l = robot_limits(3.0, 3.0, 3.0);
  const double t = bang_bang_time_2d(Vec2::Zero(), Vec2(1.0, 0.0), Vec2(0.0, 1.0), l);
  EXPECT_GT(t, bang_bang_time(1.0, 0.0, symmetric()));
  EXPECT_GE(t, bang_bang_time(0.0, 1.0, symmetric()));  // stopping the y motion and coming back
  EXPECT_LT(t, 2.0);
  // Per-axis with full limits on each axis would be optimistic on the diagonal.
  const double diagonal = bang_bang_time_2d(Vec2::Zero(), Vec2(1.0, 1.0), Vec2::Zero(), l);
  EXPECT_GT(diagonal, bang_bang_time(1.0, 0.0, symmetric()) + 0.1);
}

TEST(BangBang2d, ZeroLimitsNeverArrive) {
  const RobotLimits l = robot_limits(0.0, 0.0, 0.0);
  EXPECT_TRUE(std::isinf(bang_bang_time_2d(Vec2::Zero(), Vec2(1.0, 1.0), Vec2::Zero(), l)));
}

}  // namespace
}  // namespace susano::ai
