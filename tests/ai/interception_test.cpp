// Interception: the earliest point of the ball's path a robot reaches first, checked against a
// hand-solved example, the stop-point fallback, the path cut and the hysteresis.
#include <gtest/gtest.h>

#include <cmath>

#include "ai/bang_bang.h"
#include "ai/interception.h"
#include "allocation_counter.h"

namespace susano::ai {
namespace {

const BallModel& model() {
  static const BallModel m(ball_presets::erforce_field());  // A_s = 0.33
  return m;
}

/// A ball at the origin rolling at 2 m/s along +x: x(t) = 2 t - 0.165 t^2.
BallTrajectory rolling_ball() {
  return BallTrajectory(model(), Vec2::Zero(), Vec2(2.0, 0.0), {BallPhase::kRolling, 2.0});
}

RobotLimits limits_333() {
  RobotLimits l;
  l.acc_speedup_absolute_max = 3.0;
  l.acc_brake_absolute_max = 3.0;
  l.vel_absolute_max = 3.0;
  return l;
}

/// Ball time to x on the rolling ball's path: the earlier root of 2 t - 0.165 t^2 = x.
double ball_time(double x) {
  return (2.0 - std::sqrt(4.0 - 0.66 * x)) / 0.33;
}
/// The standing robot at (2, 0.5) to (x, 0), rest to rest, 3 m/s^2 (distance < 3 m: a triangle).
double robot_time(double x) {
  return 2.0 * std::sqrt(std::hypot(x - 2.0, 0.5) / 3.0);
}

TEST(Interception, HandSolvedEarliestReach) {
  // The earliest x with ball_time(x) - robot_time(x) >= 0 solves
  //   (2 - sqrt(4 - 0.66 x)) / 0.33 = 2 sqrt(sqrt((x - 2)^2 + 0.25) / 3),
  // which bisection of these two closed forms (not the code under test) puts at x = 1.66161:
  // both times 0.89722 s. At x = 1.5 the robot is late (0.9710 > 0.8032 s), at x = 2 early
  // (0.8165 < 1.0998 s).
  EXPECT_LT(ball_time(1.5), robot_time(1.5));
  EXPECT_GT(ball_time(2.0), robot_time(2.0));
  EXPECT_NEAR(ball_time(1.661607), robot_time(1.661607), 1e-6);

  InterceptionParams params;
  params.min_slack = 0.0;
  params.refine_tolerance = 0.001;
  const Interception i =
      find_interception(rolling_ball(), Vec2(2.0, 0.5), Vec2::Zero(), limits_333(), params);
  EXPECT_EQ(i.kind, InterceptionKind::kBeforeBall);
  EXPECT_NEAR(i.point.x(), 1.661607, 0.001);
  EXPECT_NEAR(i.point.y(), 0.0, 1e-12);
  EXPECT_GE(i.point.x(), 1.661607 - 1e-6);  // never a late point
  EXPECT_GE(i.slack, 0.0);
  EXPECT_NEAR(i.ball_time, ball_time(i.point.x()), 1e-9);
  EXPECT_NEAR(i.robot_time, robot_time(i.point.x()), 1e-6);
  EXPECT_NEAR(i.ball_time, 0.897215, 0.002);
}

TEST(Interception, MarginMovesThePointDownTheLine) {
  // With 0.1 s of slack required: ball_time(x) - robot_time(x) = 0.1 at x = 1.76502.
  EXPECT_NEAR(ball_time(1.765016) - robot_time(1.765016), 0.1, 1e-6);
  InterceptionParams params;
  params.min_slack = 0.1;
  params.refine_tolerance = 0.001;
  const Interception i =
      find_interception(rolling_ball(), Vec2(2.0, 0.5), Vec2::Zero(), limits_333(), params);
  EXPECT_EQ(i.kind, InterceptionKind::kBeforeBall);
  EXPECT_NEAR(i.point.x(), 1.765016, 0.001);
  EXPECT_GE(i.slack, 0.1);
}

TEST(Interception, RobotAtTheBallCatchesItOnceItHasSlowed) {
  // A standing robot where the ball starts: late while the ball outruns it, early once it has
  // slowed: at x = 3.5 the ball needs 2.1212 s, the robot 2.1667 s; at x = 4 2.527 against
  // 2.333 s (a trapezoid: 1 s up, 1 s down, 1 m at 3 m/s).
  const Interception i =
      find_interception(rolling_ball(), Vec2(0.0, 0.0), Vec2::Zero(), limits_333());
  EXPECT_EQ(i.kind, InterceptionKind::kBeforeBall);
  EXPECT_GE(i.slack, InterceptionParams{}.min_slack);
  EXPECT_GT(i.distance, 3.5);
  EXPECT_LT(i.distance, 4.0);
}

TEST(Interception, TooFarGetsTheStopPoint) {
  // A slow robot (1 m/s^2, 0.5 m/s) 3 m beside the start: the ball needs at most 6.03 s for its
  // whole path, the robot at least 3 / 0.5 = 6 s to reach any point of it, and more than the
  // ball everywhere (at x = 6: 13.4 s against 5.45 s).
  RobotLimits slow;
  slow.acc_speedup_absolute_max = 1.0;
  slow.acc_brake_absolute_max = 1.0;
  slow.vel_absolute_max = 0.5;
  const BallTrajectory ball = rolling_ball();
  const Interception i = find_interception(ball, Vec2(0.0, 3.0), Vec2::Zero(), slow);
  EXPECT_EQ(i.kind, InterceptionKind::kStopPoint);
  EXPECT_NEAR(i.point.x(), ball.stop_distance(), 1e-12);
  EXPECT_NEAR(i.point.x(), (4.0 - 0.0001) / 0.66, 1e-9);
  EXPECT_NEAR(i.ball_time, ball.stop_time(), 1e-12);
  EXPECT_LT(i.slack, 0.0);
  EXPECT_EQ(to_string(i.kind), "stop_point");
}

TEST(Interception, CutPathEndsAtItsEnd) {
  // Only the first 1.5 m count (say the ball leaves the field there): the robot at (2, 0.5) is
  // late on all of them, so the point at 1.5 m.
  const Interception i = find_interception(rolling_ball(), Vec2(2.0, 0.5), Vec2::Zero(),
                                           limits_333(), InterceptionParams{}, 1.5);
  EXPECT_EQ(i.kind, InterceptionKind::kPathEnd);
  EXPECT_NEAR(i.point.x(), 1.5, 1e-12);
}

TEST(Interception, BallAtRestIsItsOwnStopPoint) {
  const BallTrajectory ball(model(), Vec2(1.0, 1.0), Vec2::Zero(), {});
  const Interception i = find_interception(ball, Vec2(0.0, 0.0), Vec2::Zero(), limits_333());
  EXPECT_EQ(i.kind, InterceptionKind::kStopPoint);
  EXPECT_EQ(i.point, Vec2(1.0, 1.0));
  EXPECT_NEAR(i.robot_time, bang_bang_time(std::sqrt(2.0), 0.0, limits_333()), 1e-6);
}

TEST(Interception, CoarseSamplingStillRefines) {
  // TIGERs' 0.3 m and a cap of 5 samples: the crossing is still refined to the tolerance.
  InterceptionParams params;
  params.min_slack = 0.0;
  params.sample_step = 0.3;
  params.max_samples = 5;
  params.refine_tolerance = 0.001;
  const Interception i =
      find_interception(rolling_ball(), Vec2(2.0, 0.5), Vec2::Zero(), limits_333(), params);
  EXPECT_NEAR(i.point.x(), 1.661607, 0.001);
}

TEST(InterceptionHysteresis, KeepsATargetThatIsStillGood) {
  const RobotLimits limits = limits_333();
  InterceptionTarget target;
  const Interception first = target.update(rolling_ball(), Vec2(2.0, 0.5), Vec2::Zero(), limits);
  ASSERT_EQ(first.kind, InterceptionKind::kBeforeBall);

  // One tick later the ball has moved on as predicted and the robot has started moving: the
  // new search finds a slightly different point, the target stays.
  const BallTrajectory later_ball = [] {
    const PredictedBall p = rolling_ball().at(0.015);
    return BallTrajectory(model(), p.position, p.velocity, {BallPhase::kRolling, 0.0});
  }();
  const Vec2 robot(1.99, 0.47);
  const Vec2 velocity(-0.3, -0.5);
  const Interception candidate = find_interception(later_ball, robot, velocity, limits);
  const Interception kept = target.update(later_ball, robot, velocity, limits);
  EXPECT_NEAR(kept.point.x(), first.point.x(), 1e-9);
  EXPECT_NEAR(kept.point.y(), 0.0, 1e-12);
  EXPECT_GT(std::abs(candidate.point.x() - first.point.x()), 0.0);
}

TEST(InterceptionHysteresis, ReplacesWhenClearlyBetterOrInvalid) {
  const RobotLimits limits = limits_333();
  const InterceptionHysteresisParams hysteresis;
  const double min_slack = InterceptionParams{}.min_slack;
  const BallTrajectory ball = rolling_ball();
  const Vec2 previous(1.8, 0.0);

  // The robot is now near the path early on: from (1, 0.1) it is 0.12 s early at (3, 0), so the
  // previous target is still good, but it can take the ball about 0.5 s from now instead of
  // 1.75 s: the earlier point wins.
  const Vec2 near_path(1.0, 0.1);
  const Vec2 far_previous(3.0, 0.0);
  const Interception better = find_interception(ball, near_path, Vec2::Zero(), limits);
  ASSERT_EQ(interception_at(ball, 3.0, near_path, Vec2::Zero(), limits, min_slack).kind,
            InterceptionKind::kBeforeBall);
  ASSERT_LT(better.ball_time, ball.time_to_distance(3.0).value() - hysteresis.min_time_gain);
  const Interception chosen = keep_or_replace(better, far_previous, ball, near_path, Vec2::Zero(),
                                              limits, min_slack, hysteresis);
  EXPECT_NEAR(chosen.point.x(), better.point.x(), 1e-12);

  // A small gain does not replace a good target.
  const Vec2 robot(2.0, 0.5);
  Interception slightly_better = find_interception(ball, robot, Vec2::Zero(), limits);
  const Interception kept =
      keep_or_replace(slightly_better, Vec2(slightly_better.point.x() + 0.05, 0.0), ball, robot,
                      Vec2::Zero(), limits, min_slack, hysteresis);
  EXPECT_NEAR(kept.point.x(), slightly_better.point.x() + 0.05, 1e-12);

  // The ball turned: the previous point is off its path.
  const BallTrajectory turned(model(), Vec2::Zero(), Vec2(0.0, 2.0), {BallPhase::kRolling, 0});
  const Interception fresh = find_interception(turned, robot, Vec2::Zero(), limits);
  const Interception replaced =
      keep_or_replace(fresh, previous, turned, robot, Vec2::Zero(), limits, min_slack, hysteresis);
  EXPECT_EQ(replaced.point, fresh.point);

  // The ball is past the previous point.
  const BallTrajectory passed(model(), Vec2(2.0, 0.0), Vec2(2.0, 0.0), {BallPhase::kRolling, 0});
  const Interception ahead = find_interception(passed, robot, Vec2::Zero(), limits);
  EXPECT_EQ(
      keep_or_replace(ahead, previous, passed, robot, Vec2::Zero(), limits, min_slack, hysteresis)
          .point,
      ahead.point);

  // The robot can no longer make it in time (it is far away now).
  const Vec2 far_robot(-3.0, 2.0);
  const Interception other = find_interception(ball, far_robot, Vec2::Zero(), limits);
  const Interception late = keep_or_replace(other, Vec2(0.5, 0.0), ball, far_robot, Vec2::Zero(),
                                            limits, min_slack, hysteresis);
  EXPECT_EQ(late.point, other.point);

  // No previous target: the candidate.
  EXPECT_EQ(keep_or_replace(better, std::nullopt, ball, near_path, Vec2::Zero(), limits, min_slack,
                            hysteresis)
                .point,
            better.point);
}

TEST(Interception, SearchDoesNotAllocate) {
  const BallTrajectory ball = rolling_ball();
  InterceptionTarget target;
  target.update(ball, Vec2(2.0, 0.5), Vec2::Zero(), limits_333());
  const test::AllocationCounter counter;
  double sum = 0.0;
  for (int i = 0; i < 50; ++i) {
    sum += target.update(ball, Vec2(2.0, 0.5 + 0.01 * i), Vec2::Zero(), limits_333()).point.x();
  }
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_GT(sum, 0.0);
}

}  // namespace
}  // namespace susano::ai
