// The ball's models in the tracker with hand-computed values: a chip's flight and its next hop,
// the chip fit and the kicked-ground fit on exact data, camera positions from calibrations, the
// projection of an airborne ball, and the ground filter's deceleration.
#include <gtest/gtest.h>

#include <cmath>

#include "ai/tracking/ball_filter.h"
#include "ai/tracking/ball_flight.h"
#include "ai/tracking/camera_model.h"
#include "ai/tracking/chip_fit.h"
#include "common/geometry.h"
#include "synthetic_vision.h"

namespace susano::ai {
namespace {

constexpr double kG = 9.81;         // [m/s^2]
constexpr double kRadius = 0.0215;  // [m]
constexpr double kFrame = 0.015;    // [s]

BallFlight chip_at(const Vec2& start, const Vec2& velocity, double vz, double t0 = 0.0) {
  BallFlight f;
  f.t0 = t0;
  f.position0 = start;
  f.velocity = velocity;
  f.vz = vz;
  f.gravity = kG;
  return f;
}

TEST(BallFlight, TouchdownOfAFortyFiveDegreeChip) {
  // 4 m/s at 45 degrees: v_xy = v_z = 2.828 m/s, flight 2 v_z / g = 0.5767 s, distance 1.631 m.
  const double v = 4.0 / std::sqrt(2.0);
  const BallFlight f = chip_at(Vec2(1.0, 2.0), Vec2(v, 0.0), v);
  EXPECT_NEAR(f.touchdown_time(), 2.0 * v / kG, 1e-12);
  EXPECT_NEAR(f.touchdown_point().x(), 1.0 + 16.0 / kG, 1e-12);  // v^2 sin(90) / g
  EXPECT_NEAR(f.height_at(v / kG), v * v / (2.0 * kG), 1e-12);   // apex 0.408 m
  EXPECT_NEAR(f.impact_speed(), v, 1e-12);
}

TEST(BallFlight, TouchdownFromAboveTheGround) {
  // Dropped from 0.2 m: z = 0.2 - g t^2 / 2 reaches 0 at sqrt(0.4 / g).
  BallFlight f = chip_at(Vec2::Zero(), Vec2(1.0, 0.0), 0.0);
  f.z0 = 0.2;
  EXPECT_NEAR(f.touchdown_time(), std::sqrt(0.4 / kG), 1e-12);
  EXPECT_NEAR(f.impact_speed(), std::sqrt(2.0 * kG * 0.2), 1e-12);
}

TEST(BallFlight, NextHopByTheChipModel) {
  ChipFixedLossParams chip;  // 0.6 / 0.6 / 0.7
  const BallFlight f = chip_at(Vec2::Zero(), Vec2(2.0, 0.0), 3.0);
  const std::optional<BallFlight> next = f.next_hop(chip, 0.01);
  ASSERT_TRUE(next.has_value());
  EXPECT_NEAR(next->t0, 6.0 / kG, 1e-12);
  EXPECT_NEAR(next->position0.x(), 12.0 / kG, 1e-12);
  EXPECT_NEAR(next->velocity.x(), 1.2, 1e-12);
  EXPECT_NEAR(next->vz, 2.1, 1e-12);
  EXPECT_EQ(next->touchdowns, 1);
  // A hop lower than min_hop_height: the ball rolls with 0.6 of its horizontal speed.
  const BallFlight low = chip_at(Vec2::Zero(), Vec2(2.0, 0.0), 0.5);  // next apex 0.0062 m
  EXPECT_FALSE(low.next_hop(chip, 0.01).has_value());
  EXPECT_NEAR(low.rolling_velocity(chip).x(), 1.2, 1e-12);
}

TEST(CameraModel, PositionFromDerivedFieldsOrFromRotationAndTranslation) {
  const test::SyntheticCamera camera{3, Eigen::Vector3d(1.5, -2.0, 4.2)};
  const SSL_GeometryData geometry =
      test::synthetic_geometry(FieldGeometry::division_b(), BallModelParams{}, {&camera, 1});
  SSL_GeometryCameraCalibration calibration = geometry.calib(0);
  ASSERT_TRUE(camera_position(calibration).has_value());
  EXPECT_TRUE(camera_position(calibration)->isApprox(camera.position, 1e-6));
  // Without the derived fields: -R^T t.
  calibration.clear_derived_camera_world_tx();
  calibration.clear_derived_camera_world_ty();
  calibration.clear_derived_camera_world_tz();
  ASSERT_TRUE(camera_position(calibration).has_value());
  EXPECT_TRUE(camera_position(calibration)->isApprox(camera.position, 1e-6));
  // No rotation at all: unusable.
  calibration.set_q0(0.0f);
  EXPECT_FALSE(camera_position(calibration).has_value());
}

TEST(CameraModel, ProjectsAnAirborneBallAwayFromTheCamera) {
  // Camera 4 m up at the origin; a ball 0.5 m above (1, 0): h = 4 - r, seen at h / (h - 0.5).
  const TrackingCamera camera{0, Eigen::Vector3d(0.0, 0.0, 4.0)};
  const double h = 4.0 - kRadius;
  EXPECT_NEAR(camera.project(Vec2(1.0, 0.0), 0.5, kRadius).x(), h / (h - 0.5), 1e-12);
  EXPECT_EQ(camera.project(Vec2(1.0, 0.0), 0.0, kRadius), Vec2(1.0, 0.0));
  // Right below the camera the height changes nothing.
  EXPECT_EQ(camera.project(Vec2::Zero(), 1.0, kRadius), Vec2::Zero());
}

TEST(ChipFitter, RecoversAChipFromExactProjections) {
  const Eigen::Vector3d camera(-1.0, 0.5, 4.0);
  const TrackingCamera tracking{0, camera};
  const BallFlight truth = chip_at(Vec2(0.3, -0.2), Vec2(2.0, 1.0), 2.5, 10.0);
  BallFlight prior = chip_at(Vec2(0.3, -0.2), Vec2::Zero(), 0.0, 10.0);
  ChipFitter fit;
  fit.reset(prior, FlightPriorStd{}, 0.0015);
  for (int i = 1; i <= 20; ++i) {
    const double t = 10.0 + i * kFrame;
    fit.add(tracking, kRadius, t,
            test::seen_from(camera, truth.position_at(t), truth.height_at(t), kRadius));
  }
  const std::optional<ChipFitResult> result = fit.solve();
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->count, 20);
  // The prior pulls a little; exact data of 0.3 s dominate it.
  EXPECT_NEAR(result->flight.vz, 2.5, 0.01);
  EXPECT_NEAR(result->flight.velocity.x(), 2.0, 0.01);
  EXPECT_NEAR(result->flight.velocity.y(), 1.0, 0.01);
  EXPECT_NEAR(result->flight.z0, 0.0, 0.005);
  EXPECT_LT(result->rms, 1e-4);
  EXPECT_NEAR((result->flight.touchdown_point() - truth.touchdown_point()).norm(), 0.0, 0.01);
}

TEST(ChipFitter, AGroundBallIsNoChip) {
  // A ball rolling straight away from the camera: no parabola under gravity reproduces its
  // image, so the chip fit is left with a residual far above the noise, while the ground fit
  // from the kick point explains it exactly.
  const Eigen::Vector3d camera(-1.0, 0.5, 4.0);
  const TrackingCamera tracking{0, camera};
  ChipFitter chip;
  chip.reset(chip_at(Vec2::Zero(), Vec2::Zero(), 0.0), FlightPriorStd{}, 0.0015);
  KickedGroundFitter ground;
  ground.reset(0.0, Vec2::Zero(), 0.005, 0.0015);
  for (int i = 1; i <= 20; ++i) {
    const double t = i * kFrame;
    chip.add(tracking, kRadius, t, Vec2(3.0 * t, 0.0));
    ground.add(t, Vec2(3.0 * t, 0.0));
  }
  const std::optional<ChipFitResult> c = chip.solve();
  const std::optional<KickedGroundFitResult> g = ground.solve(3.0);
  ASSERT_TRUE(c.has_value());
  ASSERT_TRUE(g.has_value());
  EXPECT_GT(c->rms, 0.003);
  EXPECT_LT(g->rss, 1e-12);
  EXPECT_NEAR(g->deceleration, 0.0, 1e-9);
}

TEST(KickedGroundFitter, FindsTheDecelerationOfASlidingBall) {
  // From (1, 1) at 3 m/s along (0.6, 0.8), slowing at 2 m/s^2.
  const Vec2 start(1.0, 1.0), direction(0.6, 0.8);
  KickedGroundFitter fit;
  fit.reset(0.0, start, 0.01, 0.0015);
  for (int i = 1; i <= 20; ++i) {
    const double t = i * kFrame;
    fit.add(t, start + direction * (3.0 * t - 1.0 * t * t));
  }
  const std::optional<KickedGroundFitResult> result = fit.solve(3.0);
  ASSERT_TRUE(result.has_value());
  EXPECT_NEAR(result->deceleration, 2.0, 1e-6);
  EXPECT_TRUE(result->velocity.isApprox(3.0 * direction, 1e-6));
  EXPECT_LT(result->rss, 1e-12);
  // A deceleration beyond the bound is held at it and leaves a residual.
  const std::optional<KickedGroundFitResult> bounded = fit.solve(1.0);
  ASSERT_TRUE(bounded.has_value());
  EXPECT_NEAR(bounded->deceleration, 1.0, 1e-12);
  EXPECT_GT(bounded->rss, 1e-6);
}

TEST(KickedGroundFitter, CannotSpeedUp) {
  // A ball that seems to speed up (a chip's image) is fitted with no deceleration at all.
  KickedGroundFitter fit;
  fit.reset(0.0, Vec2::Zero(), 0.01, 0.0015);
  for (int i = 1; i <= 20; ++i) {
    const double t = i * kFrame;
    fit.add(t, Vec2(2.0 * t + 2.0 * t * t, 0.0));
  }
  const std::optional<KickedGroundFitResult> result = fit.solve(3.0);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->deceleration, 0.0);
  EXPECT_GT(result->rss, 1e-6);
}

