#include "sim/robot.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <type_traits>

#include "sim/motion_control.h"
#include "sim/units.h"

namespace susano::sim {

namespace {
constexpr double kDegreesToRadians = std::numbers::pi / 180.0;
}  // namespace

Robot::Robot(RobotId id, const RobotSpecs& specs, const DriveParams& drive,
             const RobotRealism& realism, b2Body* body, std::uint32_t index)
    : id_(id),
      specs_(specs),
      drive_(drive),
      wheels_(specs.wheel_angles, drive.wheel_distance),
      body_(body),
      hull_index_(index),
      setpoint_drive_(realism.drive_response || realism.jerk_limit),
      jerk_limit_(realism.jerk_limit),
      drive_response_(realism.drive_response) {}

void Robot::set_present(bool present) {
  present_ = present;
  body_->SetEnabled(present);
  if (!present) {
    move_ = NoMove{};
    kick_armed_ = false;
    dribbler_speed_ = 0.0;
    body_->SetLinearVelocity(b2Vec2_zero);
    body_->SetAngularVelocity(0.0f);
    pull_scale_ = 1.0;
  }
  setpoint_valid_ = false;
}

void Robot::update_ball_hull(double ball_distance, double attach_distance, double detach_distance) {
  if (!has_ball_hull() && present_ && ball_distance < attach_distance) {
    hull_ = add_ball_hull(body_, specs_, hull_index_);
  } else if (has_ball_hull() && (!present_ || ball_distance > detach_distance)) {
    remove_ball_hull(body_, hull_);
  }
}

void Robot::set_command(const RobotCommand& command, double now) {
  if (!std::holds_alternative<NoMove>(command.move)) move_ = command.move;
  last_command_time_ = now;
  kick_armed_ = command.kick_speed > 0.0;
  kick_speed_ = command.kick_speed;
  kick_angle_ = command.kick_angle * kDegreesToRadians;
  dribbler_speed_ = command.dribbler_speed;
}

double Robot::kick_speed() const {
  const bool chip = kick_angle_ > 0.0;
  const double max = chip ? specs_.max_chip_kick_speed : specs_.max_linear_kick_speed;
  return std::min(kick_speed_, max);
}

void Robot::kicked(double now, double recharge_time) {
  kick_armed_ = false;
  recharged_at_ = now + recharge_time;
}

void Robot::apply_drive(double now, double dt) {
  if (!present_) return;
  const HeadingTrig& trig = heading_trig();
  const double c = trig.cos, s = trig.sin;
  Vec2 target = Vec2::Zero();
  double target_omega = 0.0;
  if (now - last_command_time_ <= drive_.command_timeout) {
    std::visit(
        [&](const auto& move) {
          using T = std::decay_t<decltype(move)>;
          if constexpr (std::is_same_v<T, LocalVelocity>) {
            target = {c * move.forward - s * move.left, s * move.forward + c * move.left};
            target_omega = move.angular;
          } else if constexpr (std::is_same_v<T, GlobalVelocity>) {
            target = {move.x, move.y};
            target_omega = move.angular;
          } else if constexpr (std::is_same_v<T, WheelVelocity>) {
            const LocalVelocity local = wheels_.local_from_wheels(move);
            target = {c * local.forward - s * local.left, s * local.forward + c * local.left};
            target_omega = local.angular;
          }
        },
        move_);
  }
  Vec2 acc;
  double alpha;
  if (!setpoint_drive_) {
    // The ideal controller: the commanded velocity at the acceleration limits, from the
    // robot's actual velocity.
    acc = limited_linear_acceleration(velocity(), target, specs_.limits, dt);
    alpha = limited_angular_acceleration(angular_velocity(), target_omega, specs_.limits, dt);
  } else {
    drive_setpoint(target, target_omega, dt, acc, alpha);
  }
  // Box2D masses are in kg, lengths in its units: F = m a, scaled like a length.
  const float mass = body_->GetMass();
  body_->ApplyForceToCenter(b2Vec2(mass * to_b2(acc.x()), mass * to_b2(acc.y())), true);
  body_->ApplyTorque(body_->GetInertia() * static_cast<float>(alpha), true);
}

void Robot::drive_setpoint(const Vec2& target, double target_omega, double dt, Vec2& acc,
                           double& alpha) {
  const Vec2 v = velocity();
  const double omega = angular_velocity();
  if (!setpoint_valid_) {
    setpoint_velocity_ = v;
    setpoint_omega_ = omega;
    setpoint_acceleration_ = Vec2::Zero();
    setpoint_alpha_ = 0.0;
    setpoint_valid_ = true;
  }
  // The setpoint moves towards the command within the limits (and the jerk limits) ...
  const RobotLimits& limits = specs_.limits;
  if (jerk_limit_) {
    setpoint_acceleration_ = jerk_limited_linear_acceleration(
        setpoint_velocity_, setpoint_acceleration_, target, limits, dt);
    setpoint_alpha_ = jerk_limited_angular_acceleration(setpoint_omega_, setpoint_alpha_,
                                                        target_omega, limits, dt);
  } else {
    setpoint_acceleration_ = limited_linear_acceleration(setpoint_velocity_, target, limits, dt);
    setpoint_alpha_ = limited_angular_acceleration(setpoint_omega_, target_omega, limits, dt);
  }
  setpoint_velocity_ += setpoint_acceleration_ * dt;
  setpoint_omega_ += setpoint_alpha_ * dt;
  // ... and the wheels follow it with their lag, never pushing harder than the limits allow.
  if (dt != lag_dt_) {
    lag_dt_ = dt;
    lag_ = drive_response_ ? lag_fraction(specs_.drive_time_constant, dt) : 1.0;
  }
  const double lag = lag_;
  const Vec2 wheels = v + lag * (setpoint_velocity_ - v);
  const double wheels_omega = omega + lag * (setpoint_omega_ - omega);
  acc = limited_linear_acceleration(v, wheels, limits, dt);
  alpha = limited_angular_acceleration(omega, wheels_omega, limits, dt);
}

Vec2 Robot::position() const {
  return from_b2(body_->GetPosition());
}
double Robot::orientation() const {
  return body_->GetAngle();
}
Vec2 Robot::velocity() const {
  return from_b2(body_->GetLinearVelocity());
}
double Robot::angular_velocity() const {
  return body_->GetAngularVelocity();
}
Vec2 Robot::heading() const {
  const HeadingTrig& trig = heading_trig();
  return {trig.cos, trig.sin};
}
const Robot::HeadingTrig& Robot::heading_trig() const {
  const double theta = orientation();
  const auto bits = std::bit_cast<std::uint64_t>(theta);
  if (!heading_known_ || bits != heading_bits_) {
    heading_trig_ = {std::cos(theta), std::sin(theta)};
    heading_bits_ = bits;
    heading_known_ = true;
  }
  return heading_trig_;
}

}  // namespace susano::sim
