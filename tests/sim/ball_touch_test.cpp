// Touches as the referee and the AI need them: every robot the ball hits is reported, even when
// the ball bounces off within one physics step (a hard impact), and a ball at rest on a robot is
// one touch, not one per step.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim/simulator.h"
#include "sim_test_util.h"

namespace susano::sim {
namespace {

using testing::division_b_config;
using testing::place_ball;
using testing::place_robot;

constexpr RobotId kBlue0{TeamColor::kBlue, 0};
/// A velocity change [m/s] in one step that only an impact explains (the audit's threshold).
constexpr double kHardImpact = 1.0;

int touches_by(const std::vector<SimEvent>& events, RobotId id) {
  int n = 0;
  for (const SimEvent& e : events) n += e.type == SimEventType::kTouch && e.robot == id;
  return n;
}

/// Shoots the ball from `distance` [m] straight at a standing robot at the origin, hitting it
/// `angle` [rad] from its front, and records every step's events and ball velocity change.
struct Shot {
  std::vector<SimEvent> events;
  int hard_impact_steps = 0;  // steps whose velocity change exceeds kHardImpact
  /// ... without a touch event in that step or the one before (a slower ball may come within
  /// the contact tolerance a step before the solver turns it).
  int hard_impacts_without_touch = 0;
};

Shot shoot_at_robot(double speed, double angle, double distance = 0.5) {
  Simulator sim(division_b_config());
  place_robot(sim, kBlue0, 0.0, 0.0, 0.0);
  const Vec2 from = distance * Vec2(std::cos(angle), std::sin(angle));
  const Vec2 v = -speed * from.normalized();
  place_ball(sim, from.x(), from.y(), v.x(), v.y());
  Shot shot;
  bool touched_before = false;
  for (int i = 0; i < 100; ++i) {
    const Vec2 before = sim.ball().velocity;
    sim.step();
    const bool hard = (sim.ball().velocity - before).norm() > kHardImpact;
    const auto events = sim.events();
    const bool touched = touches_by({events.begin(), events.end()}, kBlue0) > 0;
    shot.hard_impact_steps += hard;
    if (hard && !touched && !touched_before) ++shot.hard_impacts_without_touch;
    touched_before = touched;
    shot.events.insert(shot.events.end(), events.begin(), events.end());
    sim.clear_events();
  }
  return shot;
}

TEST(BallTouch, TenMetresPerSecondIntoTheHullIsOneTouch) {
  // The ball rebounds within one 5 ms step: the end-of-step gap never sees it near the robot,
  // the contact solver does.
  const Shot shot = shoot_at_robot(10.0, std::numbers::pi / 2.0);
  EXPECT_GE(shot.hard_impact_steps, 1);
  EXPECT_EQ(touches_by(shot.events, kBlue0), 1);
  EXPECT_EQ(shot.hard_impacts_without_touch, 0);
  // Where the ball was when it hit: next to the robot, not where it flew on to.
  for (const SimEvent& e : shot.events) {
    if (e.type != SimEventType::kTouch) continue;
    EXPECT_LT(e.position.norm(), 0.09 + 0.0215 + 0.06);
  }
}

TEST(BallTouch, EveryHardImpactFromAnyDirectionAndSpeedIsATouch) {
  int impacts = 0;
  for (double speed = 1.5; speed <= 10.0; speed += 0.5) {
    for (int k = 0; k < 12; ++k) {
      const double angle = k * std::numbers::pi / 6.0 + 0.1;
      const Shot shot = shoot_at_robot(speed, angle);
      impacts += shot.hard_impact_steps;
      EXPECT_EQ(shot.hard_impacts_without_touch, 0) << speed << " m/s at " << angle << " rad";
      EXPECT_EQ(touches_by(shot.events, kBlue0), 1) << speed << " m/s at " << angle << " rad";
    }
  }
  EXPECT_GT(impacts, 100);  // the sweep did hit the robot hard
}

TEST(BallTouch, ABallRestingOnTheFrontIsTouchedOnce) {
  Simulator sim(division_b_config());
  testing::robot_with_ball_on_front(sim, kBlue0);
  std::vector<SimEvent> all;
  for (int i = 0; i < 200; ++i) {
    sim.step();
    all.insert(all.end(), sim.events().begin(), sim.events().end());
    sim.clear_events();
  }
  EXPECT_LE(touches_by(all, kBlue0), 1);
  ASSERT_TRUE(sim.robot(kBlue0).has_value());
  EXPECT_TRUE(sim.robot(kBlue0)->touching_ball);
}

TEST(BallTouch, AChipAboveTheRobotIsNoTouch) {
  Simulator sim(division_b_config());
  place_robot(sim, kBlue0, 0.0, 0.0, 0.0);
  // Passes over the robot (0.15 tall) between 0.24 and 0.29 m high, lands well beyond it.
  place_ball(sim, -0.3, 0.0, 3.0, 0.0, 0.2, 1.0);
  std::vector<SimEvent> all;
  for (int i = 0; i < 60; ++i) {
    sim.step();
    all.insert(all.end(), sim.events().begin(), sim.events().end());
    sim.clear_events();
  }
  EXPECT_EQ(touches_by(all, kBlue0), 0);
}

}  // namespace
}  // namespace susano::sim
