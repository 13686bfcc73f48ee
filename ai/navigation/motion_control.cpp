// The model-based start state and the command one tick ahead on the plan.
#include "ai/navigation/motion_control.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ai/navigation/robot_model.h"
#include "ai/navigation/trajectory_1d.h"

namespace susano::ai {

namespace {

/// Below this model step [s] integration would take too many steps: 0.1 ms.
constexpr double kMinModelStep = 1e-4;

double finite_or(double x, double fallback) {
  return std::isfinite(x) ? x : fallback;
}

}  // namespace

BangBangLimits planning_limits(const RobotLimits& robot, const MotionControlParams& params,
                               double max_speed) {
  BangBangLimits l;
  l.acc_speedup = robot.acc_speedup_absolute_max * params.speedup_fraction;
  l.acc_brake = robot.acc_brake_absolute_max * params.brake_fraction;
  l.max_speed = robot.vel_absolute_max;
  if (std::isfinite(max_speed)) {
    l.max_speed = std::min(l.max_speed, std::max(0.0, max_speed - params.speed_cap_margin));
  }
  return l;
}

BangBangLimits planning_angular_limits(const RobotLimits& robot,
                                       const MotionControlParams& params) {
  return {robot.acc_speedup_angular_max * params.angular_fraction,
          robot.acc_brake_angular_max * params.angular_fraction, robot.vel_angular_max};
}

double emergency_brake(const RobotLimits& robot, const MotionControlParams& params) {
  return robot.acc_brake_absolute_max * params.emergency_brake_fraction;
}

double emergency_angular_brake(const RobotLimits& robot, const MotionControlParams& params) {
  return robot.acc_brake_angular_max * params.emergency_brake_fraction;
}

void MotionController::reset() {
  sent_count_ = 0;
  sent_next_ = 0;
  has_estimate_ = false;
  holding_position_ = false;
  holding_heading_ = false;
}

void MotionController::remember(double time, const MotionCommand& command) {
  sent_[sent_next_] = Sent{time, command.velocity, command.angular};
  sent_next_ = (sent_next_ + 1) % kHistory;
  sent_count_ = std::min(sent_count_ + 1, kHistory);
}

const MotionController::Sent* MotionController::acting_at(double time) const {
  // Newest first: the latest command that has reached the robot by `time`.
  for (std::size_t i = 0; i < sent_count_; ++i) {
    const Sent& s = sent_[(sent_next_ + kHistory - 1 - i) % kHistory];
    if (s.time + params_.command_latency <= time) return &s;
  }
  return nullptr;
}

void MotionController::integrate(double from, double to, const RobotLimits& limits, Vec2& velocity,
                                 double& omega, Vec2* position, double* orientation) const {
  const double step = std::max(params_.model_step, kMinModelStep);
  double t = from;
  while (t < to) {
    const double dt = std::min(step, to - t);
    const Sent* acting = acting_at(t);
    if (acting != nullptr) {
      // Position by the trapezoid rule over the step.
      const Vec2 v1 = follow_velocity(velocity, acting->velocity, limits, dt);
      const double w1 = follow_angular_velocity(omega, acting->angular, limits, dt);
      if (position != nullptr) *position += 0.5 * (velocity + v1) * dt;
      if (orientation != nullptr) *orientation += 0.5 * (omega + w1) * dt;
      velocity = v1;
      omega = w1;
    } else {
      if (position != nullptr) *position += velocity * dt;
      if (orientation != nullptr) *orientation += omega * dt;
    }
    t += dt;
  }
}

MotionState MotionController::start_state(const TrackedRobot& robot, double time,
                                          const RobotLimits& limits) {
  const Vec2 measured_position = robot.position.allFinite() ? robot.position : Vec2::Zero();
  const Vec2 measured_velocity = robot.velocity.allFinite() ? robot.velocity : Vec2::Zero();
  const double measured_orientation = finite_or(robot.orientation, 0.0);
  const double measured_omega = finite_or(robot.angular_velocity, 0.0);
  measured_position_ = measured_position;
  measured_speed_ = measured_velocity.norm();
  measured_angular_speed_ = std::abs(measured_omega);

  Vec2 position = measured_position;
  Vec2 velocity = measured_velocity;
  double orientation = measured_orientation;
  double omega = measured_omega;
  const double gap = time - estimate_time_;
  if (has_estimate_ && gap >= 0.0 && gap <= params_.max_command_gap && sent_count_ > 0) {
    // The model: the last estimate moved on by the commands the robot acted on since.
    Vec2 model_position = estimate_position_;
    Vec2 model_velocity = estimate_velocity_;
    double model_orientation = estimate_orientation_;
    double model_omega = estimate_omega_;
    integrate(estimate_time_, time, limits, model_velocity, model_omega, &model_position,
              &model_orientation);
    const auto blend = [](auto model, auto measured, double gain) {
      return model + gain * (measured - model);
    };
    if ((measured_position - model_position).norm() <= params_.position_band) {
      position = blend(model_position, measured_position, params_.position_gain);
    }
    if ((measured_velocity - model_velocity).norm() <= params_.velocity_band) {
      velocity = blend(model_velocity, measured_velocity, params_.velocity_gain);
    }
    const double turn = angle_difference(measured_orientation, model_orientation);
    if (std::abs(turn) <= params_.orientation_band) {
      orientation = normalize_angle(model_orientation + params_.orientation_gain * turn);
    }
    if (std::abs(measured_omega - model_omega) <= params_.angular_velocity_band) {
      omega = blend(model_omega, measured_omega, params_.angular_velocity_gain);
    }
  } else {
    // Nothing recent to follow: the robot has stopped acting on old commands.
    sent_count_ = 0;
    sent_next_ = 0;
  }
  has_estimate_ = true;
  estimate_time_ = time;
  estimate_position_ = position;
  estimate_velocity_ = velocity;
  estimate_orientation_ = orientation;
  estimate_omega_ = omega;

  MotionState s;
  s.position = position;
  s.velocity = velocity;
  s.orientation = orientation;
  s.angular_velocity = omega;
  s.time = time + std::max(0.0, params_.command_latency);
  if (s.time > time) {
    integrate(time, s.time, limits, s.velocity, s.angular_velocity, &s.position, &s.orientation);
  }
  s.orientation = normalize_angle(s.orientation);
  return s;
}

MotionCommand MotionController::follow(const MotionState& start, const Path& path,
                                       double orientation, const BangBangLimits& angular_limits,
                                       double angular_emergency, double max_speed, bool may_hold,
                                       const ApproachLimits* approach) {
  MotionCommand c;
  c.velocity = path.velocity(params_.tick_period);
  const double speed = c.velocity.norm();
  if (speed > max_speed && speed > 0.0) c.velocity *= max_speed / speed;
  if (approach != nullptr) c.velocity = approach->apply(c.velocity);

  // Hold on an arrived target until pushed (or sent) clearly away from it.
  const double distance = (path.final_position() - start.position).norm();
  const double seen_distance = (path.final_position() - measured_position_).norm();
  if (!may_hold || distance > params_.arrival_release_distance) {
    holding_position_ = false;
  } else if (std::max(distance, seen_distance) < params_.arrival_distance &&
             std::max(start.velocity.norm(), measured_speed_) < params_.arrival_speed) {
    holding_position_ = true;
  }
  if (holding_position_) c.velocity = Vec2::Zero();

  const double error =
      std::isfinite(orientation) ? angle_difference(orientation, start.orientation) : 0.0;
  if (std::abs(error) > params_.arrival_release_angle) {
    holding_heading_ = false;
  } else if (std::abs(error) < params_.arrival_angle &&
             std::max(std::abs(start.angular_velocity), measured_angular_speed_) <
                 params_.arrival_angular_speed) {
    holding_heading_ = true;
  }
  if (holding_heading_) {
    c.angular = 0.0;
  } else {
    const Trajectory1D turn =
        Trajectory1D::plan(0.0, start.angular_velocity, error, angular_limits, angular_emergency);
    c.angular = turn.velocity(params_.tick_period);
  }
  remember(start.time - std::max(0.0, params_.command_latency), c);
  return c;
}

MotionCommand MotionController::brake(const MotionState& start) {
  MotionCommand c;
  holding_position_ = false;
  holding_heading_ = false;
  remember(start.time - std::max(0.0, params_.command_latency), c);
  return c;
}

}  // namespace susano::ai
