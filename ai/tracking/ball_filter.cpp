// Discrete white-acceleration Kalman filter with the two-phase model's deceleration applied
// along the estimated velocity (linearised: the direction is taken from the estimate).
#include "ai/tracking/ball_filter.h"

#include <algorithm>
#include <cmath>

namespace susano::ai {

namespace {

/// The straight motion of a ball decelerating at `deceleration` [m/s^2] for `dt` [s], stopping
/// rather than reversing.
void decelerate(Eigen::Vector2d& position, Eigen::Vector2d& velocity, double deceleration,
                double dt) {
  const double speed = velocity.norm();
  if (speed <= 0.0 || deceleration <= 0.0) {
    position += velocity * dt;
    return;
  }
  const Eigen::Vector2d direction = velocity / speed;
  const double stop_time = speed / deceleration;
  if (dt >= stop_time) {
    position += direction * (0.5 * speed * stop_time);
    velocity.setZero();
    return;
  }
  position += direction * (speed * dt - 0.5 * deceleration * dt * dt);
  velocity = direction * (speed - deceleration * dt);
}

}  // namespace

void BallFilter::reset(const BallFilterParams& params, double t, const Eigen::Vector2d& position,
                       const Eigen::Vector2d& velocity, double velocity_std, bool sliding) {
  time_ = t;
  start_time_ = t;
  state_.row(0) = position.transpose();
  state_.row(1) = velocity.transpose();
  covariance_.setZero();
  covariance_(0, 0) = params.position_noise * params.position_noise;
  covariance_(1, 1) = velocity_std * velocity_std;
  sliding_ = sliding;
  phase_start_speed_ = velocity.norm();
}

double BallFilter::deceleration(const BallModel& model, double speed) const {
  if (speed <= model.params().stop_speed) return 0.0;
  return sliding_ ? model.params().straight.acc_slide : model.params().straight.acc_roll;
}

void BallFilter::update(const BallFilterParams& params, const BallModel& model, double t,
                        const Eigen::Vector2d& seen, double acceleration_noise) {
  const double dt = t - time_;
  if (dt > 0.0) {
    Eigen::Vector2d p = state_.row(0).transpose();
    Eigen::Vector2d v = state_.row(1).transpose();
    decelerate(p, v, deceleration(model, v.norm()), dt);
    state_.row(0) = p.transpose();
    state_.row(1) = v.transpose();
    Eigen::Matrix2d f;
    f << 1.0, dt, 0.0, 1.0;
    Eigen::Matrix2d noise;
    const double dt2 = dt * dt;
    noise << dt2 * dt / 3.0, dt2 / 2.0, dt2 / 2.0, dt;
    covariance_ = f * covariance_ * f.transpose() + acceleration_noise * noise;
    time_ = t;
  }
  const double r = params.position_noise * params.position_noise;
  const double s = covariance_(0, 0) + r;
  const Eigen::Vector2d gain = covariance_.col(0) / s;
  const Eigen::RowVector2d innovation = seen.transpose() - state_.row(0);
  state_ += gain * innovation;
  covariance_ -= gain * covariance_.row(0);
  covariance_ = 0.5 * (covariance_ + covariance_.transpose()).eval();

  const double speed = state_.row(1).norm();
  if (sliding_) {
    if (time_ - start_time_ <= kKickSpeedWindow) {
      phase_start_speed_ = std::max(phase_start_speed_, speed);
    } else if (speed <= model.params().straight.k_switch * phase_start_speed_) {
      sliding_ = false;
    }
  }
}

BallGroundEstimate BallFilter::estimate_at(const BallModel& model, double t) const {
  BallGroundEstimate e;
  e.position = state_.row(0).transpose();
  e.velocity = state_.row(1).transpose();
  e.sliding = sliding_;
  const double dt = t - time_;
  if (dt <= 0.0) return e;
  double speed = e.velocity.norm();
  if (sliding_) {
    // Slide until k v0, then roll: two pieces of constant deceleration.
    const double switch_speed = model.params().straight.k_switch * phase_start_speed_;
    const double slide = model.params().straight.acc_slide;
    const double slide_time = speed > switch_speed ? (speed - switch_speed) / slide : 0.0;
    if (dt <= slide_time) {
      decelerate(e.position, e.velocity, slide, dt);
      return e;
    }
    decelerate(e.position, e.velocity, slide, slide_time);
    e.sliding = false;
    speed = e.velocity.norm();
    const double rest = dt - slide_time;
    decelerate(e.position, e.velocity,
               speed > model.params().stop_speed ? model.params().straight.acc_roll : 0.0, rest);
    return e;
  }
  decelerate(e.position, e.velocity, deceleration(model, speed), dt);
  return e;
}

double BallFilter::detection_variance_at(const BallFilterParams& params, double t,
                                         double acceleration_noise) const {
  const double dt = std::max(t - time_, 0.0);
  const double predicted = covariance_(0, 0) + 2.0 * dt * covariance_(0, 1) +
                           dt * dt * covariance_(1, 1) + acceleration_noise * dt * dt * dt / 3.0;
  return predicted + params.position_noise * params.position_noise;
}

}  // namespace susano::ai
