#include "sim/ball.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <box2d/b2_circle_shape.h>
#include <box2d/b2_fixture.h>

#include "sim/fixture_tag.h"
#include "sim/units.h"

namespace susano::sim {

namespace {
// A velocity change [m/s] in one step larger than this, not explained by the forces we applied,
// means Box2D resolved a contact: the ball was hit and slides again.
constexpr double kImpactVelocityChange = 1e-3;
// [m/s] least speed away from a robot's centre of a ball hopping on its cover: it is off a
// 0.09 m cover within half a second (Susano's choice; a real cover is domed at its edge).
constexpr double kCoverRollOffSpeed = 0.2;
}  // namespace

Ball::Ball(b2World& world, const SimConfig& config)
    : model_(config.ball_model), mass_(config.ball_mass), gravity_(config.ball_model.gravity) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.bullet = true;  // no tunnelling through robots at kick speed
  def.allowSleep = false;
  def.linearDamping = 0.0f;  // the ball model is the only friction
  def.angularDamping = 0.0f;
  def.fixedRotation = true;  // spin is not modelled; the phase says sliding or rolling
  body_ = world.CreateBody(&def);

  b2CircleShape circle;
  circle.m_radius = to_b2(config.ball_radius);
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.density =
      density_for(config.ball_mass, std::numbers::pi * config.ball_radius * config.ball_radius);
  fixture.friction = 0.0f;
  fixture.restitution = 0.0f;
  fixture.restitutionThreshold = to_b2(config.contacts.restitution_threshold);
  fixture.filter.categoryBits = category::kBall;
  fixture.filter.maskBits = category::kRobotBallShape | category::kStatic;
  fixture.userData.pointer = FixtureTag{FixtureKind::kBall, 0}.encode();
  body_->CreateFixture(&fixture);
}

Vec2 Ball::position() const {
  return from_b2(body_->GetPosition());
}
Vec2 Ball::velocity() const {
  return from_b2(body_->GetLinearVelocity());
}

BallState Ball::state() const {
  return {position(), velocity(), z_, vz_, phase_};
}

void Ball::start_sliding(double speed) {
  phase_start_speed_ = speed;
  phase_start_ = BallPhase::kSliding;
  phase_ = speed > 0.0 ? BallPhase::kSliding : BallPhase::kStopped;
}

void Ball::start_rolling(double speed) {
  phase_start_speed_ = speed;
  phase_start_ = BallPhase::kRolling;
  phase_ = speed > 0.0 ? BallPhase::kRolling : BallPhase::kStopped;
}

void Ball::teleport(const Vec2& position, double z, const Vec2& velocity, double vz, bool rolling) {
  body_->SetTransform(to_b2(position), 0.0f);
  body_->SetLinearVelocity(to_b2(velocity));
  z_ = std::max(0.0, z);
  vz_ = vz;
  hops_ = 0;
  expected_velocity_ = velocity;
  if (z_ > 0.0 || vz_ > 0.0) {
    phase_ = BallPhase::kFlying;
  } else if (rolling) {
    start_rolling(velocity.norm());
  } else {
    start_sliding(velocity.norm());
  }
}

void Ball::kick(const Vec2& v_xy, double vz) {
  body_->SetLinearVelocity(to_b2(v_xy));
  expected_velocity_ = v_xy;
  hops_ = 0;
  if (vz > 0.0) {
    vz_ = vz;
    phase_ = BallPhase::kFlying;
  } else {
    start_sliding(v_xy.norm());
  }
}

void Ball::add_force(const Vec2& force) {
  pending_force_ += force;
}

