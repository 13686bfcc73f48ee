// Rolling-ball prediction: the trajectory against BallModel's closed forms, the phase guess from
// recent speeds, and the predictor's model handling.
#include <gtest/gtest.h>

#include <cmath>

#include "ai/ball_prediction.h"
#include "allocation_counter.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-9;

const BallModel& model() {
  static const BallModel m(ball_presets::erforce_field());  // A_f 2.79, A_s 0.33, k 0.70
  return m;
}

TEST(BallTrajectory, RollingBallAgreesWithTheModel) {
  const Vec2 start(1.0, 2.0);
  const BallTrajectory ball(model(), start, Vec2(0.0, -2.0), {BallPhase::kRolling, 2.0});
  EXPECT_EQ(ball.phase(), BallPhase::kRolling);
  EXPECT_EQ(ball.direction(), Vec2(0.0, -1.0));
  for (double t : {0.0, 0.25, 1.0, 3.0, 5.9, 10.0}) {
    const StraightBallState s = model().state_at(2.0, t, BallPhase::kRolling);
    const PredictedBall p = ball.at(t);
    EXPECT_NEAR(p.position.x(), 1.0, kEps) << t;
    EXPECT_NEAR(p.position.y(), 2.0 - s.distance, kEps) << t;
    EXPECT_NEAR(p.velocity.y(), -s.speed, kEps) << t;
    EXPECT_EQ(p.phase, s.phase) << t;
    EXPECT_NEAR(ball.distance_at(t), s.distance, kEps) << t;
  }
  // By hand: 2 t - 0.165 t^2 at t = 1 is 1.835 m, the speed 2 - 0.33 = 1.67 m/s.
  EXPECT_NEAR(ball.at(1.0).position.y(), 2.0 - 1.835, kEps);
  EXPECT_NEAR(ball.at(1.0).velocity.norm(), 1.67, kEps);
  EXPECT_NEAR(ball.stop_distance(), model().stop_distance(2.0, BallPhase::kRolling), kEps);
  EXPECT_NEAR(ball.stop_distance(), (4.0 - 0.0001) / 0.66, kEps);
  EXPECT_NEAR(ball.stop_time(), (2.0 - 0.01) / 0.33, kEps);
  EXPECT_NEAR(ball.stop_point().y(), 2.0 - ball.stop_distance(), kEps);
  const std::optional<double> t1 = ball.time_to_distance(1.835);
  ASSERT_TRUE(t1);
  EXPECT_NEAR(*t1, 1.0, 1e-9);
  EXPECT_FALSE(ball.time_to_distance(ball.stop_distance() + 0.01));
}

TEST(BallTrajectory, SlidingBallContinuesItsSlide) {
  // Kicked at 5 m/s, now at 4 m/s: (5 - 4) / 2.79 s into the slide.
  const double t0 = 1.0 / 2.79;
  const double d0 = model().state_at(5.0, t0).distance;
  const BallTrajectory ball(model(), Vec2::Zero(), Vec2(4.0, 0.0), {BallPhase::kSliding, 5.0});
  EXPECT_EQ(ball.phase(), BallPhase::kSliding);
  for (double t : {0.0, 0.1, 0.5, 2.0, 12.0, 20.0}) {
    const StraightBallState s = model().state_at(5.0, t0 + t);
    const PredictedBall p = ball.at(t);
    EXPECT_NEAR(p.position.x(), s.distance - d0, 1e-9) << t;
    EXPECT_NEAR(p.velocity.x(), s.speed, 1e-9) << t;
    EXPECT_EQ(p.phase, s.phase) << t;
  }
  // It slides until 3.5 m/s: (4 - 3.5) / 2.79 s from now.
  EXPECT_EQ(ball.at(0.5 / 2.79 - 1e-6).phase, BallPhase::kSliding);
  EXPECT_EQ(ball.at(0.5 / 2.79 + 1e-6).phase, BallPhase::kRolling);
  EXPECT_NEAR(ball.stop_distance(), model().stop_distance(5.0) - d0, 1e-9);
  EXPECT_NEAR(ball.stop_time(), model().stop_time(5.0) - t0, 1e-9);
  const double d = 3.0;
  const std::optional<double> t = ball.time_to_distance(d);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, *model().time_to_distance(5.0, d0 + d) - t0, 1e-9);
  EXPECT_NEAR(ball.distance_at(*t), d, 1e-9);
}

