// The simulated ball: a Box2D circle (bullet) whose ground friction follows the two-phase model
// of common/ball_model.h, with its height integrated beside Box2D for chip kicks.
#pragma once

#include <box2d/b2_body.h>
#include <box2d/b2_world.h>

#include "common/ball_model.h"
#include "common/geometry.h"
#include "sim/body_state.h"
#include "sim/sim_config.h"

namespace susano::sim {

/// The surface under a ball in the air: the carpet, or the top cover of a robot that the ball
/// is above (its centre over the cover): a chip that comes down on a robot lands on its top,
/// not inside it.
struct BallFloor {
  double height = 0.0;             // [m] of the surface (0: the carpet)
  Vec2 off = Vec2(1.0, 0.0);       // [unit] horizontally from the robot's centre to the ball
};

class Ball {
 public:
  Ball(b2World& world, const SimConfig& config);

  b2Body* body() const { return body_; }
  const BallModel& model() const { return model_; }

  Vec2 position() const;
  Vec2 velocity() const;
  double z() const { return z_; }
  double vz() const { return vz_; }
  BallPhase phase() const { return phase_; }
  BallState state() const;

  /// True while the ball is in the air.
  bool airborne() const { return phase_ == BallPhase::kFlying; }

  /// Places the ball (values already validated) and starts the matching phase.
  void teleport(const Vec2& position, double z, const Vec2& velocity, double vz, bool rolling);

  /// A kick sets the ball's velocity: ground velocity `v_xy` [m/s] and upward speed `vz` [m/s].
  void kick(const Vec2& v_xy, double vz);

  /// The dribbler holds the ball this step (no ground friction while the roller turns it).
  void set_held(bool held) { held_ = held; }

  /// Adds a force [N] on the ball for the coming step (dribbler).
  void add_force(const Vec2& force);

  /// Before the Box2D step: ground friction, flight and hops (on `floor` when it is a robot's
  /// cover).
  void before_step(double dt, const BallFloor& floor = {});
  /// After the Box2D step: impacts restart sliding, a slow ball stops.
  void after_step();

 private:
  void start_sliding(double speed);
  void start_rolling(double speed);
  void integrate_flight(double dt, const BallFloor& floor);

  b2Body* body_;
  BallModel model_;
  double mass_;
  double gravity_;

  double z_ = 0.0;
  double vz_ = 0.0;
  BallPhase phase_ = BallPhase::kStopped;
  double phase_start_speed_ = 0.0;               // [m/s] the speed at which the current phase began
  BallPhase phase_start_ = BallPhase::kSliding;  // kSliding after impacts, kRolling after hops
  int hops_ = 0;                                 // touchdowns since the last chip
  bool held_ = false;
  Vec2 pending_force_ = Vec2::Zero();      // [N] this step
  Vec2 expected_velocity_ = Vec2::Zero();  // [m/s] without any contact
};

}  // namespace susano::sim
