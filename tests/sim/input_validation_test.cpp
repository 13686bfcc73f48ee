// Bad numbers from outside never reach Box2D: they are rejected with an error naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/simulator.h"
#include "sim_test_util.h"

namespace susano::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

class InputValidation : public ::testing::Test {
 protected:
  InputValidation() : sim_(testing::division_b_config()) {
    testing::place_robot(sim_, {TeamColor::kBlue, 2}, 0.0, 0.0, 0.0);
    hash_before_ = sim_.state_hash();
  }

  void expect_rejected(const SimResult& result, const std::string& field) {
    ASSERT_TRUE(result.has_value()) << "expected an error about " << field;
    EXPECT_NE(result->message.find(field), std::string::npos) << result->message;
    EXPECT_FALSE(result->code.empty());
    // Nothing changed, and stepping stays finite.
    EXPECT_EQ(sim_.state_hash(), hash_before_);
    for (int i = 0; i < 10; ++i) sim_.step();
    for (const RobotState& r : sim_.robots()) {
      EXPECT_TRUE(std::isfinite(r.position.x()) && std::isfinite(r.position.y()));
      EXPECT_TRUE(std::isfinite(r.orientation));
    }
    EXPECT_TRUE(std::isfinite(sim_.ball().position.x()));
    hash_before_ = sim_.state_hash();
  }

  Simulator sim_;
  std::uint64_t hash_before_ = 0;
};

TEST_F(InputValidation, NonFiniteVelocityCommands) {
  for (double bad : {kNaN, kInf, -kInf}) {
    RobotCommand c;
    c.id = 2;
    c.move = LocalVelocity{bad, 0.0, 0.0};
    expect_rejected(sim_.command(TeamColor::kBlue, c), "local_velocity.forward");
    c.move = GlobalVelocity{0.0, 0.0, bad};
    expect_rejected(sim_.command(TeamColor::kBlue, c), "global_velocity.angular");
    c.move = WheelVelocity{0.0, bad, 0.0, 0.0};
    expect_rejected(sim_.command(TeamColor::kBlue, c), "wheel_velocity.back_right");
  }
}

TEST_F(InputValidation, NonFiniteKickAndDribbler) {
  RobotCommand c;
  c.id = 2;
  c.kick_speed = kNaN;
  expect_rejected(sim_.command(TeamColor::kBlue, c), "kick_speed");
  c.kick_speed = 1.0;
  c.kick_angle = kInf;
  expect_rejected(sim_.command(TeamColor::kBlue, c), "kick_angle");
  c.kick_angle = 0.0;
  c.dribbler_speed = -kInf;
  expect_rejected(sim_.command(TeamColor::kBlue, c), "dribbler_speed");
  c.dribbler_speed = 0.0;
  c.kick_speed = -1.0;
  expect_rejected(sim_.command(TeamColor::kBlue, c), "kick_speed");
}

TEST_F(InputValidation, BadRobotIds) {
  RobotCommand c;
  c.id = 16;
  expect_rejected(sim_.command(TeamColor::kBlue, c), "id");
  c.id = 3;  // not on the field
  expect_rejected(sim_.command(TeamColor::kBlue, c), "not on the field");
}

TEST_F(InputValidation, NonFiniteBallTeleports) {
  BallTeleport t;
  t.x = kNaN;
  expect_rejected(sim_.teleport_ball(t), "x");
  t.x.reset();
  t.vy = kInf;
  expect_rejected(sim_.teleport_ball(t), "vy");
  t.vy.reset();
  t.z = -kInf;
  expect_rejected(sim_.teleport_ball(t), "z");
  t.z = -1.0;
  expect_rejected(sim_.teleport_ball(t), "z");
  t.z.reset();
  t.x = 100.0;
  expect_rejected(sim_.teleport_ball(t), "outside the field");
  t.x.reset();
  t.vx = 1000.0;
  expect_rejected(sim_.teleport_ball(t), "speed");
}

TEST_F(InputValidation, NonFiniteRobotTeleports) {
  RobotTeleport t;
  t.id = {TeamColor::kBlue, 2};
  t.orientation = kNaN;
  expect_rejected(sim_.teleport_robot(t), "orientation");
  t.orientation.reset();
  t.v_angular = kInf;
  expect_rejected(sim_.teleport_robot(t), "v_angular");
  t.v_angular = 0.0;
  t.y = -50.0;
  expect_rejected(sim_.teleport_robot(t), "outside the field");
  t.y.reset();
  t.id.id = 99;
  expect_rejected(sim_.teleport_robot(t), "id");
}

TEST(SimConfigValidation, RejectsBadConfigurations) {
  SimConfig config;
  config.dt = kNaN;
  EXPECT_TRUE(config.validate().has_value());
  EXPECT_THROW(Simulator{config}, std::invalid_argument);
  config = SimConfig{};
  config.ball_model.straight.k_switch = 1.5;
  EXPECT_TRUE(config.validate().has_value());
  config = SimConfig{};
  config.specs(TeamColor::kYellow).center_to_dribbler = 0.1;
  EXPECT_TRUE(config.validate().has_value());
  EXPECT_FALSE(SimConfig{}.validate().has_value());
}

}  // namespace
}  // namespace susano::sim