TEST(BallFilter, RollsToAStopWithTheModelsDeceleration) {
  const BallModel model;  // erforce_field: rolling 0.33 m/s^2
  BallFilterParams params;
  BallFilter filter;
  filter.reset(params, 0.0, Vec2::Zero(), Vec2(1.0, 0.0), 0.01, false);
  // Rolling from 1 m/s: after 1 s at 0.33 m/s^2, 0.67 m/s and 0.835 m covered.
  const BallGroundEstimate later = filter.estimate_at(model, 1.0);
  EXPECT_NEAR(later.velocity.x(), 1.0 - 0.33, 1e-12);
  EXPECT_NEAR(later.position.x(), 1.0 - 0.165, 1e-12);
  // It stops rather than reverses: at rest after 1 / 0.33 s, 1 / (2 0.33) m away.
  const BallGroundEstimate stopped = filter.estimate_at(model, 10.0);
  EXPECT_EQ(stopped.velocity, Vec2::Zero());
  EXPECT_NEAR(stopped.position.x(), 1.0 / (2.0 * 0.33), 1e-12);
}

TEST(BallFilter, SlidesThenRollsAfterAKick) {
  const BallModel model;  // slide 2.79, k 0.7
  BallFilterParams params;
  BallFilter filter;
  filter.reset(params, 0.0, Vec2::Zero(), Vec2(4.0, 0.0), 0.01, true);
  // Sliding until 2.8 m/s: (4 - 2.8) / 2.79 = 0.430 s, then rolling at 0.33.
  const double slide = 1.2 / 2.79;
  const BallGroundEstimate e = filter.estimate_at(model, slide + 1.0);
  EXPECT_FALSE(e.sliding);
  EXPECT_NEAR(e.velocity.x(), 2.8 - 0.33, 1e-9);
  EXPECT_NEAR(e.position.x(), (16.0 - 2.8 * 2.8) / (2.0 * 2.79) + 2.8 - 0.165, 1e-9);
}

}  // namespace
}  // namespace susano::ai
