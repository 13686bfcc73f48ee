// Kicker (speed clamp, recharge, contact needed, chip) and its realism (speed, direction and
// chip angle noise).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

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

// What 1000 kicks of a robot at rest at the origin, facing +x, commanded at `speed` [m/s] and
// `angle_deg`, actually did.
struct KickSpread {
  std::vector<double> speed;      // [m/s] 3D, as the kick events say
  std::vector<double> direction;  // [rad] of the ground velocity, about the heading (0)
  std::vector<double> angle;      // [rad] above the ground
  std::vector<double> commanded;  // [m/s] as the kick events say
};

constexpr int kKicks = 1000;

KickSpread kick_many(const RobotRealism& realism, double speed, double angle_deg,
                     std::uint64_t seed = 7) {
  Simulator sim(division_b_config(), realism, seed);
  KickSpread spread;
  const double recharge = sim.config().kicker.recharge_time;
  while (spread.speed.size() < kKicks) {
    robot_with_ball_on_front(sim, kBlue0);
    EXPECT_FALSE(sim.command(TeamColor::kBlue, kick_command(speed, angle_deg)).has_value());
    sim.clear_events();
    sim.step();
    for (const SimEvent& e : sim.events()) {
      if (e.type != SimEventType::kKick) continue;
      spread.speed.push_back(e.speed);
      spread.direction.push_back(e.kick_direction);
      spread.angle.push_back(to_radians(e.kick_angle));
      spread.commanded.push_back(e.commanded_speed);
    }
    run_for(sim, recharge);
  }
  return spread;
}

double mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double sum = 0.0;
  for (double x : v) sum += (x - m) * (x - m);
  return std::sqrt(sum / static_cast<double>(v.size() - 1));
}

// The spread of 1000 kicks matches the configured noise: the mean is the commanded value within
// 10% of the standard deviation, and the standard deviation is the configured one within 10%.
void expect_spread(const std::vector<double>& v, double expected_mean, double sigma,
                   const char* what) {
  ASSERT_EQ(v.size(), static_cast<std::size_t>(kKicks)) << what;
  EXPECT_NEAR(mean(v), expected_mean, 0.1 * sigma) << what;
  EXPECT_NEAR(stddev(v), sigma, 0.1 * sigma) << what;
}

TEST(KickerRealism, SpeedSpreadsWithItsRelativeAndAbsoluteParts) {
  RobotRealism realism;
  realism.kick_speed_noise = 0.1;
  realism.kick_speed_noise_relative = 0.08;
  const double speed = 5.0;
  const KickSpread kicks = kick_many(realism, speed, 0.0);
  expect_spread(kicks.speed, speed, std::hypot(0.1, 0.08 * speed), "kick speed");
  for (double commanded : kicks.commanded) EXPECT_EQ(commanded, speed);
  for (double direction : kicks.direction) EXPECT_EQ(direction, 0.0);  // straight along +x
}

TEST(KickerRealism, DirectionSpreadsAboutTheHeading) {
  RobotRealism realism;
  realism.kick_direction_noise = 0.035;
  const KickSpread kicks = kick_many(realism, 4.0, 0.0);
  expect_spread(kicks.direction, 0.0, 0.035, "kick direction");
  for (double speed : kicks.speed) EXPECT_NEAR(speed, 4.0, 1e-9);
}

TEST(KickerRealism, ChipAngleSpreadsAboutTheCommandedAngle) {
  RobotRealism realism;
  realism.chip_angle_noise = 0.035;
  const KickSpread kicks = kick_many(realism, 4.0, 45.0);
  expect_spread(kicks.angle, std::numbers::pi / 4.0, 0.035, "chip angle");
}

TEST(KickerRealism, EachErrorHasItsOwnStream) {
  // Turning the direction and chip noise on leaves the speed draws as they were.
  RobotRealism speed_only;
  speed_only.kick_speed_noise = 0.2;
  RobotRealism all = speed_only;
  all.kick_direction_noise = 0.05;
  all.chip_angle_noise = 0.05;
  const KickSpread a = kick_many(speed_only, 3.0, 0.0, 11);
  const KickSpread b = kick_many(all, 3.0, 0.0, 11);
  ASSERT_EQ(a.speed.size(), b.speed.size());
  for (std::size_t i = 0; i < a.speed.size(); ++i) EXPECT_DOUBLE_EQ(a.speed[i], b.speed[i]);
  // Another seed, other kicks.
  EXPECT_NE(kick_many(speed_only, 3.0, 0.0, 12).speed, a.speed);
}

TEST(KickerRealism, WithoutNoiseEveryKickIsExact) {
  const KickSpread kicks = kick_many(RobotRealism{}, 4.0, 0.0);
  for (double speed : kicks.speed) EXPECT_NEAR(speed, 4.0, 1e-12);
  for (double direction : kicks.direction) EXPECT_EQ(direction, 0.0);
}

}  // namespace
}  // namespace susano::sim
