// The Kalman filter of a ball on the ground: position and velocity per axis, with the ball
// model's deceleration (sliding, then rolling) as a known input and white acceleration noise for
// everything the model does not know.
#pragma once

#include <Eigen/Core>

#include "ai/tracking/tracker_params.h"
#include "common/ball_model.h"

namespace susano::ai {

/// A ground ball as the filter estimates it at some time (field frame).
struct BallGroundEstimate {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // [m]
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // [m/s]
  bool sliding = false;  // in the sliding phase (decelerating with acc_slide)
};

/// Both axes share one covariance (same model, same noise, measured together). The phase is
/// kept as the two-phase model describes it: a ball that starts sliding at v0 (after a kick or
/// an impact) slides until its speed falls to k_switch v0 and rolls from then on.
class BallFilter {
 public:
  /// Starts at `position` [m] at `t` [s], moving at `velocity` [m/s] known to within
  /// `velocity_std` [m/s] per axis. `sliding`: the ball has just been kicked or hit, so it
  /// slides, and the phase's start speed is taken as the highest speed the filter sees in the
  /// first kKickSpeedWindow; otherwise it rolls.
  void reset(const BallFilterParams& params, double t, const Eigen::Vector2d& position,
             const Eigen::Vector2d& velocity, double velocity_std, bool sliding);
  /// Predicts to `t` [s] (an earlier t counts as time()) under white acceleration of spectral
  /// density `acceleration_noise` [m^2/s^3] and corrects with one detection [m].
  void update(const BallFilterParams& params, const BallModel& model, double t,
              const Eigen::Vector2d& seen, double acceleration_noise);
  /// The ball extrapolated to `t` [s] under the model (it stops rather than reverses).
  BallGroundEstimate estimate_at(const BallModel& model, double t) const;
  /// [m^2] variance of one coordinate of a detection predicted for `t` [s] under
  /// `acceleration_noise` [m^2/s^3]: the position's predicted variance plus the detection noise.
  double detection_variance_at(const BallFilterParams& params, double t,
                               double acceleration_noise) const;
  /// [s] time of the last detection.
  double time() const { return time_; }
  /// Takes the phase (sliding or rolling, and the slide's start speed) of `other`: the same
  /// ball seen by a new track without a kick in between.
  void take_phase(const BallFilter& other) {
    sliding_ = other.sliding_;
    phase_start_speed_ = other.phase_start_speed_;
  }

  /// [s] after a reset for a kicked ball, the phase's start speed is the highest speed
  /// estimated within this time (the velocity needs a few frames to converge).
  static constexpr double kKickSpeedWindow = 0.05;

 private:
  double deceleration(const BallModel& model, double speed) const;

  Eigen::Matrix2d state_ = Eigen::Matrix2d::Zero();  // rows p, v; columns x, y
  Eigen::Matrix2d covariance_ = Eigen::Matrix2d::Zero();
  double time_ = 0.0;
  double start_time_ = 0.0;
  bool sliding_ = false;
  double phase_start_speed_ = 0.0;  // [m/s] the slide's v0
};

}  // namespace susano::ai
