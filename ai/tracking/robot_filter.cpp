// Interacting multiple models (Blom and Bar-Shalom) of two discrete white-jerk Kalman filters
// per axis; a white-acceleration Kalman filter for the heading, whose innovation is wrapped to
// (-pi, pi].
#include "ai/tracking/robot_filter.h"

#include <algorithm>
#include <cmath>

#include "common/geometry.h"

namespace susano::ai {

namespace {

/// No model's probability falls below this, so that either can take over at once.
constexpr double kMinModeProbability = 1e-4;

Eigen::Matrix3d transition(double dt) {
  Eigen::Matrix3d f;
  f << 1.0, dt, 0.5 * dt * dt, 0.0, 1.0, dt, 0.0, 0.0, 1.0;
  return f;
}

/// Q of a white jerk of spectral density 1 over `dt`.
Eigen::Matrix3d jerk_noise(double dt) {
  const double dt2 = dt * dt;
  const double dt3 = dt2 * dt;
  Eigen::Matrix3d q;
  q << dt3 * dt2 / 20.0, dt2 * dt2 / 8.0, dt3 / 6.0,  //
      dt2 * dt2 / 8.0, dt3 / 3.0, dt2 / 2.0,          //
      dt3 / 6.0, dt2 / 2.0, dt;
  return q;
}

/// F P F^T + n Q for F = transition(dt), written out: F is unit upper triangular with dt and
/// dt^2 / 2 above the diagonal, and the products of its zeros add nothing, so that this is the
/// dense product term by term, in Eigen's order (the trace of a match is the same bit for bit),
/// at a third of the operations.
Eigen::Matrix3d propagate(const Eigen::Matrix3d& p, double dt, double n, const Eigen::Matrix3d& q) {
  const double h = 0.5 * dt * dt;
  Eigen::Matrix3d fp;  // F P
  for (int j = 0; j < 3; ++j) {
    fp(0, j) = p(0, j) + dt * p(1, j) + h * p(2, j);
    fp(1, j) = p(1, j) + dt * p(2, j);
    fp(2, j) = p(2, j);
  }
  Eigen::Matrix3d out;  // (F P) F^T + n Q
  for (int i = 0; i < 3; ++i) {
    // Eigen sums a product with a transpose from the last term: the same order here.
    out(i, 0) = h * fp(i, 2) + dt * fp(i, 1) + fp(i, 0) + n * q(i, 0);
    out(i, 1) = dt * fp(i, 2) + fp(i, 1) + n * q(i, 1);
    out(i, 2) = fp(i, 2) + n * q(i, 2);
  }
  return out;
}

}  // namespace

void RobotFilter::reset(const RobotFilterParams& params, double t, const Eigen::Vector2d& position,
                        double orientation) {
  time_ = t;
  Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
  p(0, 0) = params.position_noise * params.position_noise;
  p(1, 1) = params.initial_velocity_std * params.initial_velocity_std;
  p(2, 2) = params.initial_acceleration_std * params.initial_acceleration_std;
  for (Mode& mode : modes_) {
    mode.state.setZero();
    mode.state.row(0) = position.transpose();
    mode.covariance = {p, p};
  }
  modes_[kSteady].probability = kMinModeProbability;
  modes_[kManoeuvre].probability = 1.0 - kMinModeProbability;
  heading_ = {normalize_angle(orientation), 0.0};
  heading_covariance_.setZero();
  heading_covariance_(0, 0) = params.orientation_noise * params.orientation_noise;
  heading_covariance_(1, 1) =
      params.initial_angular_velocity_std * params.initial_angular_velocity_std;
  current_ = extrapolated(0.0);
}

void RobotFilter::switch_probabilities(const RobotFilterParams& params, double dt,
                                       double& to_manoeuvre, double& to_steady) {
  if (dt != switch_dt_ || params.manoeuvre_rate != switch_manoeuvre_rate_ ||
      params.manoeuvre_end_rate != switch_end_rate_) {
    // Mode switches as Poisson events with the given rates.
    to_manoeuvre_ = 1.0 - std::exp(-params.manoeuvre_rate * dt);
    to_steady_ = 1.0 - std::exp(-params.manoeuvre_end_rate * dt);
    switch_dt_ = dt;
    switch_manoeuvre_rate_ = params.manoeuvre_rate;
    switch_end_rate_ = params.manoeuvre_end_rate;
  }
  to_manoeuvre = to_manoeuvre_;
  to_steady = to_steady_;
}

void RobotFilter::mix_and_predict(const RobotFilterParams& params, double dt,
                                  const std::optional<Eigen::Vector2d>& known_acceleration) {
  double to_manoeuvre = 0.0, to_steady = 0.0;
  switch_probabilities(params, dt, to_manoeuvre, to_steady);
  const double switch_probability[2] = {to_manoeuvre, to_steady};  // from mode i to the other
  double predicted[2];
  double mixing[2][2];  // mixing[i][j]: probability that mode j now came from mode i
  for (int j = 0; j < 2; ++j) {
    predicted[j] = 0.0;
    for (int i = 0; i < 2; ++i) {
      const double p_ij = i == j ? 1.0 - switch_probability[i] : switch_probability[i];
      mixing[i][j] = p_ij * modes_[i].probability;
      predicted[j] += mixing[i][j];
    }
    for (int i = 0; i < 2; ++i) mixing[i][j] /= predicted[j];
  }
  // Every field is written below: no zeroing first.
  struct Mixed {
    Eigen::Matrix<double, 3, 2> state;
    std::array<Eigen::Matrix3d, 2> covariance;
    double probability;
  };
  std::array<Mixed, 2> mixed;
  for (int j = 0; j < 2; ++j) {
    mixed[j].state = mixing[0][j] * modes_[0].state + mixing[1][j] * modes_[1].state;
    for (int axis = 0; axis < 2; ++axis) {
      Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
      for (int i = 0; i < 2; ++i) {
        const Eigen::Vector3d spread = modes_[i].state.col(axis) - mixed[j].state.col(axis);
        p += mixing[i][j] * (modes_[i].covariance[axis] + spread * spread.transpose());
      }
      mixed[j].covariance[axis] = p;
    }
    mixed[j].probability = predicted[j];
  }
  if (known_acceleration) {
    // The commanded acceleration replaces the steady model's estimate, known to within the
    // model's error of the onboard controller.
    const double variance = params.known_acceleration_std * params.known_acceleration_std;
    Mixed& steady = mixed[kSteady];
    steady.state.row(2) = known_acceleration->transpose();
    for (Eigen::Matrix3d& p : steady.covariance) {
      p.row(2).setZero();
      p.col(2).setZero();
      p(2, 2) = variance;
    }
  }
  const Eigen::Matrix3d f = transition(dt);
  if (dt != jerk_noise_dt_) {
    jerk_noise_ = jerk_noise(dt);
    jerk_noise_dt_ = dt;
  }
  const Eigen::Matrix3d& q = jerk_noise_;
  const double density[2] = {params.steady_jerk_noise, params.manoeuvre_jerk_noise};
  for (int j = 0; j < 2; ++j) {
    modes_[j].state = f * mixed[j].state;
    for (int axis = 0; axis < 2; ++axis) {
      modes_[j].covariance[axis] = propagate(mixed[j].covariance[axis], dt, density[j], q);
    }
    modes_[j].probability = mixed[j].probability;
  }
}

void RobotFilter::predict_heading(const RobotFilterParams& params, double dt) {
  Eigen::Matrix2d g;
  g << 1.0, dt, 0.0, 1.0;
  heading_ = g * heading_;
  heading_.x() = normalize_angle(heading_.x());
  const double dt2 = dt * dt;
  Eigen::Matrix2d angular_noise;
  angular_noise << dt2 * dt / 3.0, dt2 / 2.0, dt2 / 2.0, dt;
  heading_covariance_ =
      g * heading_covariance_ * g.transpose() + params.angular_acceleration_noise * angular_noise;
}

void RobotFilter::update(const RobotFilterParams& params, double t, const Eigen::Vector2d& position,
                         double orientation,
                         const std::optional<Eigen::Vector2d>& known_acceleration) {
  const double dt = t - time_;
  if (dt > 0.0) {
    mix_and_predict(params, dt, known_acceleration);
    predict_heading(params, dt);
    time_ = t;
  }

  // Position: H = [1 0 0] on each axis; each model's likelihood of this detection.
  const double r = params.position_noise * params.position_noise;
  double log_likelihood[2];
  for (int j = 0; j < 2; ++j) {
    Mode& mode = modes_[j];
    log_likelihood[j] = 0.0;
    for (int axis = 0; axis < 2; ++axis) {
      Eigen::Matrix3d& p = mode.covariance[axis];
      const double s = p(0, 0) + r;
      const double innovation = position(axis) - mode.state(0, axis);
      const Eigen::Vector3d gain = p.col(0) / s;
      mode.state.col(axis) += gain * innovation;
      p -= gain * p.row(0);
      p = 0.5 * (p + p.transpose()).eval();
      log_likelihood[j] += -0.5 * (innovation * innovation / s + std::log(s));
    }
  }
  const double best = std::max(log_likelihood[0], log_likelihood[1]);
  double total = 0.0;
  for (int j = 0; j < 2; ++j) {
    // The likelier model's factor is exp(0) = 1 exactly: no call for it.
    const double relative = log_likelihood[j] - best;
    modes_[j].probability *= relative == 0.0 ? 1.0 : std::exp(relative);
    total += modes_[j].probability;
  }
  for (int j = 0; j < 2; ++j) {
    modes_[j].probability =
        std::clamp(modes_[j].probability / total, kMinModeProbability, 1.0 - kMinModeProbability);
  }
  const double norm = modes_[0].probability + modes_[1].probability;
  for (Mode& mode : modes_) mode.probability /= norm;

  // Heading: the innovation is the smallest turn from the estimate to the detection.
  const double ra = params.orientation_noise * params.orientation_noise;
  const double sa = heading_covariance_(0, 0) + ra;
  const Eigen::Vector2d gain_a = heading_covariance_.col(0) / sa;
  const double turn = angle_difference(orientation, heading_.x());
  heading_ += gain_a * turn;
  heading_.x() = normalize_angle(heading_.x());
  heading_covariance_ -= gain_a * heading_covariance_.row(0);
  heading_covariance_ = 0.5 * (heading_covariance_ + heading_covariance_.transpose()).eval();
  current_ = extrapolated(0.0);
}

Eigen::Matrix<double, 3, 2> RobotFilter::combined_state() const {
  return modes_[0].probability * modes_[0].state + modes_[1].probability * modes_[1].state;
}

RobotEstimate RobotFilter::estimate_at(double t) const {
  return t > time_ ? extrapolated(t - time_) : current_;
}

RobotEstimate RobotFilter::extrapolated(double dt) const {
  const Eigen::Matrix<double, 3, 2> state = combined_state();
  RobotEstimate e;
  const Eigen::Vector2d p = state.row(0).transpose();
  const Eigen::Vector2d v = state.row(1).transpose();
  const Eigen::Vector2d a = state.row(2).transpose();
  e.position = p + v * dt + 0.5 * dt * dt * a;
  e.velocity = v + a * dt;
  e.acceleration = a;
  e.orientation = normalize_angle(heading_.x() + heading_.y() * dt);
  e.angular_velocity = heading_.y();
  return e;
}

}  // namespace susano::ai
