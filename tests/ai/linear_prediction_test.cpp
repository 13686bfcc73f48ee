// The seed's linear prediction of a robot, TDP eq. (13).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ai/linear_prediction.h"

namespace susano::ai {
namespace {

TrackedRobot moving_robot() {
  TrackedRobot r;
  r.id = 7;
  r.position = Vec2(1.0, 2.0);
  r.velocity = Vec2(0.5, -1.0);
  r.acceleration = Vec2(2.0, 0.4);
  r.orientation = 0.3;
  return r;
}

TEST(LinearPrediction, Eq13PositionByHand) {
  // t = 0.5: P' = (1, 2) + (0.5, -1) 0.5 + (2, 0.4) 0.125 = (1 + 0.25 + 0.25, 2 - 0.5 + 0.05).
  const Vec2 p = predict_position(moving_robot(), 0.5);
  EXPECT_NEAR(p.x(), 1.5, 1e-12);
  EXPECT_NEAR(p.y(), 1.55, 1e-12);
  // t = 2: (1 + 1 + 4, 2 - 2 + 0.8).
  const Vec2 q = predict_position(moving_robot(), 2.0);
  EXPECT_NEAR(q.x(), 6.0, 1e-12);
  EXPECT_NEAR(q.y(), 0.8, 1e-12);
}

TEST(LinearPrediction, VelocityGoesWithIt) {
  const Vec2 v = predict_velocity(moving_robot(), 0.5);  // (0.5 + 1, -1 + 0.2)
  EXPECT_NEAR(v.x(), 1.5, 1e-12);
  EXPECT_NEAR(v.y(), -0.8, 1e-12);
  const TrackedRobot p = predict_robot(moving_robot(), 0.5);
  EXPECT_EQ(p.id, 7u);
  EXPECT_EQ(p.orientation, 0.3);
  EXPECT_EQ(p.acceleration, moving_robot().acceleration);
  EXPECT_NEAR(p.position.x(), 1.5, 1e-12);
  EXPECT_NEAR(p.velocity.y(), -0.8, 1e-12);
}

TEST(LinearPrediction, NoHorizonIsThePresent) {
  const TrackedRobot r = moving_robot();
  EXPECT_EQ(predict_position(r, 0.0), r.position);
  EXPECT_EQ(predict_position(r, -1.0), r.position);
  EXPECT_EQ(predict_position(r, std::nan("")), r.position);
  EXPECT_EQ(predict_position(r, std::numeric_limits<double>::infinity()), r.position);
  EXPECT_EQ(predict_velocity(r, -1.0), r.velocity);
}

TEST(LinearPrediction, StandingRobotStays) {
  TrackedRobot r;
  r.position = Vec2(-2.0, 1.0);
  EXPECT_EQ(predict_position(r, 3.0), r.position);
}

}  // namespace
}  // namespace susano::ai
