// The ball as a camera sees it past the robots (ER-Force's invisible ball): hidden behind a robot
// on the line to the camera, visible beside it, partly visible at the edge.
#include <gtest/gtest.h>

#include <array>
#include <numbers>
#include <span>

#include "sim/ball_visibility.h"

namespace susano::sim {
namespace {

constexpr double kBallRadius = 0.0215;
const Eigen::Vector3d kCamera(0.0, 0.0, 4.0);  // [m] above the field's centre

RobotState robot_at(double x, double y, double orientation) {
  RobotState r;
  r.id = {TeamColor::kBlue, 0};
  r.position = {x, y};
  r.orientation = orientation;
  return r;
}

Eigen::Vector3d ball_at(double x, double y) {
  return {x, y, kBallRadius};
}

const std::array<RobotSpecs, 2> kSpecs{};

// A robot 3 m from the point below the camera, its back (the round hull) towards +x.
const RobotState kRobot = robot_at(3.0, 0.0, std::numbers::pi);
// Just behind it as seen from the camera: 2 mm off its hull, on the line to the camera.
const double kBehind = 3.0 + RobotSpecs{}.radius + kBallRadius + 0.002;

TEST(BallVisibility, NoRobotHidesNothing) {
  const Eigen::Vector3d centre = ball_at(kBehind, 0.0);
  const BallVisibility view = ball_visibility(kCamera, centre, kBallRadius, {}, kSpecs);
  EXPECT_EQ(view.fraction, 1.0);
  EXPECT_EQ(view.centre, centre);
}

TEST(BallVisibility, ABallBehindARobotOnTheLineToTheCameraIsHidden) {
  const BallVisibility view =
      ball_visibility(kCamera, ball_at(kBehind, 0.0), kBallRadius, std::span(&kRobot, 1), kSpecs);
  EXPECT_LT(view.fraction, 0.05);
}

TEST(BallVisibility, ABallBesideOrBeforeTheRobotIsSeen) {
  for (const Eigen::Vector3d& centre : {ball_at(kBehind, 0.25), ball_at(kBehind, -0.25),
                                        ball_at(3.0 - 0.2, 0.0), ball_at(kBehind + 0.3, 0.0)}) {
    const BallVisibility view =
        ball_visibility(kCamera, centre, kBallRadius, std::span(&kRobot, 1), kSpecs);
    EXPECT_EQ(view.fraction, 1.0) << centre.transpose();
    EXPECT_EQ(view.centre, centre);
  }
}

TEST(BallVisibility, ABallAtTheEdgeIsPartlySeenAtTheCentreOfWhatIsVisible) {
  // Half a ball past the robot's side: the visible part is the side away from the robot.
  const double side = RobotSpecs{}.radius;
  const Eigen::Vector3d centre = ball_at(3.0 + 0.04, side);
  const BallVisibility view =
      ball_visibility(kCamera, centre, kBallRadius, std::span(&kRobot, 1), kSpecs);
  EXPECT_GT(view.fraction, 0.2);
  EXPECT_LT(view.fraction, 0.8);
  EXPECT_GT(view.centre.y(), centre.y());  // shifted to the visible side
  EXPECT_EQ(view.centre.z(), centre.z());
}

TEST(BallVisibility, TheRobotsHeightAndTheCameraDecide) {
  // A flat robot (3 cm) hides only the lowest part of the ball ...
  std::array<RobotSpecs, 2> flat{};
  for (RobotSpecs& s : flat) s.height = 0.03;
  EXPECT_GT(
      ball_visibility(kCamera, ball_at(kBehind, 0.0), kBallRadius, std::span(&kRobot, 1), flat)
          .fraction,
      0.9);
  // ... and a camera right above the ball sees it past any robot beside it.
  const Eigen::Vector3d above(kBehind, 0.0, 4.0);
  EXPECT_EQ(
      ball_visibility(above, ball_at(kBehind, 0.0), kBallRadius, std::span(&kRobot, 1), kSpecs)
          .fraction,
      1.0);
}

TEST(BallVisibility, TheFlatFrontHidesLessThanTheRoundBack) {
  // The same robot turned round: its flat front (at 0.075 m) faces the ball, which lies on it.
  const RobotState facing = robot_at(3.0, 0.0, 0.0);
  const double on_front = 3.0 + RobotSpecs{}.center_to_dribbler + kBallRadius;
  const double front_fraction =
      ball_visibility(kCamera, ball_at(on_front, 0.0), kBallRadius, std::span(&facing, 1), kSpecs)
          .fraction;
  // Seen from 3 m away and 4 m up, the ball at a dribbler facing away is mostly hidden.
  EXPECT_LT(front_fraction, 0.4);
  // Facing the camera, the robot hides nothing of the ball on its front.
  const RobotState towards = robot_at(3.0, 0.0, std::numbers::pi);
  const double near_front = 3.0 - RobotSpecs{}.center_to_dribbler - kBallRadius;
  EXPECT_EQ(ball_visibility(kCamera, ball_at(near_front, 0.0), kBallRadius, std::span(&towards, 1),
                            kSpecs)
                .fraction,
            1.0);
}

}  // namespace
}  // namespace susano::sim
