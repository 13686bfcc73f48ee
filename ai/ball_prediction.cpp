// Rolling-ball prediction: the present state placed inside one of the model's runs, and the
// phase guessed from the run's peak speed. Symbols as in common/ball_model: A_f = acc_slide,
// A_s = acc_roll, k = k_switch.
#include "ai/ball_prediction.h"

#include <algorithm>
#include <cmath>

namespace susano::ai {

namespace {

double finite_non_negative(double x) {
  return std::isfinite(x) && x > 0.0 ? x : 0.0;
}

}  // namespace

// ---- BallTrajectory ------------------------------------------------------------------------

BallTrajectory::BallTrajectory(const BallModel& model, const Vec2& position, const Vec2& velocity,
                               BallPhaseEstimate phase)
    : model_(&model), origin_(position), direction_(1.0, 0.0) {
  const BallModelParams& p = model.params();
  const double speed = is_finite(velocity) ? velocity.norm() : 0.0;
  speed_ = speed;
  if (speed > 0.0) direction_ = velocity / speed;
  if (speed <= p.stop_speed || phase.phase == BallPhase::kStopped) {
    speed_ = 0.0;
    phase_ = BallPhase::kStopped;
    return;  // at rest: run_start_ kStopped, no stop time or distance
  }
  const double k = p.straight.k_switch;
  const double v0 = std::max(finite_non_negative(phase.phase_start_speed), speed);
  if (phase.phase != BallPhase::kRolling && speed > k * v0) {
    // In a slide that began at v0: (v0 - v) / A_f ago.
    run_start_ = BallPhase::kSliding;
    run_speed_ = v0;
    run_time_ = (v0 - speed) / p.straight.acc_slide;
    run_distance_ = model.state_at(v0, run_time_).distance;
    phase_ = BallPhase::kSliding;
  } else {
    // Rolling (a slide hint whose slide has ended counts as rolling): from the present speed.
    run_start_ = BallPhase::kRolling;
    run_speed_ = speed;
    phase_ = BallPhase::kRolling;
  }
  stop_time_ = std::max(0.0, model.stop_time(run_speed_, run_start_) - run_time_);
  stop_distance_ = std::max(0.0, model.stop_distance(run_speed_, run_start_) - run_distance_);
}

PredictedBall BallTrajectory::at(double t) const {
  if (phase_ == BallPhase::kStopped) return {origin_, Vec2::Zero(), BallPhase::kStopped};
  const double time = t > 0.0 ? t : 0.0;
  const StraightBallState s = model_->state_at(run_speed_, run_time_ + time, run_start_);
  const double d = std::clamp(s.distance - run_distance_, 0.0, stop_distance_);
  return {origin_ + d * direction_, s.speed * direction_, s.phase};
}

double BallTrajectory::distance_at(double t) const {
  if (phase_ == BallPhase::kStopped) return 0.0;
  const double time = t > 0.0 ? t : 0.0;
  const StraightBallState s = model_->state_at(run_speed_, run_time_ + time, run_start_);
  return std::clamp(s.distance - run_distance_, 0.0, stop_distance_);
}

Vec2 BallTrajectory::point_at_distance(double distance) const {
  const double d = std::clamp(std::isnan(distance) ? 0.0 : distance, 0.0, stop_distance_);
  return origin_ + d * direction_;
}

std::optional<double> BallTrajectory::time_to_distance(double distance) const {
  if (!(distance >= 0.0)) return std::nullopt;
  if (distance == 0.0) return 0.0;
  if (phase_ == BallPhase::kStopped || distance > stop_distance_) return std::nullopt;
  const std::optional<double> t =
      model_->time_to_distance(run_speed_, run_distance_ + distance, run_start_);
  if (!t) return std::nullopt;
  return std::max(0.0, *t - run_time_);
}

std::optional<double> BallTrajectory::time_to_point(const Vec2& point) const {
  return time_to_distance(distance_along(point));
}

double BallTrajectory::distance_along(const Vec2& point) const {
  return (point - origin_).dot(direction_);
}

double BallTrajectory::path_offset(const Vec2& point) const {
  return std::abs(cross(direction_, point - origin_));
}

// ---- BallPhaseEstimator --------------------------------------------------------------------

void BallPhaseEstimator::reset() {
  estimate_ = {};
  started_ = false;
  last_time_ = 0.0;
  last_velocity_ = Vec2::Zero();
  peak_speed_ = 0.0;
  rolling_only_ = false;
  flying_ = false;
}

BallPhaseEstimate BallPhaseEstimator::update(const TrackedBall& ball, double time,
                                             const BallModel& model) {
  if (!ball.visible) return estimate_;
  const Vec2 velocity = is_finite(ball.velocity) ? ball.velocity : Vec2::Zero();
  const double v = velocity.norm();
  const Vec2 previous_velocity = last_velocity_;
  const double v_last = previous_velocity.norm();
  const double dt = time - last_time_;
  const bool had_history = started_;
  started_ = true;
  last_time_ = time;
  last_velocity_ = velocity;

  const auto start_sliding_run = [&] {
    peak_speed_ = v;
    rolling_only_ = false;
  };
  const auto start_rolling_run = [&] {
    peak_speed_ = v;
    rolling_only_ = true;
  };

  // In the air: the straight model does not apply. Landing starts a rolling-only run.
  if (ball.z > params_.flying_height) {
    flying_ = true;
    estimate_ = {BallPhase::kFlying, v};
    return estimate_;
  }
  const bool landed = flying_;
  flying_ = false;

  // At rest: the run is over.
  if (v <= model.params().stop_speed) {
    peak_speed_ = 0.0;
    rolling_only_ = false;
    estimate_ = {BallPhase::kStopped, 0.0};
    return estimate_;
  }

  if (landed) {
    start_rolling_run();
  } else if (!had_history) {
    if (params_.unknown_history_phase == BallPhase::kSliding) {
      start_sliding_run();
    } else {
      start_rolling_run();
    }
  } else {
    const bool faster_than_peak = v > peak_speed_ + params_.speed_noise;
    const bool kicked = dt > 0.0 && (v - v_last) / dt > params_.kick_acceleration;
    const bool turned =
        v > params_.impact_min_speed && v_last > params_.impact_min_speed &&
        std::abs(angle_difference(angle_of(velocity), angle_of(previous_velocity))) >
            params_.impact_angle;
    if (faster_than_peak || kicked || turned) {
      start_sliding_run();
    } else if (rolling_only_) {
      peak_speed_ = std::min(peak_speed_, v);  // a rolling-only run only slows down
    } else {
      peak_speed_ = std::max(peak_speed_, v);  // the end of a kick's ramp, or noise
    }
  }

  // By the model, a run that began at v0 slides until its speed falls to k v0.
  if (!rolling_only_ && v > model.params().straight.k_switch * peak_speed_) {
    estimate_ = {BallPhase::kSliding, peak_speed_};
  } else {
    estimate_ = {BallPhase::kRolling, v};
  }
  return estimate_;
}

// ---- BallPredictor -------------------------------------------------------------------------

BallPredictor::BallPredictor(BallPhaseEstimatorParams params) : estimator_(params) {}

void BallPredictor::update(const WorldState& world) {
  if (!(world.ball_model == model_.params()) && !(rejected_ && *rejected_ == world.ball_model)) {
    if (ball_model_params_problem(world.ball_model)) {
      rejected_ = world.ball_model;  // keep the previous model; do not re-check every tick
    } else {
      model_ = BallModel(world.ball_model);
      rejected_.reset();
    }
  }
  if (!world.ball.visible) return;
  estimator_.update(world.ball, world.time, model_);
  position_ = world.ball.position;
  velocity_ = is_finite(world.ball.velocity) ? world.ball.velocity : Vec2::Zero();
}

BallTrajectory BallPredictor::trajectory() const {
  return BallTrajectory(model_, position_, velocity_, estimator_.estimate());
}

}  // namespace susano::ai