TEST(BallTrajectory, PhaseHintCorrections) {
  // A slide whose speed is already below k v0 has ended: rolling from the present speed.
  const BallTrajectory ended(model(), Vec2::Zero(), Vec2(3.0, 0.0), {BallPhase::kSliding, 5.0});
  EXPECT_EQ(ended.phase(), BallPhase::kRolling);
  EXPECT_NEAR(ended.stop_distance(), model().stop_distance(3.0, BallPhase::kRolling), kEps);
  // A slide start below the present speed is raised to it: a fresh slide.
  const BallTrajectory fresh(model(), Vec2::Zero(), Vec2(3.0, 0.0), {BallPhase::kSliding, 1.0});
  EXPECT_EQ(fresh.phase(), BallPhase::kSliding);
  EXPECT_NEAR(fresh.stop_distance(), model().stop_distance(3.0), kEps);
  // Flying counts as sliding (the straight model has no flight).
  const BallTrajectory chip(model(), Vec2::Zero(), Vec2(3.0, 0.0), {BallPhase::kFlying, 3.0});
  EXPECT_NEAR(chip.stop_distance(), model().stop_distance(3.0), kEps);
  // At or below the stop speed, or told it is stopped: at rest.
  const BallTrajectory slow(model(), Vec2(1.0, 1.0), Vec2(0.005, 0.0), {BallPhase::kRolling, 0});
  EXPECT_EQ(slow.phase(), BallPhase::kStopped);
  EXPECT_EQ(slow.stop_point(), Vec2(1.0, 1.0));
  EXPECT_EQ(slow.stop_time(), 0.0);
  EXPECT_EQ(slow.at(2.0).position, Vec2(1.0, 1.0));
  EXPECT_EQ(slow.at(2.0).velocity, Vec2::Zero());
  const BallTrajectory told(model(), Vec2::Zero(), Vec2(2.0, 0.0), {BallPhase::kStopped, 0.0});
  EXPECT_EQ(told.stop_distance(), 0.0);
  // Non-finite velocities are a ball at rest.
  const BallTrajectory nan(model(), Vec2::Zero(), Vec2(std::nan(""), 1.0), {});
  EXPECT_EQ(nan.phase(), BallPhase::kStopped);
}

TEST(BallTrajectory, TimeToAPointOnThePath) {
  const BallTrajectory ball(model(), Vec2(0.0, 0.0), Vec2(2.0, 0.0), {BallPhase::kRolling, 2.0});
  // (1.835, 0.4) projects to 1.835 m along the path: reached after 1 s.
  const std::optional<double> t = ball.time_to_point(Vec2(1.835, 0.4));
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 1.0, 1e-9);
  EXPECT_NEAR(ball.path_offset(Vec2(1.835, 0.4)), 0.4, kEps);
  EXPECT_NEAR(ball.distance_along(Vec2(-1.0, 3.0)), -1.0, kEps);
  EXPECT_FALSE(ball.time_to_point(Vec2(-0.5, 0.0)));   // behind the ball
  EXPECT_FALSE(ball.time_to_point(Vec2(7.0, 0.0)));    // beyond the stop point (6.06 m)
  EXPECT_EQ(ball.time_to_point(Vec2(0.0, 1.0)), 0.0);  // beside the ball: now
  EXPECT_EQ(ball.point_at_distance(100.0), ball.stop_point());
  EXPECT_EQ(ball.point_at_distance(-1.0), Vec2(0.0, 0.0));
}