void Ball::before_step(double dt, const BallFloor& floor) {
  const Vec2 v = velocity();
  Vec2 force = pending_force_;
  pending_force_.setZero();

  if (phase_ == BallPhase::kFlying) {
    integrate_flight(dt, floor);
  } else if (!held_) {
    const double speed = v.norm();
    if (speed > 0.0) {
      // Two-phase friction opposite to the motion, never more than what stops the ball.
      double deceleration = model_.deceleration(phase_start_speed_, speed, phase_start_);
      const bool sliding = phase_start_ == BallPhase::kSliding &&
                           speed > model_.params().straight.k_switch * phase_start_speed_;
      if (sliding) {
        // The switch to rolling falls inside this step: slide until the switch speed, roll after.
        const double switch_speed = model_.params().straight.k_switch * phase_start_speed_;
        const double acc_slide = model_.params().straight.acc_slide;
        if (speed - acc_slide * dt < switch_speed) {
          const double sliding_time = (speed - switch_speed) / acc_slide;
          deceleration =
              ((speed - switch_speed) + model_.params().straight.acc_roll * (dt - sliding_time)) /
              dt;
        }
      }
      deceleration = std::min(deceleration, speed / dt);
      force -= mass_ * deceleration * (v / speed);
      phase_ = sliding ? BallPhase::kSliding : BallPhase::kRolling;
    }
  }
  const Vec2 v_now = velocity();  // a touchdown may have damped it
  expected_velocity_ = v_now + force / mass_ * dt;
  if (!force.isZero()) body_->ApplyForceToCenter(force_to_b2(force), true);
}

void Ball::integrate_flight(double dt, const BallFloor& floor) {
  // Exact parabola within the step.
  const double z_next = z_ + vz_ * dt - 0.5 * gravity_ * dt * dt;
  if (z_next > floor.height) {
    z_ = z_next;
    vz_ -= gravity_ * dt;
    return;
  }
  // Touchdown within this step, on the carpet or on a robot's cover: vertical speed at impact,
  // then the fixed-loss hop.
  const double vz_impact =
      std::sqrt(vz_ * vz_ + 2.0 * gravity_ * std::max(0.0, z_ - floor.height));
  const auto& chip = model_.params().chip;
  const double damping_xy = hops_ == 0 ? chip.damping_xy_first_hop : chip.damping_xy_other_hops;
  ++hops_;
  Vec2 v_xy = velocity() * damping_xy;
  const double vz_bounce = vz_impact * chip.damping_z;
  z_ = floor.height;
  if (floor.height > 0.0) {
    // The ball never comes to rest on a cover (it is small, round-edged and moves): it hops on
    // at least min_hop_height and leaves at least kCoverRollOffSpeed away from the robot's
    // centre, until it drops beside the robot.
    const double off = v_xy.dot(floor.off);
    if (off < kCoverRollOffSpeed) v_xy += (kCoverRollOffSpeed - off) * floor.off;
    body_->SetLinearVelocity(to_b2(v_xy));
    vz_ = std::max(vz_bounce, std::sqrt(2.0 * gravity_ * model_.params().min_hop_height));
    return;
  }
  body_->SetLinearVelocity(to_b2(v_xy));
  if (vz_bounce * vz_bounce / (2.0 * gravity_) < model_.params().min_hop_height) {
    vz_ = 0.0;
    start_rolling(v_xy.norm());  // after the last hop the ball rolls (rolling phase only)
  } else {
    vz_ = vz_bounce;
  }
}

void Ball::after_step() {
  const Vec2 v = velocity();
  const double speed = v.norm();
  if (phase_ != BallPhase::kFlying) {
    if ((v - expected_velocity_).norm() > kImpactVelocityChange) start_sliding(speed);
    if (speed < model_.params().stop_speed) {
      if (speed > 0.0) body_->SetLinearVelocity(b2Vec2_zero);
      phase_ = BallPhase::kStopped;
      phase_start_speed_ = 0.0;
    } else if (phase_ == BallPhase::kStopped && speed > 0.0) {
      start_sliding(speed);  // pushed from rest
    } else if (phase_ == BallPhase::kSliding &&
               speed <= model_.params().straight.k_switch * phase_start_speed_) {
      phase_ = BallPhase::kRolling;  // the switch happened during this step
    }
  }
  held_ = false;
}

}  // namespace susano::sim
