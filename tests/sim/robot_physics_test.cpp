// Robots: the onboard controller's limits, collisions, the command timeout, wheel kinematics.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/geometry.h"
#include "sim/motion_control.h"
#include "sim/simulator.h"
#include "sim/wheel_kinematics.h"
#include "sim_test_util.h"

namespace susano::sim {
namespace {

using testing::division_b_config;
using testing::drive_for;
using testing::local_command;
using testing::place_robot;

constexpr RobotId kBlue0{TeamColor::kBlue, 0};

// Puts the ball out of the way in a corner, so that robots meet only each other.
void move_ball_away(Simulator& sim) {
  testing::place_ball(sim, -4.5, -3.2);
}

TEST(RobotDrive, SpeedsUpWithTheSpeedUpLimitAndHoldsTheTarget) {
  Simulator sim(division_b_config());
  move_ball_away(sim);
  place_robot(sim, kBlue0, -2.0, 0.0, 0.0);
  const RobotLimits& limits = sim.config().specs(TeamColor::kBlue).limits;
  const double target = 2.0;
  // Halfway through the ramp the speed is half the target: a = 3 m/s^2 for 1/3 s.
  const double ramp = target / limits.acc_speedup_absolute_max;
  drive_for(sim, TeamColor::kBlue, local_command(0, target, 0.0, 0.0), ramp / 2.0);
  EXPECT_NEAR(sim.robot(kBlue0)->velocity.x(), target / 2.0, 0.02);
  drive_for(sim, TeamColor::kBlue, local_command(0, target, 0.0, 0.0), ramp);
  EXPECT_NEAR(sim.robot(kBlue0)->velocity.x(), target, 0.01);
  EXPECT_NEAR(sim.robot(kBlue0)->velocity.y(), 0.0, 0.01);
}

TEST(RobotDrive, BrakesWithTheBrakeLimit) {
  Simulator sim(division_b_config());
  move_ball_away(sim);
  place_robot(sim, kBlue0, -3.0, 0.0, 0.0);
  drive_for(sim, TeamColor::kBlue, local_command(0, 3.0, 0.0, 0.0), 1.5);
  ASSERT_NEAR(sim.robot(kBlue0)->velocity.x(), 3.0, 0.01);
  const RobotLimits& limits = sim.config().specs(TeamColor::kBlue).limits;
  const double brake_time = 3.0 / limits.acc_brake_absolute_max;  // 0.5 s
  drive_for(sim, TeamColor::kBlue, local_command(0, 0.0, 0.0, 0.0), brake_time / 2.0);
  EXPECT_NEAR(sim.robot(kBlue0)->velocity.x(), 1.5, 0.05);
  drive_for(sim, TeamColor::kBlue, local_command(0, 0.0, 0.0, 0.0), brake_time);
  EXPECT_NEAR(sim.robot(kBlue0)->velocity.norm(), 0.0, 0.01);
}

TEST(RobotDrive, RespectsTheMaximumSpeeds) {
  Simulator sim(division_b_config());
  move_ball_away(sim);
  place_robot(sim, kBlue0, -4.0, -2.0, std::numbers::pi / 4.0);
  const RobotLimits& limits = sim.config().specs(TeamColor::kBlue).limits;
  drive_for(sim, TeamColor::kBlue, local_command(0, 10.0, 0.0, 0.0), 1.5);
  EXPECT_NEAR(sim.robot(kBlue0)->velocity.norm(), limits.vel_absolute_max, 0.01);
  drive_for(sim, TeamColor::kBlue, local_command(0, 0.0, 0.0, 100.0), 1.0);
  EXPECT_NEAR(sim.robot(kBlue0)->angular_velocity, limits.vel_angular_max, 0.01);
}

TEST(RobotDrive, AngularAccelerationIsLimited) {
  Simulator sim(division_b_config());
  move_ball_away(sim);
  place_robot(sim, kBlue0, 0.0, 0.0, 0.0);
  const RobotLimits& limits = sim.config().specs(TeamColor::kBlue).limits;
  drive_for(sim, TeamColor::kBlue, local_command(0, 0.0, 0.0, 10.0), 0.1);
  EXPECT_NEAR(sim.robot(kBlue0)->angular_velocity, limits.acc_speedup_angular_max * 0.1, 0.05);
}

TEST(RobotDrive, GlobalVelocityIsInTheFieldFrame) {
  Simulator sim(division_b_config());
  move_ball_away(sim);
  place_robot(sim, kBlue0, 0.0, 0.0, std::numbers::pi / 2.0);
  RobotCommand c;
  c.id = 0;
  c.move = GlobalVelocity{1.0, 0.0, 0.0};
  drive_for(sim, TeamColor::kBlue, c, 1.0);
  EXPECT_NEAR(sim.robot(kBlue0)->velocity.x(), 1.0, 0.01);
  EXPECT_NEAR(sim.robot(kBlue0)->velocity.y(), 0.0, 0.01);
}

TEST(RobotDrive, LocalVelocityTurnsWithTheRobot) {
  Simulator sim(division_b_config());
  move_ball_away(sim);
  place_robot(sim, kBlue0, 0.0, 0.0, std::numbers::pi / 2.0);
  drive_for(sim, TeamColor::kBlue, local_command(0, 1.0, 0.0, 0.0), 1.0);
  EXPECT_NEAR(sim.robot(kBlue0)->velocity.x(), 0.0, 0.01);
  EXPECT_NEAR(sim.robot(kBlue0)->velocity.y(), 1.0, 0.01);
}

TEST(RobotDrive, WheelVelocitiesDriveTheRobot) {
  Simulator sim(division_b_config());
  move_ball_away(sim);
  place_robot(sim, kBlue0, 0.0, 0.0, 0.0);
  const WheelKinematics kinematics(sim.config().specs(TeamColor::kBlue).wheel_angles,
                                   sim.config().drive.wheel_distance);
  RobotCommand c;
  c.id = 0;
  c.move = kinematics.wheels_from_local({0.5, -0.3, 1.0});
  drive_for(sim, TeamColor::kBlue, c, 1.0);
  const RobotState r = *sim.robot(kBlue0);
  EXPECT_NEAR(r.angular_velocity, 1.0, 0.01);
  // Local velocity of the turning robot.
  const double th = r.orientation;
  EXPECT_NEAR(std::cos(th) * r.velocity.x() + std::sin(th) * r.velocity.y(), 0.5, 0.02);
  EXPECT_NEAR(-std::sin(th) * r.velocity.x() + std::cos(th) * r.velocity.y(), -0.3, 0.02);
}

TEST(WheelKinematics, RoundTrip) {
  const WheelKinematics kinematics(RobotWheelAngles{}, 0.08);
  const LocalVelocity local{1.2, -0.7, 3.0};
  const LocalVelocity back = kinematics.local_from_wheels(kinematics.wheels_from_local(local));
  EXPECT_NEAR(back.forward, local.forward, 1e-9);
  EXPECT_NEAR(back.left, local.left, 1e-9);
  EXPECT_NEAR(back.angular, local.angular, 1e-9);
  // Pure rotation: every wheel runs at omega times the wheel distance.
  const WheelVelocity spin = kinematics.wheels_from_local({0.0, 0.0, 2.0});
  EXPECT_NEAR(spin.front_right, 0.16, 1e-9);
  EXPECT_NEAR(spin.back_left, 0.16, 1e-9);
}

TEST(RobotDrive, StopsWhenCommandsStop) {
  Simulator sim(division_b_config());
  move_ball_away(sim);
  place_robot(sim, kBlue0, -3.0, 0.0, 0.0);
  drive_for(sim, TeamColor::kBlue, local_command(0, 2.0, 0.0, 0.0), 1.0);
  ASSERT_NEAR(sim.robot(kBlue0)->velocity.x(), 2.0, 0.01);
  // Still following the last command within the timeout ...
  testing::run_for(sim, 0.09);
  EXPECT_NEAR(sim.robot(kBlue0)->velocity.x(), 2.0, 0.01);
  // ... then braking to a stop.
  testing::run_for(sim, 1.0);
  EXPECT_NEAR(sim.robot(kBlue0)->velocity.norm(), 0.0, 0.01);
}

TEST(RobotCollisions, RobotsCannotOverlap) {
  Simulator sim(division_b_config());
  move_ball_away(sim);
  const RobotId a{TeamColor::kBlue, 1}, b{TeamColor::kYellow, 1};
  place_robot(sim, a, -1.0, 0.0, 0.0);
  place_robot(sim, b, 1.0, 0.02, std::numbers::pi);
  const double radius = sim.config().specs(TeamColor::kBlue).radius;
  double closest = 1e9;
  double fastest_collision = 0.0;
  for (int i = 0; i < 600; ++i) {
    ASSERT_FALSE(sim.command(TeamColor::kBlue, local_command(1, 3.0, 0.0, 0.0)).has_value());
    ASSERT_FALSE(sim.command(TeamColor::kYellow, local_command(1, 3.0, 0.0, 0.0)).has_value());
    sim.step();
    closest = std::min(closest, (sim.robot(a)->position - sim.robot(b)->position).norm());
    for (const SimEvent& e : sim.events()) {
      if (e.type == SimEventType::kRobotCollision) {
        fastest_collision = std::max(fastest_collision, e.speed);
      }
    }
    sim.clear_events();
  }
  // Both drove at up to 3 m/s towards each other: the first contact is fast.
  EXPECT_GT(fastest_collision, 2.0);
  // Box2D keeps at most its linear slop (0.5 mm at our scale) of overlap.
  EXPECT_GT(closest, 2.0 * radius - 0.002);
}

TEST(RobotCollisions, RobotsStayInsideTheWalls) {
  Simulator sim(division_b_config());
  move_ball_away(sim);
  place_robot(sim, kBlue0, 4.0, 2.5, std::numbers::pi / 4.0);
  drive_for(sim, TeamColor::kBlue, local_command(0, 3.0, 0.0, 0.0), 2.0);
  const FieldGeometry& g = sim.config().geometry;
  const RobotState r = *sim.robot(kBlue0);
  EXPECT_LT(r.position.x(), g.carpet_half_length());
  EXPECT_LT(r.position.y(), g.carpet_half_width());
}

TEST(MotionControl, EllipticalLimitUsesBrakeAlongTheMotion) {
  RobotLimits limits;
  const Vec2 a = limited_linear_acceleration({2.0, 0.0}, {0.0, 0.0}, limits, 0.005);
  EXPECT_NEAR(a.x(), -limits.acc_brake_absolute_max, 1e-9);
  const Vec2 b = limited_linear_acceleration({2.0, 0.0}, {2.0, 2.0}, limits, 0.005);
  EXPECT_NEAR(b.y(), limits.acc_speedup_absolute_max, 1e-9);
  EXPECT_NEAR(b.x(), 0.0, 1e-9);
}

TEST(RobotPresence, TeleportRemovesAndRestoresRobots) {
  Simulator sim(division_b_config());
  move_ball_away(sim);
  EXPECT_TRUE(sim.robots().empty());
  place_robot(sim, kBlue0, 1.0, 1.0, 0.0);
  ASSERT_EQ(sim.robots().size(), 1u);
  RobotTeleport remove;
  remove.id = kBlue0;
  remove.present = false;
  ASSERT_FALSE(sim.teleport_robot(remove).has_value());
  EXPECT_TRUE(sim.robots().empty());
  EXPECT_TRUE(sim.command(TeamColor::kBlue, local_command(0, 1.0, 0.0, 0.0)).has_value());
}

}  // namespace
}  // namespace susano::sim
