// The free ball against the closed-form ball model: straight kicks, chips, walls, goals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/geometry.h"
#include "sim/simulator.h"
#include "sim_test_util.h"

namespace susano::sim {
namespace {

using testing::division_b_config;
using testing::place_ball;

struct StopResult {
  double distance = 0.0;  // [m]
  double time = 0.0;      // [s]
};

// Kicks a free ball from the centre and steps until it stops.
StopResult roll_until_stopped(Simulator& sim, double speed, double direction) {
  const Vec2 start(0.0, 0.0);
  place_ball(sim, start.x(), start.y(), speed * std::cos(direction), speed * std::sin(direction));
  const double t0 = sim.time();
  constexpr double kTimeout = 30.0;  // [s] far longer than any of these rolls
  while (sim.ball().phase != BallPhase::kStopped && sim.time() - t0 < kTimeout) sim.step();
  return {(sim.ball().position - start).norm(), sim.time() - t0};
}

class StraightKick : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(StraightKick, StopsWhereTheClosedFormSays) {
  const auto [speed, direction_deg] = GetParam();
  // A Division A field, so that even 2.5 m/s (about 5.2 m) stays clear of the walls.
  Simulator sim(SimConfig::for_division(Division::kA));
  const StopResult result =
      roll_until_stopped(sim, speed, direction_deg * std::numbers::pi / 180.0);
  const BallModel model(sim.config().ball_model);
  const double expected_distance = model.stop_distance(speed);
  const double expected_time = model.stop_time(speed);
  const double dt = sim.config().dt;
  EXPECT_NEAR(result.distance, expected_distance, std::max(0.01 * expected_distance, 0.02))
      << "speed " << speed << " direction " << direction_deg;
  EXPECT_NEAR(result.time, expected_time, std::max(0.01 * expected_time, 2.0 * dt))
      << "speed " << speed << " direction " << direction_deg;
}

INSTANTIATE_TEST_SUITE_P(FiveSpeedsTwoDirections, StraightKick,
                         ::testing::Combine(::testing::Values(0.5, 1.0, 1.5, 2.0, 2.5),
                                            ::testing::Values(0.0, 127.0)));

TEST(BallPhysics, SlidesThenRollsAtTheSwitchSpeed) {
  Simulator sim(division_b_config());
  const double v0 = 2.0;
  place_ball(sim, 0.0, 0.0, v0, 0.0);
  const BallModel model(sim.config().ball_model);
  EXPECT_EQ(sim.ball().phase, BallPhase::kSliding);
  testing::run_for(sim, model.slide_duration(v0) * 0.5);
  EXPECT_EQ(sim.ball().phase, BallPhase::kSliding);
  testing::run_for(sim, model.slide_duration(v0));
  EXPECT_EQ(sim.ball().phase, BallPhase::kRolling);
  // Rolling speed follows the closed form.
  const double t = sim.time();
  EXPECT_NEAR(sim.ball().velocity.norm(), model.state_at(v0, t).speed, 0.01);
}

TEST(BallPhysics, ChipTouchesDownWhereTheClosedFormSays) {
  for (double speed : {2.0, 3.5, 5.0}) {
    Simulator sim(SimConfig::for_division(Division::kA));
    const double angle = std::numbers::pi / 4.0;
    place_ball(sim, -4.0, 0.0, speed * std::cos(angle), 0.0, 0.0, speed * std::sin(angle));
    ASSERT_EQ(sim.ball().phase, BallPhase::kFlying);
    const BallModel model(sim.config().ball_model);
    const auto hops = model.chip_hops(speed, angle);
    ASSERT_FALSE(hops.empty());
    double apex = 0.0;
    while (sim.ball().vz > 0.0 || sim.ball().z > 0.0) {
      apex = std::max(apex, sim.ball().z);
      const double vz_before = sim.ball().vz;
      sim.step();
      if (sim.ball().vz > vz_before) break;  // bounced: this was the first touchdown
    }
    const double distance = sim.ball().position.x() + 4.0;
    EXPECT_NEAR(distance, hops[0].distance_touchdown, 0.02 * hops[0].distance_touchdown)
        << "speed " << speed;
    EXPECT_NEAR(apex, hops[0].apex_height, 0.01) << "speed " << speed;
    // The second hop is lower by damping_z squared.
    if (hops.size() > 1) {
      double second_apex = 0.0;
      while (sim.ball().phase == BallPhase::kFlying) {
        second_apex = std::max(second_apex, sim.ball().z);
        const double vz_before = sim.ball().vz;
        sim.step();
        if (sim.ball().vz > vz_before) break;
      }
      EXPECT_NEAR(second_apex, hops[1].apex_height, 0.01) << "speed " << speed;
    }
  }
}

TEST(BallPhysics, ChippedBallEndsRollingOnTheGround) {
  Simulator sim(SimConfig::for_division(Division::kA));
  place_ball(sim, -4.0, 0.0, 2.5, 0.0, 0.0, 2.5);
  testing::run_for(sim, 3.0);
  EXPECT_NE(sim.ball().phase, BallPhase::kFlying);
  EXPECT_EQ(sim.ball().z, 0.0);
}

TEST(BallPhysics, ChippedBallFliesOverARobot) {
  Simulator sim(division_b_config());
  testing::place_robot(sim, {TeamColor::kYellow, 0}, 0.0, 0.0, 0.0);
  // About 1.6 m flight at 4 m/s and 45 degrees: the robot at 0.8 m sees the ball at its apex.
  const double v = 4.0 / std::sqrt(2.0);
  place_ball(sim, -0.8, 0.0, v, 0.0, 0.0, v);
  testing::run_for(sim, 0.6);
  EXPECT_GT(sim.ball().position.x(), 0.3) << "the ball should have passed over the robot";
  for (const SimEvent& e : sim.events()) EXPECT_NE(e.type, SimEventType::kTouch);
}

TEST(BallPhysics, ChipLandingOnARobotDropsBesideIt) {
  for (const double vx : {0.0, 1.0}) {
    Simulator sim(division_b_config());
    testing::place_robot(sim, {TeamColor::kYellow, 0}, 0.0, 0.0, 0.0);
    const RobotSpecs& specs = sim.config().specs(TeamColor::kYellow);
    // Coming down onto the cover, just off the robot's centre.
    place_ball(sim, 0.02, 0.01, vx, 0.0, 0.5, 0.0);
    testing::run_for(sim, 3.0);
    const Vec2 ball = sim.ball().position;
    EXPECT_EQ(sim.ball().z, 0.0);
    // On the carpet beside the robot, never inside it (a ball inside a robot stays there).
    EXPECT_GE(ball.norm(), specs.radius + sim.config().ball_radius - 1e-3) << ball.transpose();
  }
}

TEST(BallPhysics, LowChipHitsARobot) {
  Simulator sim(division_b_config());
  testing::place_robot(sim, {TeamColor::kYellow, 0}, 0.0, 0.0, std::numbers::pi);
  // Thrown flat and low: never above robot height.
  place_ball(sim, -0.5, 0.0, 2.0, 0.0, 0.05, 0.5);
  testing::run_for(sim, 0.5);
  EXPECT_LT(sim.ball().position.x(), 0.0) << "the ball should have bounced off the robot";
}

TEST(BallPhysics, BallIntoGoalStaysIn) {
  for (int sign : {-1, 1}) {
    Simulator sim(division_b_config());
    const FieldGeometry& g = sim.config().geometry;
    place_ball(sim, sign * (g.half_length() - 1.0), 0.1, sign * 4.0, 0.0);
    testing::run_for(sim, 5.0);
    const BallState ball = sim.ball();
    EXPECT_EQ(ball.phase, BallPhase::kStopped);
    EXPECT_GT(sign * ball.position.x(), g.half_length() + sim.config().ball_radius)
        << "fully over the goal line";
    EXPECT_LT(sign * ball.position.x(), g.half_length() + g.goal_depth);
    EXPECT_LT(std::abs(ball.position.y()), g.goal_width / 2.0);
  }
}

TEST(BallPhysics, ChipOverTheGoalDoesNotEnterIt) {
  // Division A leaves 0.4 m between the goal's back wall and the field wall: land there.
  Simulator sim(SimConfig::for_division(Division::kA));
  const FieldGeometry& g = sim.config().geometry;
  // 3 m/s at 45 degrees flies 0.917 m (v^2 / g) and is 0.18 high over the back wall.
  const double v = 3.0 / std::sqrt(2.0);
  const double touchdown_x = g.half_length() + 0.45;
  place_ball(sim, touchdown_x - 9.0 / 9.81, 0.0, v, 0.0, 0.0, v);
  bool inside_below_bar = false;
  for (int i = 0; i < 400; ++i) {
    sim.step();
    const BallState b = sim.ball();
    if (b.position.x() > g.half_length() && b.position.x() < g.half_length() + g.goal_depth &&
        b.z < g.goal_height && std::abs(b.position.y()) < g.goal_width / 2.0) {
      inside_below_bar = true;
    }
  }
  EXPECT_FALSE(inside_below_bar);
  EXPECT_GT(sim.ball().position.x(), g.half_length() + g.goal_depth) << "landed behind the goal";
}

TEST(BallPhysics, BallOffAWallLosesSpeedAndSlidesAgain) {
  Simulator sim(division_b_config());
  const FieldGeometry& g = sim.config().geometry;
  const double wall_y = g.carpet_half_width();
  place_ball(sim, 0.0, wall_y - 0.3, 0.0, 3.0);
  double speed_before = 0.0;
  bool bounced = false;
  for (int i = 0; i < 200 && !bounced; ++i) {
    speed_before = sim.ball().velocity.norm();
    sim.step();
    bounced = sim.ball().velocity.y() < 0.0;
  }
  ASSERT_TRUE(bounced);
  const BallState after = sim.ball();
  EXPECT_NEAR(after.velocity.norm() / speed_before, sim.config().contacts.ball_wall_restitution,
              0.05);
  EXPECT_EQ(after.phase, BallPhase::kSliding);
  // The new sliding phase starts from the post-impact speed: sliding deceleration again.
  const double v1 = sim.ball().velocity.norm();
  sim.step();
  const double v2 = sim.ball().velocity.norm();
  EXPECT_NEAR((v1 - v2) / sim.config().dt, sim.config().ball_model.straight.acc_slide, 0.05);
}

TEST(BallPhysics, FastBallDoesNotTunnelThroughARobot) {
  Simulator sim(division_b_config());
  testing::place_robot(sim, {TeamColor::kBlue, 0}, 1.0, 0.0, std::numbers::pi / 2.0);
  place_ball(sim, 0.0, 0.0, 6.5, 0.0);
  testing::run_for(sim, 0.5);
  EXPECT_LT(sim.ball().position.x(), 1.0);
}

}  // namespace
}  // namespace susano::sim
