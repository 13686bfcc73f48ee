// Dribbler (holding, losing, receiving).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/geometry.h"
#include "sim/simulator.h"
#include "sim_test_util.h"

namespace susano::sim {
namespace {

using testing::division_b_config;
using testing::local_command;
using testing::place_ball;
using testing::place_robot;
using testing::robot_with_ball_on_front;
using testing::run_for;

constexpr RobotId kBlue0{TeamColor::kBlue, 0};

TEST(Dribbler, WithoutItABallBouncesOffTheFrontLow) {
  Simulator sim(division_b_config());
  place_robot(sim, kBlue0, 0.0, 0.0, 0.0);
  place_ball(sim, 0.5, 0.0, -2.0, 0.0);
  double speed_in = 0.0;
  for (int i = 0; i < 100 && sim.ball().velocity.x() < 0.0; ++i) {
    speed_in = sim.ball().velocity.norm();
    sim.step();
  }
  ASSERT_GT(sim.ball().velocity.x(), 0.0);
  const double restitution = sim.ball().velocity.norm() / speed_in;
  EXPECT_LT(restitution, 0.5);
  EXPECT_GT(restitution, 0.0);
}

// Distance [m] of the ball's centre from where the dribbler holds it.
double distance_from_hold_point(const Simulator& sim, RobotId id) {
  const RobotState r = *sim.robot(id);
  const double arm = sim.config().specs(id.team).center_to_dribbler + sim.config().ball_radius;
  const Vec2 hold = r.position + arm * Vec2(std::cos(r.orientation), std::sin(r.orientation));
  return (sim.ball().position - hold).norm();
}

constexpr double kDribblerRpm = 5000.0;
// The ball counts as held while its centre stays this close to the hold point [m].
constexpr double kHeldTolerance = 0.01;

TEST(Dribbler, HoldsTheBallThroughANinetyDegreeTurn) {
  Simulator sim(division_b_config());
  robot_with_ball_on_front(sim, kBlue0);
  testing::drive_for(sim, TeamColor::kBlue, local_command(0, 1.0, 0.0, 0.0, kDribblerRpm), 0.5);
  ASSERT_LT(distance_from_hold_point(sim, kBlue0), kHeldTolerance);
  // Keep driving at 1 m/s while turning a quarter circle in one second.
  const double omega = std::numbers::pi / 2.0;
  const double dt = sim.config().dt;
  double worst = 0.0;
  for (double t = 0.0; t < 1.0; t += dt) {
    ASSERT_FALSE(
        sim.command(TeamColor::kBlue, local_command(0, 1.0, 0.0, omega, kDribblerRpm)).has_value());
    sim.step();
    worst = std::max(worst, distance_from_hold_point(sim, kBlue0));
  }
  EXPECT_LT(worst, kHeldTolerance);
  EXPECT_NEAR(sim.robot(kBlue0)->orientation, std::numbers::pi / 2.0, 0.1);
  // ... and stopping with it, slowing down at 2 m/s^2 (within the grip).
  for (double v = 1.0; v > 0.0; v -= 2.0 * dt) {
    ASSERT_FALSE(
        sim.command(TeamColor::kBlue, local_command(0, v, 0.0, 0.0, kDribblerRpm)).has_value());
    sim.step();
  }
  testing::drive_for(sim, TeamColor::kBlue, local_command(0, 0.0, 0.0, 0.0, kDribblerRpm), 0.5);
  EXPECT_LT(distance_from_hold_point(sim, kBlue0), kHeldTolerance);
  EXPECT_TRUE(sim.robot(kBlue0)->dribbler_ball_contact);
}

TEST(Dribbler, DrivesBackwardsGentlyWithTheBall) {
  Simulator sim(division_b_config());
  robot_with_ball_on_front(sim, kBlue0);
  // Backwards at 1 m/s: the ball is pulled along at the full speed-up limit for 1/3 s.
  testing::drive_for(sim, TeamColor::kBlue, local_command(0, 0.0, 0.0, 0.0, kDribblerRpm), 0.2);
  double worst = 0.0;
  for (int i = 0; i < 200; ++i) {
    ASSERT_FALSE(
        sim.command(TeamColor::kBlue, local_command(0, -1.0, 0.0, 0.0, kDribblerRpm)).has_value());
    sim.step();
    worst = std::max(worst, distance_from_hold_point(sim, kBlue0));
  }
  EXPECT_NEAR(sim.robot(kBlue0)->velocity.x(), -1.0, 0.01);
  EXPECT_LT(worst, kHeldTolerance);
}

TEST(Dribbler, LosesTheBallInAHardReversal) {
  Simulator sim(division_b_config());
  robot_with_ball_on_front(sim, kBlue0);
  testing::drive_for(sim, TeamColor::kBlue, local_command(0, 2.0, 0.0, 0.0, kDribblerRpm), 1.0);
  ASSERT_LT(distance_from_hold_point(sim, kBlue0), kHeldTolerance);
  testing::drive_for(sim, TeamColor::kBlue, local_command(0, -2.0, 0.0, 0.0, kDribblerRpm), 1.5);
  EXPECT_GT(distance_from_hold_point(sim, kBlue0), 0.05);
  EXPECT_FALSE(sim.robot(kBlue0)->dribbler_ball_contact);
}

TEST(Dribbler, ReceivesAPassKickedFromAfar) {
  Simulator sim(division_b_config());
  place_robot(sim, kBlue0, 0.0, 0.0, std::numbers::pi);
  place_ball(sim, -1.5, 0.0, 3.2, 0.0);
  // Arrival speed after 1.4 m of sliding from 3.2 m/s: about 1.9 m/s; check it was fast.
  double arrival = 0.0;
  for (int i = 0; i < 300; ++i) {
    ASSERT_FALSE(
        sim.command(TeamColor::kBlue, local_command(0, 0.0, 0.0, 0.0, kDribblerRpm)).has_value());
    if (!sim.robot(kBlue0)->touching_ball && arrival == 0.0 &&
        (sim.ball().position - sim.robot(kBlue0)->position).norm() < 0.15) {
      arrival = sim.ball().velocity.x();
    }
    sim.step();
  }
  EXPECT_GT(arrival, 1.5);
  EXPECT_LT(distance_from_hold_point(sim, kBlue0), kHeldTolerance);
  EXPECT_LT(sim.ball().velocity.norm(), 0.05);
  EXPECT_TRUE(sim.robot(kBlue0)->dribbler_ball_contact);
}

TEST(Dribbler, ReceivesAPassArrivingAtThreeMetresPerSecond) {
  Simulator sim(division_b_config());
  place_robot(sim, kBlue0, 0.0, 0.0, std::numbers::pi);
  const double front = sim.config().specs(TeamColor::kBlue).center_to_dribbler;
  // Close enough that the ball still has 3 m/s at the front.
  place_ball(sim, -front - sim.config().ball_radius - 0.05, 0.0, 3.05, 0.0);
  for (int i = 0; i < 200; ++i) {
    ASSERT_FALSE(
        sim.command(TeamColor::kBlue, local_command(0, 0.0, 0.0, 0.0, kDribblerRpm)).has_value());
    sim.step();
  }
  EXPECT_LT(distance_from_hold_point(sim, kBlue0), kHeldTolerance);
  EXPECT_TRUE(sim.robot(kBlue0)->dribbler_ball_contact);
}

TEST(Dribbler, AnotherRobotTakesTheBallAway) {
  Simulator sim(division_b_config());
  robot_with_ball_on_front(sim, kBlue0);
  const RobotId thief{TeamColor::kYellow, 3};
  const Vec2 hold(
      sim.config().specs(TeamColor::kBlue).center_to_dribbler + sim.config().ball_radius, 0.0);
  place_robot(sim, thief, hold.x(), 0.5, -std::numbers::pi / 2.0);
  for (int i = 0; i < 300; ++i) {
    ASSERT_FALSE(
        sim.command(TeamColor::kBlue, local_command(0, 0.0, 0.0, 0.0, kDribblerRpm)).has_value());
    ASSERT_FALSE(sim.command(TeamColor::kYellow, local_command(3, 1.0, 0.0, 0.0)).has_value());
    sim.step();
  }
  EXPECT_GT(distance_from_hold_point(sim, kBlue0), 0.05);
}

}  // namespace
}  // namespace susano::sim
