// Least-squares fits over a ball track's detections that tell a chip from a ground ball. The
// chip fit is linear (TIGERs and ER-Force fit the same way): a camera at c, h above the plane of
// a ground ball's centre, reports a ball whose lowest point is z high at p where
// d (h - z) = (p - c) h with d = seen - c, which is linear in the hop's unknowns (start
// point, horizontal velocity, start height and upward speed) once gravity is known. The ground
// fit is a straight path from the kick point: a ball on the carpet only slows down along it.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "ai/tracking/ball_flight.h"
#include "ai/tracking/camera_model.h"

namespace susano::ai {

/// How sure the chip fit's prior is about each unknown [m, m/s]: standard deviations.
struct FlightPriorStd {
  double position = 1.0;  // [m] of the ground point at the reference time
  double velocity = 8.0;  // [m/s] of the horizontal velocity
  double height = 0.06;   // [m] of the height at the reference time
  double vz = 8.0;        // [m/s] of the upward speed
};

/// The chip fit's answer.
struct ChipFitResult {
  BallFlight flight;    // the fitted hop
  double rms = 0.0;     // [m] root mean square residual of the detections (ground plane)
  double vz_std = 0.0;  // [m/s] standard error of the fitted upward speed
  int count = 0;        // detections used
};

/// Accumulates the normal equations of the chip fit, detection by detection: constant memory,
/// no allocation.
class ChipFitter {
 public:
  /// Starts a fit of one hop around `prior` (its t0 is the fit's reference time, its gravity
  /// the fit's) with the uncertainties `std`; `noise` [m] is the detection noise, which weighs
  /// the data against the prior.
  void reset(const BallFlight& prior, const FlightPriorStd& std, double noise);
  /// One detection at `t` [s]: `seen` [m] as reported by `camera` (balls of `ball_radius` [m]).
  void add(const TrackingCamera& camera, double ball_radius, double t, const Eigen::Vector2d& seen);
  /// The fit, or nullopt before any detection or when the equations are singular.
  std::optional<ChipFitResult> solve() const;
  int count() const { return count_; }
  /// [s] times of the first and the last detection.
  double first_time() const { return first_time_; }
  double last_time() const { return last_time_; }

 private:
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  BallFlight prior_;
  Matrix6 prior_information_ = Matrix6::Zero();  // diag of noise^2 / std^2
  Matrix6 ata_ = Matrix6::Zero();                // data only
  Vector6 atb_ = Vector6::Zero();
  double btb_ = 0.0;
  double noise_ = 0.0;
  int count_ = 0;
  double first_time_ = 0.0;
  double last_time_ = 0.0;
};

/// The answer of a ground fit from a kick point: a straight path with a constant deceleration.
struct KickedGroundFitResult {
  Eigen::Vector2d position0 = Eigen::Vector2d::Zero();  // [m] at the kick time
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();   // [m/s] at the kick time
  double deceleration = 0.0;                            // [m/s^2] along the path
  double rss = 0.0;                                     // [m^2] sum of squared residuals
  int count = 0;
};

/// A ball kicked along the carpet from a known point at a known time: p(t) = p0 + v tau -
/// A tau^2 / 2 v / |v| with tau = t - t0, p0 near the kick point, and a deceleration A between
/// 0 and a limit (sliding at most, rolling at least nothing). Least squares over the
/// detections' moments (constant memory), solved for the path's direction by iteration.
class KickedGroundFitter {
 public:
  /// Starts a fit of a kick at `t0` [s] from `origin` [m], known to within `origin_std` [m];
  /// `noise` [m] is the detection noise.
  void reset(double t0, const Eigen::Vector2d& origin, double origin_std, double noise);
  void add(double t, const Eigen::Vector2d& seen);
  /// The best path with a deceleration in [0, max_deceleration] [m/s^2], or nullopt before
  /// two detections.
  std::optional<KickedGroundFitResult> solve(double max_deceleration) const;
  int count() const { return count_; }

 private:
  double t0_ = 0.0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double prior_weight_ = 0.0;  // noise^2 / origin_std^2
  // Moments of tau^k and of d = seen - origin.
  double s0_ = 0.0, s1_ = 0.0, s2_ = 0.0, s3_ = 0.0, s4_ = 0.0;
  Eigen::Vector2d d0_ = Eigen::Vector2d::Zero(), d1_ = Eigen::Vector2d::Zero(),
                  d2_ = Eigen::Vector2d::Zero();
  double dd_ = 0.0;
  int count_ = 0;
};

}  // namespace susano::ai
