// A robot's acceleration as TDP eq. (13) needs it: the least-squares slope of the filtered
// velocity over a window of at least 0.1 s, clamped to what the robot's onboard controller can
// do. A shorter window (a raw second difference) turns millimetres of noise into m/s^2.
#pragma once

#include <array>
#include <cstddef>
#include <optional>

#include <Eigen/Core>

#include "common/robot_specs.h"

namespace susano::ai {

/// `acceleration` [m/s^2] of a robot moving at `velocity` [m/s] scaled onto the ellipse of
/// accelerations its onboard controller allows: along the motion up to the speed-up limit, against
/// it up to the brake limit, across it up to the speed-up limit (a robot at rest: the speed-up
/// limit in every direction). Inside the ellipse it is returned unchanged.
Eigen::Vector2d clamp_acceleration(const Eigen::Vector2d& velocity,
                                   const Eigen::Vector2d& acceleration, const RobotLimits& limits);

/// Keeps the last samples of a velocity and fits a line through those of the last window.
/// Fixed capacity, no allocation.
class AccelerationEstimator {
 public:
  /// Samples kept; at 66.7 Hz one a tick this is about a second. A faster stream keeps less
  /// history, and a window longer than the history uses what there is.
  static constexpr std::size_t kCapacity = 64;

  /// Forgets every sample.
  void reset() {
    size_ = 0;
    memo_.reset();
  }
  /// One velocity [m/s] at `t` [s]; a sample not later than the newest replaces it.
  void add(double t, const Eigen::Vector2d& velocity);
  /// The slope [m/s^2] of a least-squares line through the newest sample and the older ones
  /// back to the first at least `window` [s] older than it (so the fit spans at least the
  /// window); nullopt until the samples span the window (or the history is full). The last
  /// answer is kept until the samples change: the tracker asks twice a tick.
  std::optional<Eigen::Vector2d> estimate(double window) const;
  std::size_t size() const { return size_; }

 private:
  struct Sample {
    double t = 0.0;                                      // [s]
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // [m/s]
  };
  /// The i-th newest sample (0: the newest).
  const Sample& newest(std::size_t i) const {
    return samples_[(head_ + kCapacity - 1 - i) % kCapacity];
  }

  std::array<Sample, kCapacity> samples_{};
  std::size_t head_ = 0;  // where the next sample goes
  std::size_t size_ = 0;
  /// The last estimate and its window, while no sample has come or gone since.
  struct Memo {
    double window = 0.0;
    std::optional<Eigen::Vector2d> estimate;
  };
  mutable std::optional<Memo> memo_;

  std::optional<Eigen::Vector2d> fit(double window) const;
};

}  // namespace susano::ai
