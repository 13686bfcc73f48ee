// ObservedWorld: what a scripted controller sees. Cameras merged (latest frame per camera,
// averaged), teams split by colour, velocities from successive ticks, the field from geometry
// packets, and the referee's situation with the rules' "ball in play".
#include "scenarios/observed_world.h"

#include <gtest/gtest.h>

#include "common/ball_model.h"
#include "common/field_geometry_proto.h"
#include "scenario_test_util.h"

namespace susano::scenarios {
namespace {

using testing::add_ball;
using testing::add_frame;
using testing::add_robot;
using testing::referee;

/// Float millimetres on the wire: positions come back to about a micrometre.
constexpr double kWireTolerance = 1e-5;

void expect_near(const Vec2& actual, const Vec2& expected, double tolerance = kWireTolerance) {
  EXPECT_NEAR(actual.x(), expected.x(), tolerance);
  EXPECT_NEAR(actual.y(), expected.y(), tolerance);
}

Observation observation_at(double t) {
  Observation o;
  o.time = t;
  return o;
}

TEST(ObservedWorld, MergesCamerasAndSplitsTheTeams) {
  ObservedWorld world(TeamColor::kBlue);
  Observation o = observation_at(0.0);
  SSL_DetectionFrame& left = add_frame(o, 0, 0.0);
  add_ball(left, {1.0, 0.5});
  add_robot(left, TeamColor::kBlue, 3, {-1.0, 0.0}, 0.0);
  add_robot(left, TeamColor::kYellow, 1, {2.0, 1.0}, kPi);
  SSL_DetectionFrame& right = add_frame(o, 1, 0.0);
  add_ball(right, {1.02, 0.5});
  add_robot(right, TeamColor::kBlue, 3, {-1.02, 0.0}, 0.0);
  add_robot(right, TeamColor::kBlue, 1, {0.0, 0.0}, 0.5);
  world.update(o);

  ASSERT_TRUE(world.ball());
  expect_near(world.ball()->position, {1.01, 0.5});  // both cameras, averaged
  ASSERT_EQ(world.own_robots().size(), 2u);
  EXPECT_EQ(world.own_robots()[0].id, (RobotId{TeamColor::kBlue, 1}));  // ordered by id
  EXPECT_EQ(world.own_robots()[1].id, (RobotId{TeamColor::kBlue, 3}));
  expect_near(world.own_robots()[1].position, {-1.01, 0.0});
  EXPECT_NEAR(world.own_robots()[0].orientation, 0.5, 1e-6);
  ASSERT_EQ(world.opponents().size(), 1u);
  EXPECT_EQ(world.opponents()[0].id, (RobotId{TeamColor::kYellow, 1}));
  EXPECT_NEAR(std::abs(world.opponents()[0].orientation), kPi, 1e-6);
  EXPECT_EQ(world.own_color(), TeamColor::kBlue);
}

TEST(ObservedWorld, AHiddenBallIsOnTheFrontOfTheRobotWhoseFeedbackSaysItHoldsIt) {
  ObservedWorld world(TeamColor::kBlue);
  Observation first = observation_at(0.0);
  SSL_DetectionFrame& seen = add_frame(first, 0, 0.0);
  add_ball(seen, {0.0965, 0.0});
  add_robot(seen, TeamColor::kBlue, 2, {0.0, 0.0}, 0.0);
  first.feedback.push_back({2, true});
  world.update(first);
  EXPECT_TRUE(world.dribbler_contact(2));
  EXPECT_FALSE(world.dribbler_contact(1));

  // The robot turned a quarter round with the ball; no camera sees the ball now.
  Observation second = observation_at(0.015);
  add_robot(add_frame(second, 0, 0.015), TeamColor::kBlue, 2, {0.0, 0.0}, kPi / 2.0);
  world.update(second);
  ASSERT_TRUE(world.ball());
  expect_near(world.ball()->position, {0.0, 0.0965});

  // Contact lost (the ball rolled off): the ball stays where it was last put.
  Observation third = observation_at(0.03);
  add_robot(add_frame(third, 0, 0.03), TeamColor::kBlue, 2, {0.0, 0.0}, kPi);
  third.feedback.push_back({2, false});
  world.update(third);
  EXPECT_FALSE(world.dribbler_contact(2));
  expect_near(world.ball()->position, {0.0, 0.0965});
}

TEST(ObservedWorld, TakesTheLatestFrameOfEachCamera) {
  ObservedWorld world(TeamColor::kYellow);
  Observation o = observation_at(0.2);
  add_ball(add_frame(o, 0, 0.2), {2.0, 0.0});
  add_ball(add_frame(o, 0, 0.1), {1.0, 0.0});  // older, from the same camera
  world.update(o);
  ASSERT_TRUE(world.ball());
  expect_near(world.ball()->position, {2.0, 0.0});
}

TEST(ObservedWorld, VelocitiesFromSuccessiveTicksAreSmoothed) {
  ObservedWorld world(TeamColor::kBlue);
  Observation first = observation_at(0.0);
  SSL_DetectionFrame& f0 = add_frame(first, 0, 0.0);
  add_ball(f0, {0.0, 0.0});
  add_robot(f0, TeamColor::kBlue, 2, {1.0, 1.0}, 0.0);
  world.update(first);
  EXPECT_EQ(world.ball()->velocity, Vec2::Zero());

  Observation second = observation_at(0.1);
  SSL_DetectionFrame& f1 = add_frame(second, 0, 0.1);
  add_ball(f1, {0.1, 0.0});                             // 1 m/s
  add_robot(f1, TeamColor::kBlue, 2, {1.0, 0.8}, 0.0);  // -2 m/s along y
  world.update(second);
  // Half the newest finite difference, half the previous estimate (0).
  expect_near(world.ball()->velocity, {0.5, 0.0}, 1e-3);
  expect_near(world.own_robots()[0].velocity, {0.0, -1.0}, 1e-3);
}

TEST(ObservedWorld, FollowsTheBallClosestToTheLastOne) {
  ObservedWorld world(TeamColor::kBlue);
  Observation first = observation_at(0.0);
  add_ball(add_frame(first, 0, 0.0), {0.0, 0.0});
  world.update(first);
  Observation second = observation_at(0.015);
  SSL_DetectionFrame& f = add_frame(second, 0, 0.015);
  add_ball(f, {3.0, 2.0});  // a false detection far away
  add_ball(f, {0.01, 0.0});
  world.update(second);
  expect_near(world.ball()->position, {0.01, 0.0});
}

TEST(ObservedWorld, KeepsThePictureOnATickWithoutFramesAndIgnoresBadIds) {
  ObservedWorld world(TeamColor::kBlue);
  Observation first = observation_at(0.0);
  SSL_DetectionFrame& f = add_frame(first, 0, 0.0);
  add_ball(f, {0.5, 0.5});
  add_robot(f, TeamColor::kBlue, 4, {1.0, 0.0}, 0.0);
  add_robot(f, TeamColor::kBlue, kMaxRobotId + 1, {2.0, 0.0}, 0.0);  // no such pattern
  world.update(first);
  ASSERT_EQ(world.own_robots().size(), 1u);
  world.update(observation_at(0.015));
  ASSERT_TRUE(world.ball());
  expect_near(world.ball()->position, {0.5, 0.5});
  ASSERT_EQ(world.own_robots().size(), 1u);
  EXPECT_EQ(world.own_robots()[0].id.id, 4u);
  EXPECT_DOUBLE_EQ(world.time(), 0.015);
}

TEST(ObservedWorld, FieldFromTheGeometryPacketAndAGoodOneKeptOverABadOne) {
  ObservedWorld world(TeamColor::kBlue);
  EXPECT_EQ(world.field().division, Division::kB);  // before any packet
  Observation o = observation_at(0.0);
  o.geometry = to_geometry_data(FieldGeometry::division_a(), ball_presets::erforce_field());
  o.geometry_is_new = true;
  world.update(o);
  EXPECT_EQ(world.field().division, Division::kA);
  EXPECT_DOUBLE_EQ(world.field().field_length, 12.0);

  o.geometry->mutable_field()->set_field_length(0);  // unusable
  world.update(o);
  EXPECT_DOUBLE_EQ(world.field().field_length, 12.0);
}

TEST(ObservedWorld, OwnSideAndGoalsFromTheReferee) {
  ObservedWorld world(TeamColor::kBlue);
  Observation o = observation_at(0.0);
  o.referee = referee(Referee_Command_STOP, 1, /*blue_on_positive_half=*/true);
  world.update(o);
  EXPECT_EQ(world.own_side(), 1);
  EXPECT_EQ(world.own_goal(), Vec2(4.5, 0.0));
  EXPECT_EQ(world.opponent_goal(), Vec2(-4.5, 0.0));
  EXPECT_EQ(world.situation(), GameSituation::kStop);
}

TEST(ObservedWorld, AFreeKickIsRunningPlayOnceTheBallMoved5cm) {
  ObservedWorld world(TeamColor::kBlue);
  const auto tick = [&](double t, const Vec2& ball) {
    Observation o = observation_at(t);
    add_ball(add_frame(o, 0, t), ball);
    o.referee = referee(Referee_Command_DIRECT_FREE_BLUE, 7);
    world.update(o);
  };
  tick(0.0, {1.0, 1.0});
  EXPECT_EQ(world.situation(), GameSituation::kOurFreeKick);
  tick(0.1, {1.04, 1.0});
  EXPECT_EQ(world.situation(), GameSituation::kOurFreeKick);  // 4 cm: not yet in play
  tick(0.2, {1.06, 1.0});
  EXPECT_EQ(world.situation(), GameSituation::kRunning);
  // The referee's command is unchanged; only the reading is.
  EXPECT_EQ(world.referee().situation(), GameSituation::kOurFreeKick);
}

TEST(ObservedWorld, AFreeKickNotTakenInTimeIsRunningPlayToo) {
  ObservedWorld world(TeamColor::kYellow);
  const auto tick = [&](double t) {
    Observation o = observation_at(t);
    add_ball(add_frame(o, 0, t), {1.0, 1.0});
    o.referee = referee(Referee_Command_DIRECT_FREE_BLUE, 3);
    world.update(o);
  };
  tick(0.0);
  EXPECT_EQ(world.situation(), GameSituation::kTheirFreeKick);
  tick(9.9);
  EXPECT_EQ(world.situation(), GameSituation::kTheirFreeKick);
  tick(10.1);  // Division B: 10 s (rules 5.4)
  EXPECT_EQ(world.situation(), GameSituation::kRunning);
}

}  // namespace
}  // namespace susano::scenarios
