// The robot model, the planning limits and the motion controller against hand-computed values:
// the first command from rest, the command on the braking curve, the state estimate between
// ticks and over a latency, the speed cap, holding on an arrived target, the rotation.
#include <gtest/gtest.h>

#include <cmath>

#include "ai/navigation/motion_control.h"
#include "ai/navigation/robot_model.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-9;

TrackedRobot robot_at(const Vec2& p, const Vec2& v = Vec2::Zero(), double heading = 0.0) {
  TrackedRobot r;
  r.id = 1;
  r.ours = true;
  r.position = p;
  r.velocity = v;
  r.orientation = heading;
  return r;
}

TEST(RobotModel, FollowsTheCommandWithinItsLimits) {
  const RobotLimits l;  // 3 up, 6 down, 3 m/s; 50 rad/s^2, 10 rad/s
  // From rest: 3 m/s^2 for 5 ms.
  EXPECT_TRUE(follow_velocity(Vec2::Zero(), Vec2(1.0, 0.0), l, 0.005).isApprox(Vec2(0.015, 0.0)));
  // Braking along the motion: 6 m/s^2 for 10 ms.
  EXPECT_TRUE(follow_velocity(Vec2(2.0, 0.0), Vec2::Zero(), l, 0.01).isApprox(Vec2(1.94, 0.0)));
  // Across the motion: the speed-up limit.
  EXPECT_TRUE(follow_velocity(Vec2(2.0, 0.0), Vec2(2.0, 1.0), l, 0.01).isApprox(Vec2(2.0, 0.03)));
  // Reachable within the step: exactly the command; above the speed cap: the cap.
  EXPECT_TRUE(follow_velocity(Vec2(1.0, 0.0), Vec2(1.01, 0.0), l, 0.01).isApprox(Vec2(1.01, 0.0)));
  EXPECT_TRUE(follow_velocity(Vec2::Zero(), Vec2(10.0, 0.0), l, 2.0).isApprox(Vec2(3.0, 0.0)));
  // Rotation: speeding up and braking at 50 rad/s^2, capped at 10 rad/s.
  EXPECT_NEAR(follow_angular_velocity(0.0, 5.0, l, 0.01), 0.5, kEps);
  EXPECT_NEAR(follow_angular_velocity(5.0, 0.0, l, 0.01), 4.5, kEps);
  EXPECT_NEAR(follow_angular_velocity(9.9, 20.0, l, 0.01), 10.0, kEps);
}

TEST(PlanningLimits, SharesOfTheRobotsLimitsAndTheSpeedCap) {
  const RobotLimits robot;
  const MotionControlParams p;
  const BangBangLimits l = planning_limits(robot, p, std::numeric_limits<double>::infinity());
  EXPECT_NEAR(l.acc_speedup, 2.7, kEps);
  EXPECT_NEAR(l.acc_brake, 4.8, kEps);
  EXPECT_NEAR(l.max_speed, 3.0, kEps);
  // STOP: 1.5 m/s with a 0.2 m/s margin.
  EXPECT_NEAR(planning_limits(robot, p, 1.5).max_speed, 1.3, kEps);
  EXPECT_NEAR(planning_limits(robot, p, 0.1).max_speed, 0.0, kEps);
  EXPECT_NEAR(emergency_brake(robot, p), 5.7, kEps);
  const BangBangLimits a = planning_angular_limits(robot, p);
  EXPECT_NEAR(a.acc_speedup, 40.0, kEps);
  EXPECT_NEAR(a.max_speed, 10.0, kEps);
}

/// Plans straight to `target` from `start` and follows it, as navigation does.
MotionCommand follow_to(MotionController& c, const MotionState& start, const Vec2& target,
                        double heading = 0.0, double max_speed = 3.0) {
  const RobotLimits robot;
  const MotionControlParams& p = c.params();
  const BangBangLimits l = planning_limits(robot, p, max_speed);
  const Path path = Path::direct(
      Trajectory2D::plan(start.position, start.velocity, target, l, emergency_brake(robot, p)));
  return c.follow(start, path, heading, planning_angular_limits(robot, p),
                  emergency_angular_brake(robot, p), l.max_speed, true);
}

TEST(MotionController, FirstCommandFromRestIsTheVelocityOneTickAhead) {
  MotionController c;
  const RobotLimits robot;
  const MotionState s = c.start_state(robot_at(Vec2::Zero()), 0.0, robot);
  EXPECT_EQ(s.position, Vec2::Zero());
  EXPECT_EQ(s.time, 0.0);
  // 2.7 m/s^2 for one 15 ms tick.
  const MotionCommand cmd = follow_to(c, s, Vec2(1.0, 0.0));
  EXPECT_NEAR(cmd.velocity.x(), 2.7 * 0.015, kEps);
  EXPECT_NEAR(cmd.velocity.y(), 0.0, kEps);
  EXPECT_NEAR(cmd.angular, 0.0, kEps);
}

