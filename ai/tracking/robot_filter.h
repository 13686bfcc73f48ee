// The Kalman filter of one robot: position, velocity and acceleration on each axis, and heading
// with angular velocity, fed with every camera's detections at their capture times. The
// position runs two white-jerk models at once (interacting multiple models): a steady one with
// little jerk, for the long stretches of constant acceleration of an onboard controller, and a
// manoeuvring one, for the steps between them; the detections decide which one holds.
#pragma once

#include <array>
#include <limits>
#include <optional>

#include <Eigen/Core>

#include "ai/tracking/tracker_params.h"

namespace susano::ai {

/// A robot's state as a filter estimates it at some time (field frame).
struct RobotEstimate {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();      // [m]
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();      // [m/s]
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();  // [m/s^2]
  double orientation = 0.0;                                // [rad] in (-pi, pi]
  double angular_velocity = 0.0;                           // [rad/s]
};

class RobotFilter {
 public:
  /// Starts at a first detection at `t` [s]: `position` [m], `orientation` [rad], at rest with
  /// the initial uncertainties of `params`, manoeuvring.
  void reset(const RobotFilterParams& params, double t, const Eigen::Vector2d& position,
             double orientation);
  /// Predicts to `t` [s] (an earlier t counts as time()) and corrects with one camera's
  /// detection. `known_acceleration` [m/s^2]: what the robot's onboard controller does until
  /// `t` (our robots, from their commands); the steady model then takes it as its acceleration.
  void update(const RobotFilterParams& params, double t, const Eigen::Vector2d& position,
              double orientation,
              const std::optional<Eigen::Vector2d>& known_acceleration = std::nullopt);
  /// The state extrapolated to `t` [s] under the filter's model (constant acceleration and
  /// angular velocity), without changing the filter.
  RobotEstimate estimate_at(double t) const;
  /// estimate_at(time()), kept since the last reset or update: the tracker asks for it several
  /// times per detection and tick.
  const RobotEstimate& current() const { return current_; }
  /// [s] time of the last detection.
  double time() const { return time_; }
  /// Probability [0-1] that the robot is manoeuvring (changing its acceleration) now.
  double manoeuvre_probability() const { return modes_[kManoeuvre].probability; }

 private:
  static constexpr int kSteady = 0;
  static constexpr int kManoeuvre = 1;
  /// One model: the state (rows p, v, a; columns x, y) with a covariance per axis.
  struct Mode {
    Eigen::Matrix<double, 3, 2> state = Eigen::Matrix<double, 3, 2>::Zero();
    std::array<Eigen::Matrix3d, 2> covariance{Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero()};
    double probability = 0.5;
  };

  void mix_and_predict(const RobotFilterParams& params, double dt,
                       const std::optional<Eigen::Vector2d>& known_acceleration);
  void predict_heading(const RobotFilterParams& params, double dt);
  Eigen::Matrix<double, 3, 2> combined_state() const;
  /// The state extrapolated by `dt` >= 0 [s] (estimate_at's arithmetic).
  RobotEstimate extrapolated(double dt) const;
  /// The mode switch probabilities over `dt` [s]: from steady to manoeuvre, and back.
  void switch_probabilities(const RobotFilterParams& params, double dt, double& to_manoeuvre,
                            double& to_steady);

  std::array<Mode, 2> modes_{};
  Eigen::Vector2d heading_ = Eigen::Vector2d::Zero();  // heading [rad], angular velocity [rad/s]
  Eigen::Matrix2d heading_covariance_ = Eigen::Matrix2d::Zero();
  double time_ = 0.0;
  RobotEstimate current_;
  // The last switch_probabilities: detections come at a few fixed intervals, and the
  // exponentials of one interval are the same every time.
  double switch_dt_ = -1.0;
  double switch_manoeuvre_rate_ = 0.0;
  double switch_end_rate_ = 0.0;
  double to_manoeuvre_ = 0.0;
  double to_steady_ = 0.0;
  // The white-jerk noise of the last interval jerk_noise_dt_ [s] (NaN: none yet), for the same
  // reason.
  double jerk_noise_dt_ = std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix3d jerk_noise_ = Eigen::Matrix3d::Zero();
};

}  // namespace susano::ai
