// Kicker (speed clamp, recharge, contact needed, chip).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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

RobotCommand kick_command(double speed, double angle_deg = 0.0) {
  RobotCommand c = local_command(0, 0.0, 0.0, 0.0);
  c.kick_speed = speed;
  c.kick_angle = angle_deg;
  return c;
}

int count_kicks(const Simulator& sim) {
  int kicks = 0;
  for (const SimEvent& e : sim.events()) kicks += e.type == SimEventType::kKick;
  return kicks;
}

TEST(Kicker, KicksAlongTheHeadingAtTheCommandedSpeed) {
  Simulator sim(division_b_config());
  robot_with_ball_on_front(sim, kBlue0);
  ASSERT_TRUE(sim.robot(kBlue0)->dribbler_ball_contact);
  ASSERT_FALSE(sim.command(TeamColor::kBlue, kick_command(4.0)).has_value());
  sim.step();
  ASSERT_EQ(count_kicks(sim), 1);
  EXPECT_NEAR(sim.events().back().speed, 4.0, 1e-3);
  // One step of sliding deceleration later.
  EXPECT_NEAR(sim.ball().velocity.x(), 4.0, 0.05);
  EXPECT_NEAR(sim.ball().velocity.y(), 0.0, 1e-3);
}

TEST(Kicker, ClampsToTheRobotsMaximum) {
  Simulator sim(division_b_config());
  robot_with_ball_on_front(sim, kBlue0);
  ASSERT_FALSE(sim.command(TeamColor::kBlue, kick_command(10.0)).has_value());
  sim.step();
  ASSERT_EQ(count_kicks(sim), 1);
  EXPECT_NEAR(sim.events().back().speed, sim.config().specs(TeamColor::kBlue).max_linear_kick_speed,
              1e-3);
}

TEST(Kicker, NeedsTheBallOnTheFront) {
  Simulator sim(division_b_config());
  robot_with_ball_on_front(sim, kBlue0, 0.03);
  ASSERT_FALSE(sim.robot(kBlue0)->dribbler_ball_contact);
  ASSERT_FALSE(sim.command(TeamColor::kBlue, kick_command(4.0)).has_value());
  run_for(sim, 0.05);
  EXPECT_EQ(count_kicks(sim), 0);
  EXPECT_LT(sim.ball().velocity.norm(), 0.01);
}

TEST(Kicker, BallBesideTheFrontIsNotKicked) {
  Simulator sim(division_b_config());
  place_robot(sim, kBlue0, 0.0, 0.0, 0.0);
  // Touching the rounded hull beside the front, not the front.
  const double r = sim.config().specs(TeamColor::kBlue).radius + sim.config().ball_radius;
  place_ball(sim, r * std::cos(1.0), r * std::sin(1.0));
  ASSERT_TRUE(sim.robot(kBlue0)->touching_ball);
  ASSERT_FALSE(sim.robot(kBlue0)->dribbler_ball_contact);
  ASSERT_FALSE(sim.command(TeamColor::kBlue, kick_command(4.0)).has_value());
  run_for(sim, 0.05);
  EXPECT_EQ(count_kicks(sim), 0);
}

TEST(Kicker, RechargesBeforeTheNextKick) {
  Simulator sim(division_b_config());
  robot_with_ball_on_front(sim, kBlue0);
  ASSERT_FALSE(sim.command(TeamColor::kBlue, kick_command(1.0)).has_value());
  sim.step();
  ASSERT_EQ(count_kicks(sim), 1);
  sim.clear_events();
  // Put the ball straight back: within the recharge time nothing fires.
  const double recharge = sim.config().kicker.recharge_time;
  const double front = sim.config().specs(TeamColor::kBlue).center_to_dribbler;
  for (double t = 0.0; t < recharge - 0.02; t += sim.config().dt) {
    place_ball(sim, front + sim.config().ball_radius, 0.0);
    ASSERT_FALSE(sim.command(TeamColor::kBlue, kick_command(1.0)).has_value());
    sim.step();
  }
  EXPECT_EQ(count_kicks(sim), 0);
  run_for(sim, 0.03);
  place_ball(sim, front + sim.config().ball_radius, 0.0);
  ASSERT_FALSE(sim.command(TeamColor::kBlue, kick_command(1.0)).has_value());
  sim.step();
  EXPECT_EQ(count_kicks(sim), 1);
}

TEST(Kicker, AddsTheRobotsVelocity) {
  Simulator sim(division_b_config());
  robot_with_ball_on_front(sim, kBlue0);
  RobotTeleport moving;
  moving.id = kBlue0;
  moving.v_y = 1.0;
  ASSERT_FALSE(sim.teleport_robot(moving).has_value());
  RobotCommand c = kick_command(3.0);
  c.move = GlobalVelocity{0.0, 1.0, 0.0};
  ASSERT_FALSE(sim.command(TeamColor::kBlue, c).has_value());
  sim.step();
  ASSERT_EQ(count_kicks(sim), 1);
  EXPECT_NEAR(sim.events().back().speed, std::hypot(3.0, 1.0), 0.01);
}

TEST(Kicker, ChipKickFlies) {
  Simulator sim(division_b_config());
  robot_with_ball_on_front(sim, kBlue0);
  ASSERT_FALSE(sim.command(TeamColor::kBlue, kick_command(4.0, 45.0)).has_value());
  sim.step();
  ASSERT_EQ(count_kicks(sim), 1);
  EXPECT_EQ(sim.ball().phase, BallPhase::kFlying);
  EXPECT_NEAR(sim.ball().velocity.x(), 4.0 / std::sqrt(2.0), 1e-3);
  // Chip clamp is the chip maximum.
  EXPECT_LE(sim.events().back().speed, sim.config().specs(TeamColor::kBlue).max_chip_kick_speed);
}

}  // namespace
}  // namespace susano::sim