// ---- the phase estimator ---------------------------------------------------------------------

TrackedBall ball_moving(Vec2 velocity, double z = 0.0) {
  TrackedBall b;
  b.velocity = velocity;
  b.visible = true;
  b.z = z;
  return b;
}

constexpr double kTick = 0.015;  // [s] about one AI tick

TEST(BallPhaseEstimator, KickSlidesThenRolls) {
  BallPhaseEstimator e;
  double t = 0.0;
  EXPECT_EQ(e.update(ball_moving(Vec2::Zero()), t, model()).phase, BallPhase::kStopped);
  // Kicked to 5 m/s.
  BallPhaseEstimate s = e.update(ball_moving(Vec2(5.0, 0.0)), t += kTick, model());
  EXPECT_EQ(s.phase, BallPhase::kSliding);
  EXPECT_EQ(s.phase_start_speed, 5.0);
  // Slowing down at A_f: still sliding at 4.5 m/s, with the slide's start 5 m/s.
  s = e.update(ball_moving(Vec2(4.5, 0.0)), t += kTick, model());
  EXPECT_EQ(s.phase, BallPhase::kSliding);
  EXPECT_EQ(s.phase_start_speed, 5.0);
  // Below k v0 = 3.5: rolling from the present speed.
  s = e.update(ball_moving(Vec2(3.4, 0.0)), t += kTick, model());
  EXPECT_EQ(s.phase, BallPhase::kRolling);
  EXPECT_EQ(s.phase_start_speed, 3.4);
  // Speed noise does not bring the slide back.
  s = e.update(ball_moving(Vec2(3.43, 0.0)), t += kTick, model());
  EXPECT_EQ(s.phase, BallPhase::kRolling);
  // At rest.
  s = e.update(ball_moving(Vec2(0.005, 0.0)), t += kTick, model());
  EXPECT_EQ(s.phase, BallPhase::kStopped);
}

TEST(BallPhaseEstimator, KickRampRaisesThePeak) {
  // The tracker's velocity ramps over a few ticks after a kick: the peak follows.
  BallPhaseEstimator e;
  double t = 0.0;
  e.update(ball_moving(Vec2::Zero()), t, model());
  e.update(ball_moving(Vec2(2.0, 0.0)), t += kTick, model());
  e.update(ball_moving(Vec2(4.0, 0.0)), t += kTick, model());
  const BallPhaseEstimate s = e.update(ball_moving(Vec2(5.0, 0.0)), t += kTick, model());
  EXPECT_EQ(s.phase, BallPhase::kSliding);
  EXPECT_EQ(s.phase_start_speed, 5.0);
}

TEST(BallPhaseEstimator, ImpactAndSecondKickStartANewSlide) {
  BallPhaseEstimator e;
  double t = 0.0;
  e.update(ball_moving(Vec2::Zero()), t, model());
  e.update(ball_moving(Vec2(5.0, 0.0)), t += kTick, model());
  EXPECT_EQ(e.update(ball_moving(Vec2(3.0, 0.0)), t += kTick, model()).phase, BallPhase::kRolling);
  // Bounced off a wall: turned by 90 degrees at 2.8 m/s, sliding again from 2.8.
  BallPhaseEstimate s = e.update(ball_moving(Vec2(0.0, 2.8)), t += kTick, model());
  EXPECT_EQ(s.phase, BallPhase::kSliding);
  EXPECT_NEAR(s.phase_start_speed, 2.8, kEps);
  // Rolling again later, then kicked from 1 m/s to 1.5 m/s in one tick (33 m/s^2): a new slide
  // although 1.5 is below the earlier peak.
  EXPECT_EQ(e.update(ball_moving(Vec2(0.0, 1.0)), t += kTick, model()).phase, BallPhase::kRolling);
  s = e.update(ball_moving(Vec2(0.0, 1.5)), t += kTick, model());
  EXPECT_EQ(s.phase, BallPhase::kSliding);
  EXPECT_NEAR(s.phase_start_speed, 1.5, kEps);
}