TEST(MotionController, OnTheBrakingCurveItBrakesAtThePlannedRate) {
  MotionController c;
  const RobotLimits robot;
  // 2 m/s with 4 / (2 * 4.8) m to go: one tick of braking at 4.8 m/s^2.
  const MotionState s = c.start_state(robot_at(Vec2::Zero(), Vec2(2.0, 0.0)), 0.0, robot);
  const MotionCommand cmd = follow_to(c, s, Vec2(4.0 / 9.6, 0.0));
  EXPECT_NEAR(cmd.velocity.x(), 2.0 - 4.8 * 0.015, 1e-6);
}

TEST(MotionController, TheEstimateFollowsItsOwnCommandsAndLeansOnTheTracker) {
  MotionController c;
  const RobotLimits robot;
  follow_to(c, c.start_state(robot_at(Vec2::Zero()), 0.0, robot), Vec2(1.0, 0.0));
  // The model after 15 ms of following 0.0405 m/s from rest in 5 ms steps at 3 m/s^2: 0.015,
  // 0.03, 0.0405 m/s; positions by the trapezoid rule: 0.000326 m.
  const double model_v = 0.0405;
  const double model_x = 0.5 * 0.005 * (0.015 + (0.015 + 0.03) + (0.03 + 0.0405));
  // The tracker says 0.1 m/s faster (within the band) and 0.026 mm behind.
  const MotionState s =
      c.start_state(robot_at(Vec2(0.0003, 0.0), Vec2(model_v + 0.1, 0.0)), 0.015, robot);
  EXPECT_NEAR(s.velocity.x(), model_v + 0.01 * 0.1, 1e-9);
  EXPECT_NEAR(s.position.x(), model_x + 0.1 * (0.0003 - model_x), 1e-9);
  EXPECT_EQ(s.time, 0.015);
}

TEST(MotionController, ATrackerFarFromTheModelIsTakenAsItIs) {
  MotionController c;
  const RobotLimits robot;
  follow_to(c, c.start_state(robot_at(Vec2::Zero()), 0.0, robot), Vec2(1.0, 0.0));
  // Pushed: 1 m/s off (beyond the 0.6 m/s band) and 0.2 m away (beyond 0.05 m).
  const MotionState s = c.start_state(robot_at(Vec2(0.2, 0.0), Vec2(-1.0, 0.0)), 0.015, robot);
  EXPECT_EQ(s.velocity, Vec2(-1.0, 0.0));
  EXPECT_EQ(s.position, Vec2(0.2, 0.0));
  // Without a recent command (longer than the onboard timeout) as well.
  MotionController d;
  follow_to(d, d.start_state(robot_at(Vec2::Zero()), 0.0, robot), Vec2(1.0, 0.0));
  const MotionState late = d.start_state(robot_at(Vec2::Zero(), Vec2(0.05, 0.0)), 0.5, robot);
  EXPECT_EQ(late.velocity, Vec2(0.05, 0.0));
}

TEST(MotionController, LatencyMovesTheStartOnByTheCommandsUnderWay) {
  MotionControlParams p;
  p.command_latency = 0.03;
  MotionController c(p);
  const RobotLimits robot;
  // At rest at 0: no command acts yet; the start is the same place, 30 ms later.
  const MotionState s0 = c.start_state(robot_at(Vec2::Zero()), 0.0, robot);
  EXPECT_NEAR(s0.time, 0.03, kEps);
  EXPECT_EQ(s0.velocity, Vec2::Zero());
  const MotionCommand c0 = follow_to(c, s0, Vec2(1.0, 0.0));
  EXPECT_NEAR(c0.velocity.x(), 0.0405, kEps);
  // 15 ms later the first command has not arrived (it acts from 30 ms on); the start at 45 ms
  // has followed it for 15 ms: 0.0405 m/s.
  const MotionState s1 = c.start_state(robot_at(Vec2::Zero()), 0.015, robot);
  EXPECT_NEAR(s1.time, 0.045, kEps);
  EXPECT_NEAR(s1.velocity.x(), 0.0405, 1e-9);
  EXPECT_GT(s1.position.x(), 0.0);
}

