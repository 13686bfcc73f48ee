#include "sim/robot.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>

#include "sim/motion_control.h"
#include "sim/units.h"

namespace susano::sim {

namespace {
constexpr double kDegreesToRadians = std::numbers::pi / 180.0;
}  // namespace

Robot::Robot(RobotId id, const RobotSpecs& specs, const DriveParams& drive, b2Body* body,
             std::uint32_t index)
    : id_(id),
      specs_(specs),
      drive_(drive),
      wheels_(specs.wheel_angles, drive.wheel_distance),
      body_(body),
      hull_index_(index) {}

void Robot::set_present(bool present) {
  present_ = present;
  body_->SetEnabled(present);
  if (!present) {
    move_ = NoMove{};
    kick_armed_ = false;
    dribbler_speed_ = 0.0;
    body_->SetLinearVelocity(b2Vec2_zero);
    body_->SetAngularVelocity(0.0f);
  }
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
  const double theta = orientation();
  const double c = std::cos(theta), s = std::sin(theta);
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
  const Vec2 acc = limited_linear_acceleration(velocity(), target, specs_.limits, dt);
  const double alpha =
      limited_angular_acceleration(angular_velocity(), target_omega, specs_.limits, dt);
  // Box2D masses are in kg, lengths in its units: F = m a, scaled like a length.
  const float mass = body_->GetMass();
  body_->ApplyForceToCenter(b2Vec2(mass * to_b2(acc.x()), mass * to_b2(acc.y())), true);
  body_->ApplyTorque(body_->GetInertia() * static_cast<float>(alpha), true);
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
  const double theta = orientation();
  return {std::cos(theta), std::sin(theta)};
}

}  // namespace susano::sim
