// The scripted controllers `idle` and `chaser` and their motion helpers: what each commands in
// the referee's situations, from observations written by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scenario_test_util.h"
#include "scenarios/scripted/chaser_controller.h"
#include "scenarios/scripted/controller_registry.h"
#include "scenarios/scripted/idle_controller.h"
#include "scenarios/scripted/motion.h"

namespace susano::scenarios {
namespace {

using testing::add_ball;
using testing::add_frame;
using testing::add_robot;
using testing::command_for;
using testing::global_velocity;
using testing::referee;

constexpr double kEps = 1e-9;

/// Blue's robots at `robots` (id i at robots[i]; id 0 is the keeper), the ball at `ball`, and
/// `command` from the referee. Blue defends -x in Division B.
Observation scene(std::initializer_list<Vec2> robots, const Vec2& ball, Referee_Command command) {
  Observation o;
  o.time = 1.0;
  o.own_color = TeamColor::kBlue;
  SSL_DetectionFrame& f = add_frame(o, 0, o.time);
  add_ball(f, ball);
  std::uint32_t id = 0;
  for (const Vec2& p : robots) add_robot(f, TeamColor::kBlue, id++, p, 0.0);
  o.referee = referee(command, 1);
  return o;
}

double speed(const GlobalVelocity& v) {
  return std::hypot(v.x, v.y);
}

// ---- the registry
// --------------------------------------------------------------------------------

TEST(ControllerRegistry, MakesEveryNamedControllerAndNothingElse) {
  ASSERT_EQ(controller_names().size(), default_controllers().controllers().size());
  EXPECT_NE(std::find(controller_names().begin(), controller_names().end(), "idle"),
            controller_names().end());
  EXPECT_NE(std::find(controller_names().begin(), controller_names().end(), "chaser"),
            controller_names().end());
  for (const std::string_view name : controller_names()) {
    const auto controller = make_controller(name, TeamColor::kYellow);
    ASSERT_NE(controller, nullptr) << name;
    EXPECT_EQ(controller->name(), name);
  }
  EXPECT_EQ(make_controller("susano", TeamColor::kBlue), nullptr);
}

// ---- motion
// ----------------------------------------------------------------------------------------

TEST(ScriptedMotion, MoveToBrakesInTimeAndTurnsTowardsTheHeading) {
  const MotionLimits limits;  // 2.5 m/s, 2.5 m/s^2 braking, 6 rad/s, gain 5
  SeenRobot robot;
  robot.position = {0.0, 0.0};
  robot.orientation = 0.0;
  // Far away: full speed towards the target.
  GlobalVelocity v = move_to(robot, {3.0, 4.0}, 0.0, limits);
  EXPECT_NEAR(v.x, 2.5 * 0.6, kEps);
  EXPECT_NEAR(v.y, 2.5 * 0.8, kEps);
  // 0.2 m away: the speed from which it still stops there, sqrt(2 x 2.5 x 0.2) = 1.
  v = move_to(robot, {0.2, 0.0}, 0.0, limits);
  EXPECT_NEAR(v.x, 1.0, kEps);
  // Arrived: no translation; the heading error turns it, capped at max_angular.
  v = move_to(robot, {0.005, 0.0}, 0.4, limits);
  EXPECT_EQ(v.x, 0.0);
  EXPECT_NEAR(v.angular, 2.0, kEps);  // 5 /s x 0.4 rad
  v = move_to(robot, {0.0, 0.0}, -3.0, limits);
  EXPECT_NEAR(v.angular, -limits.max_angular, kEps);
}

TEST(ScriptedMotion, AwayFromRouteAroundAndOutOfTheDefenseAreas) {
  EXPECT_EQ(away_from({0.0, 0.0}, {2.0, 0.0}, 0.5), Vec2(2.0, 0.0));  // far enough already
  const Vec2 pushed = away_from({0.0, 0.0}, {0.0, 0.2}, 0.5);
  EXPECT_NEAR(pushed.y(), 0.5, kEps);
  // A clear way leads straight to the target; a blocked one round the obstacle.
  EXPECT_EQ(route_around({-2.0, 1.0}, {2.0, 1.0}, {0.0, 0.0}, 0.5), Vec2(2.0, 1.0));
  const Vec2 detour = route_around({-2.0, 0.0}, {2.0, 0.0}, {0.0, 0.0}, 0.5);
  EXPECT_GT((detour - Vec2(0.0, 0.0)).norm(), 0.5);
  EXPECT_NE(detour, Vec2(2.0, 0.0));
  // A target in a defense area steps out of it on the field side (Division B: stretch at 3.5).
  const FieldGeometry field = FieldGeometry::division_b();
  const Vec2 out = outside_defense_areas(field, {4.0, 0.3}, 0.15);
  EXPECT_NEAR(out.x(), 4.5 - 1.0 - 0.15, kEps);
  EXPECT_FALSE(field.in_defense_area(1, out, 0.1));
  EXPECT_EQ(outside_defense_areas(field, {0.0, 0.3}, 0.15), Vec2(0.0, 0.3));
}

// ---- idle
// ------------------------------------------------------------------------------------------

TEST(IdleController, HaltStopsEveryRobot) {
  IdleController idle(TeamColor::kBlue);
  TeamCommand command;
  idle.tick(scene({{-4.0, 0.0}, {-1.0, 1.0}, {1.0, -1.0}}, {0.0, 0.0}, Referee_Command_HALT),
            command);
  ASSERT_EQ(command.robots.size(), 3u);
  for (const RobotCommand& c : command.robots) {
    const GlobalVelocity v = global_velocity(c);
    EXPECT_EQ(speed(v), 0.0);
    EXPECT_EQ(v.angular, 0.0);
  }
  EXPECT_EQ(command.annotations.strategy, "idle");
}

TEST(IdleController, FieldRobotsHeadForTheirFormationSpotsInTheOwnHalf) {
  IdleController idle(TeamColor::kBlue);
  TeamCommand command;
  idle.tick(scene({{-4.3, 0.0}, {0.0, 0.0}}, {2.0, 0.0}, Referee_Command_FORCE_START), command);
  const FieldGeometry field = FieldGeometry::division_b();
  const Vec2 spot = formation_spot(field, -1, 0);  // the first field robot's spot
  EXPECT_LT(spot.x(), 0.0);                        // in our half
  const GlobalVelocity v = global_velocity(*command_for(command, 1));
  EXPECT_NEAR(std::atan2(v.y, v.x), angle_of(spot), 1e-9);
  EXPECT_NEAR(speed(v), MotionLimits{}.max_speed, 1e-9);
}

TEST(IdleController, KeeperFollowsTheBallAlongItsGoalWithinThePosts) {
  IdleController idle(TeamColor::kBlue);
  TeamCommand command;
  // Keeper (id 0) on its spot in front of the goal at -4.5; the ball far up the field.
  idle.tick(scene({{-4.35, 0.0}}, {0.0, 2.0}, Referee_Command_FORCE_START), command);
  const GlobalVelocity v = global_velocity(*command_for(command, 0));
  EXPECT_NEAR(v.x, 0.0, 1e-9);
  EXPECT_GT(v.y, 0.0);  // towards y = 0.5, the post, not 2.0
  TeamCommand at_post;
  IdleController idle2(TeamColor::kBlue);
  idle2.tick(scene({{-4.35, 0.5}}, {0.0, 2.0}, Referee_Command_FORCE_START), at_post);
  EXPECT_NEAR(speed(global_velocity(*command_for(at_post, 0))), 0.0, 1e-9);
}

TEST(IdleController, StopKeepsAwayFromTheBallAndSlow) {
  IdleController idle(TeamColor::kBlue);
  TeamCommand command;
  const FieldGeometry field = FieldGeometry::division_b();
  const Vec2 spot = formation_spot(field, -1, 0);
  // The ball lies on robot 1's formation spot; the robot stands right beside it.
  idle.tick(scene({{-4.35, 0.0}, spot + Vec2(0.1, 0.0)}, spot, Referee_Command_STOP), command);
  const GlobalVelocity v = global_velocity(*command_for(command, 1));
  EXPECT_LE(speed(v), 1.2 + 1e-9);  // below the rules' 1.5 m/s
  EXPECT_GT(v.x, 0.0);              // away from the ball
}

// ---- chaser
// ----------------------------------------------------------------------------------------

TEST(ChaserController, HaltOrNoBallStopsEveryRobot) {
  ChaserController chaser(TeamColor::kBlue);
  TeamCommand command;
  chaser.tick(scene({{-4.0, 0.0}, {-1.0, 0.0}}, {0.0, 0.0}, Referee_Command_HALT), command);
  ASSERT_EQ(command.robots.size(), 2u);
  for (const RobotCommand& c : command.robots) EXPECT_EQ(speed(global_velocity(c)), 0.0);

  ChaserController blind(TeamColor::kBlue);
  Observation o = scene({{-4.0, 0.0}}, {0.0, 0.0}, Referee_Command_FORCE_START);
  o.detections[0].clear_balls();
  TeamCommand no_ball;
  blind.tick(o, no_ball);
  ASSERT_EQ(no_ball.robots.size(), 1u);
  EXPECT_EQ(speed(global_velocity(no_ball.robots[0])), 0.0);
}

TEST(ChaserController, KicksAtTheGoalWhenLinedUpBehindTheBall) {
  ChaserController chaser(TeamColor::kBlue);
  TeamCommand command;
  // Robot 1 faces +x, the ball 0.15 m ahead of it on the line to the opponent goal (4.5, 0).
  chaser.tick(scene({{-4.35, 0.0}, {1.0, 0.0}}, {1.15, 0.0}, Referee_Command_FORCE_START), command);
  const RobotCommand* c = command_for(command, 1);
  ASSERT_NE(c, nullptr);
  EXPECT_DOUBLE_EQ(c->kick_speed, ChaserParams{}.kick_speed);
  EXPECT_GT(global_velocity(*c).x, 0.0);
  EXPECT_EQ(command.annotations.strategy, "chaser");
}

TEST(ChaserController, OnTheWrongSideItGoesRoundTheBallWithoutKicking) {
  ChaserController chaser(TeamColor::kBlue);
  TeamCommand command;
  // Robot 1 between the ball and the opponent goal.
  chaser.tick(scene({{-4.35, 0.0}, {1.3, 0.0}}, {1.15, 0.0}, Referee_Command_FORCE_START), command);
  const RobotCommand* c = command_for(command, 1);
  EXPECT_EQ(c->kick_speed, 0.0);
  EXPECT_GT(std::abs(global_velocity(*c).y), 0.0);  // sideways, round the ball
}

TEST(ChaserController, StopIsSlowAndTheKeeperStaysOnItsLine) {
  ChaserController chaser(TeamColor::kBlue);
  TeamCommand command;
  chaser.tick(scene({{-4.35, 0.0}, {0.3, 0.0}, {-2.0, 2.0}}, {0.0, 0.3}, Referee_Command_STOP),
              command);
  for (std::uint32_t id : {1u, 2u}) {
    EXPECT_LE(speed(global_velocity(*command_for(command, id))), ChaserParams{}.stop_speed + 1e-9)
        << "robot " << id;
  }
  // Robot 1, 0.42 m from the ball, first steps straight away from it.
  const GlobalVelocity away = global_velocity(*command_for(command, 1));
  EXPECT_GT(away.x, 0.0);
  EXPECT_LT(away.y, 0.0);
  // The keeper follows the ball along its line only.
  const GlobalVelocity keeper = global_velocity(*command_for(command, 0));
  EXPECT_NEAR(keeper.x, 0.0, 1e-9);
  EXPECT_GT(keeper.y, 0.0);
}

}  // namespace
}  // namespace susano::scenarios