TEST(MotionController, StaysBelowTheSpeedCap) {
  // A robot model follows the commands for 3 s towards a target 6 m away under a 1.5 m/s cap.
  MotionController c;
  const RobotLimits robot;
  TrackedRobot r = robot_at(Vec2::Zero());
  double top_command = 0.0, top_speed = 0.0;
  for (int tick = 0; tick < 200; ++tick) {
    const MotionState s = c.start_state(r, tick * 0.015, robot);
    const MotionCommand cmd = follow_to(c, s, Vec2(6.0, 0.0), 0.0, 1.5);
    top_command = std::max(top_command, cmd.velocity.norm());
    for (int k = 0; k < 3; ++k) {
      const Vec2 v = follow_velocity(r.velocity, cmd.velocity, robot, 0.005);
      r.position += 0.5 * (r.velocity + v) * 0.005;
      r.velocity = v;
      top_speed = std::max(top_speed, v.norm());
    }
  }
  EXPECT_NEAR(top_command, 1.3, 1e-9);
  EXPECT_LE(top_speed, 1.3 + 1e-9);
}

TEST(MotionController, HoldsOnAnArrivedTargetUntilClearlyAway) {
  MotionController c;
  const RobotLimits robot;
  const Vec2 target(1.0, 0.0);
  // 2 mm short and at rest: it holds (no command), and keeps holding when pushed 1.5 cm away.
  MotionState s = c.start_state(robot_at(Vec2(0.998, 0.0)), 0.0, robot);
  EXPECT_EQ(follow_to(c, s, target).velocity, Vec2::Zero());
  EXPECT_TRUE(c.holding());
  s = c.start_state(robot_at(Vec2(0.985, 0.0)), 0.5, robot);
  EXPECT_EQ(follow_to(c, s, target).velocity, Vec2::Zero());
  // 2.5 cm away it moves back.
  s = c.start_state(robot_at(Vec2(0.975, 0.0)), 1.0, robot);
  EXPECT_GT(follow_to(c, s, target).velocity.x(), 0.0);
  EXPECT_FALSE(c.holding());
  // 2 mm short but still moving by the tracker: no hold yet.
  MotionController d;
  s = d.start_state(robot_at(Vec2(0.998, 0.0), Vec2(0.2, 0.0)), 0.0, robot);
  follow_to(d, s, target);
  EXPECT_FALSE(d.holding());
}

TEST(MotionController, TurnsByABangBangRotation) {
  MotionController c;
  const RobotLimits robot;
  // 1 rad to turn from rest: 40 rad/s^2 for one tick.
  const MotionState s = c.start_state(robot_at(Vec2::Zero(), Vec2::Zero(), 0.0), 0.0, robot);
  EXPECT_NEAR(follow_to(c, s, Vec2::Zero(), 1.0).angular, 0.6, kEps);
  // The short way round: from 3 rad to -3 rad is +0.283 rad.
  MotionController d;
  const MotionState t = d.start_state(robot_at(Vec2::Zero(), Vec2::Zero(), 3.0), 0.0, robot);
  EXPECT_GT(follow_to(d, t, Vec2::Zero(), -3.0).angular, 0.0);
  // Within 0.01 rad and still: no turning.
  MotionController e;
  const MotionState u = e.start_state(robot_at(Vec2::Zero(), Vec2::Zero(), 0.995), 0.0, robot);
  EXPECT_EQ(follow_to(e, u, Vec2::Zero(), 1.0).angular, 0.0);
}

TEST(MotionController, BadTrackerValuesDoNotPropagate) {
  MotionController c;
  const RobotLimits robot;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const MotionState s = c.start_state(robot_at(Vec2(nan, 0.0), Vec2(0.0, nan), nan), 0.0, robot);
  EXPECT_TRUE(s.position.allFinite());
  EXPECT_TRUE(s.velocity.allFinite());
  EXPECT_TRUE(std::isfinite(s.orientation));
  const MotionCommand cmd = follow_to(c, s, Vec2(1.0, 0.0), nan);
  EXPECT_TRUE(cmd.velocity.allFinite());
  EXPECT_TRUE(std::isfinite(cmd.angular));
}

TEST(MotionCommand, GlobalAndLocalVelocities) {
  MotionCommand c;
  c.velocity = Vec2(1.0, 0.5);
  c.angular = 2.0;
  // Team frame turned by half a turn: the field velocity is negated, the rotation kept.
  const GlobalVelocity g = to_global_velocity(c, TeamFrame(true));
  EXPECT_NEAR(g.x, -1.0, kEps);
  EXPECT_NEAR(g.y, -0.5, kEps);
  EXPECT_NEAR(g.angular, 2.0, kEps);
  // Facing +y: forward is y, left is -x.
  const LocalVelocity l = to_local_velocity(c, kPi / 2.0);
  EXPECT_NEAR(l.forward, 0.5, kEps);
  EXPECT_NEAR(l.left, -1.0, kEps);
  const RobotCommand rc = to_robot_command(7, c, TeamFrame(false));
  EXPECT_EQ(rc.id, 7u);
  ASSERT_TRUE(std::holds_alternative<GlobalVelocity>(rc.move));
  EXPECT_NEAR(std::get<GlobalVelocity>(rc.move).x, 1.0, kEps);
}

}  // namespace
}  // namespace susano::ai