TEST(BallPhaseEstimator, UnknownHistoryAndChips) {
  BallPhaseEstimator e;
  double t = 0.0;
  // First seen moving: rolling by default.
  BallPhaseEstimate s = e.update(ball_moving(Vec2(2.0, 0.0)), t, model());
  EXPECT_EQ(s.phase, BallPhase::kRolling);
  EXPECT_EQ(s.phase_start_speed, 2.0);
  // A rolling-only run stays rolling while it slows down, noise included.
  EXPECT_EQ(e.update(ball_moving(Vec2(1.99, 0.0)), t += kTick, model()).phase, BallPhase::kRolling);
  EXPECT_EQ(e.update(ball_moving(Vec2(2.02, 0.0)), t += kTick, model()).phase, BallPhase::kRolling);
  // In the air, then landing: rolling from the landing speed.
  EXPECT_EQ(e.update(ball_moving(Vec2(3.0, 0.0), 0.3), t += kTick, model()).phase,
            BallPhase::kFlying);
  s = e.update(ball_moving(Vec2(2.0, 0.0), 0.0), t += kTick, model());
  EXPECT_EQ(s.phase, BallPhase::kRolling);
  EXPECT_EQ(s.phase_start_speed, 2.0);

  BallPhaseEstimatorParams sliding_first;
  sliding_first.unknown_history_phase = BallPhase::kSliding;
  BallPhaseEstimator f(sliding_first);
  EXPECT_EQ(f.update(ball_moving(Vec2(2.0, 0.0)), 0.0, model()).phase, BallPhase::kSliding);
  // Invisible: the estimate stays.
  TrackedBall hidden = ball_moving(Vec2::Zero());
  hidden.visible = false;
  EXPECT_EQ(f.update(hidden, kTick, model()).phase, BallPhase::kSliding);
  f.reset();
  EXPECT_EQ(f.estimate().phase, BallPhase::kStopped);
}

// ---- the predictor ---------------------------------------------------------------------------

TEST(BallPredictor, FollowsTheWorldsModelAndBall) {
  WorldState w;
  w.ball.visible = true;
  w.ball.position = Vec2(1.0, 0.0);
  w.ball.velocity = Vec2(0.0, 0.0);
  w.ball_model = ball_presets::tigers();
  BallPredictor predictor;
  predictor.update(w);
  EXPECT_EQ(predictor.model().params(), ball_presets::tigers());
  w.time = 0.015;
  w.ball.velocity = Vec2(0.0, 4.0);
  predictor.update(w);
  const BallTrajectory ball = predictor.trajectory();
  EXPECT_EQ(ball.phase(), BallPhase::kSliding);
  EXPECT_NEAR(ball.stop_distance(), BallModel(ball_presets::tigers()).stop_distance(4.0), kEps);
  EXPECT_EQ(ball.position(), Vec2(1.0, 0.0));

  // An unusable model is ignored; the previous one stays.
  w.ball_model.straight.acc_roll = -1.0;
  predictor.update(w);
  EXPECT_EQ(predictor.model().params(), ball_presets::tigers());
}

TEST(BallPredictor, UpdateAndTrajectoryDoNotAllocate) {
  WorldState w;
  w.ball.visible = true;
  w.ball.velocity = Vec2(3.0, 1.0);
  BallPredictor predictor;
  predictor.update(w);
  w.ball_model.straight.acc_roll = -1.0;  // rejected once, then remembered
  predictor.update(w);
  const test::AllocationCounter counter;
  double sum = 0.0;
  for (int i = 0; i < 100; ++i) {
    w.time += 0.015;
    w.ball.position.x() += 0.04;
    predictor.update(w);
    const BallTrajectory ball = predictor.trajectory();
    sum += ball.at(0.5).position.x() + ball.time_to_distance(1.0).value_or(0.0);
  }
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_GT(sum, 0.0);
}

}  // namespace
}  // namespace susano::ai
