// Elliptic clamp (as the onboard controller limits itself) and the windowed line fit.
#include "ai/tracking/acceleration_estimator.h"

#include <algorithm>
#include <cmath>

namespace susano::ai {

namespace {
/// Below this speed [m/s] a robot has no direction of motion to brake along.
constexpr double kStandstillSpeed = 1e-3;
/// An acceleration this much (relatively) within the smaller limit is within the ellipse
/// whatever the rounding of the exact test (which is a few 1e-16).
constexpr double kSurelyWithin = 1.0 - 1e-9;
}  // namespace

Eigen::Vector2d clamp_acceleration(const Eigen::Vector2d& velocity,
                                   const Eigen::Vector2d& acceleration, const RobotLimits& limits) {
  // Within the smaller limit in every direction: inside the ellipse, returned as it is, without
  // the chain of square roots and divisions below (a tracker calls this for every 5 ms step of
  // its predictions).
  const double brake = limits.acc_brake_absolute_max;
  const double speedup = limits.acc_speedup_absolute_max;
  if (brake > 0.0 && speedup > 0.0) {  // (not NaN)
    const double within = std::min(brake, speedup) * kSurelyWithin;
    if (acceleration.squaredNorm() <= within * within) return acceleration;
  }
  const double speed = velocity.norm();
  if (speed < kStandstillSpeed) {
    const double norm = acceleration.norm();
    const double limit = limits.acc_speedup_absolute_max;
    return norm > limit ? Eigen::Vector2d(acceleration * (limit / norm)) : acceleration;
  }
  const Eigen::Vector2d along_dir = velocity / speed;
  const double along = acceleration.dot(along_dir);
  const Eigen::Vector2d across = acceleration - along * along_dir;
  const double along_limit =
      along < 0.0 ? limits.acc_brake_absolute_max : limits.acc_speedup_absolute_max;
  const double across_limit = limits.acc_speedup_absolute_max;
  // sqrt of the sum of squares, not std::hypot: the terms are far from overflow, and hypot
  // costs several times as much.
  const double along_ratio = along / along_limit;
  const double across_ratio = across.norm() / across_limit;
  const double ratio = std::sqrt(along_ratio * along_ratio + across_ratio * across_ratio);
  return ratio <= 1.0 ? acceleration : Eigen::Vector2d(acceleration / ratio);
}

void AccelerationEstimator::add(double t, const Eigen::Vector2d& velocity) {
  memo_.reset();
  if (size_ > 0 && t <= newest(0).t) {
    samples_[(head_ + kCapacity - 1) % kCapacity] = {newest(0).t, velocity};
    return;
  }
  samples_[head_] = {t, velocity};
  head_ = (head_ + 1) % kCapacity;
  if (size_ < kCapacity) ++size_;
}

std::optional<Eigen::Vector2d> AccelerationEstimator::estimate(double window) const {
  if (!memo_ || memo_->window != window) memo_ = Memo{window, fit(window)};
  return memo_->estimate;
}

std::optional<Eigen::Vector2d> AccelerationEstimator::fit(double window) const {
  if (size_ < 2) return std::nullopt;
  const double t_end = newest(0).t;
  std::size_t count = 0;
  bool spans = false;
  while (count < size_) {
    ++count;
    if (newest(count - 1).t <= t_end - window) {
      spans = true;
      break;
    }
  }
  if (!spans && size_ < kCapacity) return std::nullopt;
  // Least squares v = v0 + a (t - t_end) with times relative to the newest sample.
  double sum_t = 0.0, sum_tt = 0.0;
  Eigen::Vector2d sum_v = Eigen::Vector2d::Zero(), sum_tv = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < count; ++i) {
    const Sample& s = newest(i);
    const double t = s.t - t_end;
    sum_t += t;
    sum_tt += t * t;
    sum_v += s.velocity;
    sum_tv += t * s.velocity;
  }
  const double n = static_cast<double>(count);
  const double denominator = n * sum_tt - sum_t * sum_t;
  if (!(denominator > 0.0)) return std::nullopt;
  return Eigen::Vector2d((n * sum_tv - sum_t * sum_v) / denominator);
}

}  // namespace susano::ai
