// A robot's filter and what feeds TDP eq. (13): the interacting-multiple-model Kalman filter on
// noisy detections, the windowed acceleration, the clamp to the robot limits, the onboard
// controller model and the command history.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <utility>

#include "ai/tracking/acceleration_estimator.h"
#include "ai/tracking/command_history.h"
#include "ai/tracking/onboard_model.h"
#include "ai/tracking/robot_filter.h"
#include "common/geometry.h"

namespace susano::ai {
namespace {

constexpr double kFrame = 0.015;   // [s] 66.7 Hz
constexpr double kNoise = 0.0013;  // [m] `realistic`

/// Feeds `filter` a robot moving as `position(t)` for `frames` frames from `start` [s] with
/// Gaussian noise; returns the RMS velocity error over the second half.
template <typename Motion, typename Velocity>
double run(RobotFilter& filter, const RobotFilterParams& params, int frames, Motion position,
           Velocity velocity, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, kNoise);
  double sum = 0.0;
  int count = 0;
  for (int i = 0; i < frames; ++i) {
    const double t = i * kFrame;
    const Vec2 seen = position(t) + Vec2(noise(random), noise(random));
    if (i == 0) {
      filter.reset(params, t, seen, 0.0);
    } else {
      filter.update(params, t, seen, 0.0);
    }
    if (i >= frames / 2) {
      sum += (filter.estimate_at(t).velocity - velocity(t)).squaredNorm();
      ++count;
    }
  }
  return std::sqrt(sum / count);
}

TEST(RobotFilter, SmoothsNoiseAtConstantVelocity) {
  RobotFilter filter;
  const RobotFilterParams params;
  const Vec2 v(1.5, -0.4);
  const double error = run(
      filter, params, 400, [&](double t) { return Vec2(v * t); }, [&](double) { return v; }, 1);
  // A two-frame difference of 1.3 mm noise has sqrt(2) 1.3 / 0.015 = 0.12 m/s of noise per
  // axis; the steady model averages over many frames.
  EXPECT_LT(error, 0.03);
  EXPECT_LT(filter.manoeuvre_probability(), 0.2);
  const RobotEstimate e = filter.estimate_at(399 * kFrame);
  EXPECT_NEAR(e.position.x(), v.x() * 399 * kFrame, 3.0 * kNoise);
  EXPECT_LT(e.acceleration.norm(), 0.5);
}

/// A robot whose acceleration switches every 0.2 s between +3 and -3 m/s^2 along x (a
/// triangle of velocities between 0 and 0.6 m/s), as an onboard controller steps it.
double step_acceleration(double t) {
  constexpr double kPeriod = 0.2;  // [s]
  return static_cast<int>(t / kPeriod) % 2 == 0 ? 3.0 : -3.0;
}

/// Feeds a filter that motion (exact kinematics at 1 ms) with noise; `known`: pass the true
/// acceleration as our robots' commands would. Returns the RMS velocity error after 0.4 s and
/// the worst one 0.09 s or more after each switch.
std::pair<double, double> follow_steps(bool known) {
  const RobotFilterParams params;
  RobotFilter filter;
  std::mt19937_64 random(3);
  std::normal_distribution<double> noise(0.0, kNoise);
  constexpr double kFine = 0.001;  // [s]
  double p = 0.0, v = 0.0, t = 0.0;
  double sum = 0.0, worst = 0.0;
  int count = 0;
  for (int i = 0; i < 120; ++i) {
    const double frame_time = i * kFrame;
    while (t < frame_time - 1e-12) {
      const double a = step_acceleration(t);
      p += v * kFine + 0.5 * a * kFine * kFine;
      v += a * kFine;
      t += kFine;
    }
    const Vec2 seen(p + noise(random), noise(random));
    if (i == 0) {
      filter.reset(params, frame_time, seen, 0.0);
      continue;
    }
    // The acceleration of the interval that ends here (constant within it unless it switched).
    const std::optional<Vec2> a =
        known ? std::optional(Vec2(step_acceleration(frame_time - kFine), 0.0)) : std::nullopt;
    filter.update(params, frame_time, seen, 0.0, a);
    if (frame_time < 0.4) continue;
    const double error = std::abs(filter.estimate_at(frame_time).velocity.x() - v);
    sum += error * error;
    ++count;
    if (std::fmod(frame_time, 0.2) >= 0.09) worst = std::max(worst, error);
  }
  return {std::sqrt(sum / count), worst};
}

TEST(RobotFilter, FollowsStepsInAcceleration) {
  const auto [rms, worst] = follow_steps(false);
  EXPECT_LT(rms, 0.1);
  EXPECT_LT(worst, 0.15) << "90 ms after a step the manoeuvring model has caught up";
}

TEST(RobotFilter, KnownAccelerationRemovesTheLag) {
  // Our robots: the commanded acceleration tells the filter of each step as it happens.
  const auto [rms_known, worst_known] = follow_steps(true);
  const auto [rms, worst] = follow_steps(false);
  EXPECT_LT(rms_known, 0.5 * rms);
  EXPECT_LT(worst_known, 0.05);
}

TEST(RobotFilter, WrapsTheHeadingThroughPlusMinusPi) {
  RobotFilter filter;
  const RobotFilterParams params;
  // Turning at 2 rad/s through the +-pi seam.
  for (int i = 0; i < 100; ++i) {
    const double t = i * kFrame;
    const double heading = normalize_angle(kPi - 1.0 + 2.0 * t);
    if (i == 0) {
      filter.reset(params, t, Vec2::Zero(), heading);
    } else {
      filter.update(params, t, Vec2::Zero(), heading);
    }
  }
  const RobotEstimate e = filter.estimate_at(99 * kFrame);
  EXPECT_NEAR(angle_difference(e.orientation, normalize_angle(kPi - 1.0 + 2.0 * 99 * kFrame)), 0.0,
              0.01);
  EXPECT_NEAR(e.angular_velocity, 2.0, 0.1);
}

TEST(AccelerationEstimator, SlopeOfALinearVelocity) {
  AccelerationEstimator estimator;
  for (int i = 0; i < 20; ++i) {
    const double t = i * kFrame;
    estimator.add(t, Vec2(2.0 * t + 1.0, -0.5 * t));
  }
  const std::optional<Vec2> a = estimator.estimate(0.1);
  ASSERT_TRUE(a.has_value());
  EXPECT_NEAR(a->x(), 2.0, 1e-9);
  EXPECT_NEAR(a->y(), -0.5, 1e-9);
}

TEST(AccelerationEstimator, NothingUntilTheWindowIsSpanned) {
  AccelerationEstimator estimator;
  // 0.09 s of samples do not span a 0.1 s window; the next one does.
  for (int i = 0; i <= 6; ++i) estimator.add(i * kFrame, Vec2(i, 0.0));
  EXPECT_FALSE(estimator.estimate(0.1).has_value());
  estimator.add(7 * kFrame, Vec2(7.0, 0.0));
  EXPECT_TRUE(estimator.estimate(0.1).has_value());
}

TEST(AccelerationEstimator, UsesOnlyTheWindow) {
  // A velocity step long ago does not count: only the last 0.1 s (and one sample before).
  AccelerationEstimator estimator;
  for (int i = 0; i < 40; ++i) estimator.add(i * kFrame, Vec2(i < 10 ? 0.0 : 1.0, 0.0));
  EXPECT_NEAR(estimator.estimate(0.1)->x(), 0.0, 1e-12);
  // A sample at the same time replaces the newest.
  estimator.add(39 * kFrame, Vec2(1.0, 0.0));
  EXPECT_EQ(estimator.size(), 40u);
}

TEST(AccelerationEstimator, WindowOfAtLeastATenthCutsTheJitter) {
  // White velocity noise of 0.02 m/s (a filtered velocity): a two-sample difference gives
  // 0.02 sqrt(2) / 0.015 = 1.9 m/s^2 of noise; the 0.1 s line fit gives far less.
  std::mt19937_64 random(7);
  std::normal_distribution<double> noise(0.0, 0.02);
  AccelerationEstimator estimator;
  double sum = 0.0;
  int count = 0;
  for (int i = 0; i < 2000; ++i) {
    estimator.add(i * kFrame, Vec2(noise(random), 0.0));
    if (const std::optional<Vec2> a = estimator.estimate(0.1)) {
      sum += a->squaredNorm();
      ++count;
    }
  }
  EXPECT_LT(std::sqrt(sum / count), 0.6);
}

TEST(ClampAcceleration, InsideTheLimitsUnchanged) {
  const RobotLimits limits;  // speed-up 3, brake 6 m/s^2
  const Vec2 a(1.0, 1.0);
  EXPECT_EQ(clamp_acceleration(Vec2(1.0, 0.0), a, limits), a);
  // Braking at 5 m/s^2 is within the brake limit.
  EXPECT_EQ(clamp_acceleration(Vec2(1.0, 0.0), Vec2(-5.0, 0.0), limits), Vec2(-5.0, 0.0));
  // Just within the smaller limit in any direction, moving or not: exactly as given.
  for (int k = 0; k < 16; ++k) {
    const double angle = k * kTwoPi / 16.0;
    const Vec2 inside = 2.999 * Vec2(std::cos(angle), std::sin(angle));
    EXPECT_EQ(clamp_acceleration(Vec2(1.0, 0.5), inside, limits), inside) << k;
    EXPECT_EQ(clamp_acceleration(Vec2::Zero(), inside, limits), inside) << k;
  }
}

TEST(ClampAcceleration, OntoTheEllipse) {
  const RobotLimits limits;
  // Speeding up at 4 m/s^2 along the motion: 3 at most.
  EXPECT_TRUE(clamp_acceleration(Vec2(1.0, 0.0), Vec2(4.0, 0.0), limits).isApprox(Vec2(3.0, 0.0)));
  // Braking at 12: 6 at most.
  EXPECT_TRUE(
      clamp_acceleration(Vec2(1.0, 0.0), Vec2(-12.0, 0.0), limits).isApprox(Vec2(-6.0, 0.0)));
  // Across the motion, the speed-up limit; a robot at rest, the speed-up limit all round.
  EXPECT_TRUE(clamp_acceleration(Vec2(1.0, 0.0), Vec2(0.0, 6.0), limits).isApprox(Vec2(0.0, 3.0)));
  EXPECT_TRUE(clamp_acceleration(Vec2::Zero(), Vec2(-6.0, 0.0), limits).isApprox(Vec2(-3.0, 0.0)));
  // Braking 6 and across 3 at once: ratio hypot(6 / 6, 3 / 3) = sqrt(2).
  const Vec2 both = clamp_acceleration(Vec2(1.0, 0.0), Vec2(-6.0, 3.0), limits);
  EXPECT_TRUE(both.isApprox(Vec2(-6.0, 3.0) / std::sqrt(2.0)));
}

TEST(OnboardModel, ReachesASmallVelocityChangeInOneStep) {
  const RobotLimits limits;
  const double dt = 0.005;
  // 0.01 m/s more in 5 ms is 2 m/s^2: within the limits, so all of it.
  const Vec2 a = onboard_acceleration(Vec2(1.0, 0.0), Vec2(1.01, 0.0), limits, dt);
  EXPECT_TRUE(a.isApprox(Vec2(2.0, 0.0)));
  // A target beyond the top speed is clamped to it first: 3 m/s.
  const Vec2 far = onboard_acceleration(Vec2(2.999, 0.0), Vec2(10.0, 0.0), limits, dt);
  EXPECT_NEAR(far.x(), 0.001 / dt, 1e-9);
  // Slowing a rotation uses the brake limit, starting one the speed-up limit (both 50).
  EXPECT_NEAR(onboard_angular_acceleration(5.0, 0.0, limits, dt), -50.0, 1e-12);
  EXPECT_NEAR(onboard_angular_acceleration(0.0, 0.1, limits, dt), 20.0, 1e-12);
}

TEST(CommandHistory, TheCommandInForceAtATime) {
  CommandHistory history;
  TeamCommand command;
  RobotCommand r;
  r.id = 3;
  r.move = GlobalVelocity{1.0, 0.0, 0.5};
  command.robots.push_back(r);
  history.record(command, 1.0);
  command.robots[0].move = LocalVelocity{2.0, 0.0, 0.0};
  history.record(command, 1.015);

  EXPECT_FALSE(history.active(3, 0.99, 0.1).has_value()) << "nothing sent before 1.0 s";
  const std::optional<VelocityCommand> first = history.active(3, 1.01, 0.1);
  ASSERT_TRUE(first.has_value());
  EXPECT_FALSE(first->local);
  EXPECT_EQ(first->velocity, Vec2(1.0, 0.0));
  EXPECT_EQ(first->angular, 0.5);
  const std::optional<VelocityCommand> second = history.active(3, 1.05, 0.1);
  ASSERT_TRUE(second.has_value());
  EXPECT_TRUE(second->local);
  EXPECT_FALSE(history.active(3, 1.2, 0.1).has_value()) << "too old: the robot stops by itself";
  EXPECT_FALSE(history.active(4, 1.05, 0.1).has_value()) << "never commanded";
}

TEST(CommandHistory, IgnoresWheelCommandsAndBadValues) {
  CommandHistory history;
  TeamCommand command;
  RobotCommand wheels;
  wheels.id = 1;
  wheels.move = WheelVelocity{1.0, 1.0, 1.0, 1.0};
  RobotCommand nan;
  nan.id = 2;
  nan.move = GlobalVelocity{std::nan(""), 0.0, 0.0};
  RobotCommand unknown;
  unknown.id = 99;
  unknown.move = GlobalVelocity{1.0, 0.0, 0.0};
  command.robots = {wheels, nan, unknown};
  history.record(command, 1.0);
  EXPECT_FALSE(history.active(1, 1.0, 0.1).has_value());
  EXPECT_FALSE(history.active(2, 1.0, 0.1).has_value());
  EXPECT_FALSE(history.active(99, 1.0, 0.1).has_value());
}

}  // namespace
}  // namespace susano::ai
