// One simulated robot: its Box2D body, the command it follows, its onboard velocity controller,
// kicker and dribbler state.
#pragma once

#include <cstdint>

#include <box2d/b2_body.h>

#include "common/geometry.h"
#include "common/ids.h"
#include "common/robot_command.h"
#include "common/robot_specs.h"
#include "sim/robot_body.h"
#include "sim/robot_realism.h"
#include "sim/sim_config.h"
#include "sim/wheel_kinematics.h"

namespace susano::sim {

/// Where the ball is relative to one robot, worked out once per step.
struct BallRelation {
  Vec2 local = Vec2::Zero();  // ball centre in the robot frame [m]
  double gap = 0.0;       // distance from the ball's surface to the hull [m] (negative: overlap)
  bool touching = false;  // touches any part (gap within tolerance, ball low enough)
  bool front_contact = false;  // touches the flat front within the dribbler width
  bool in_dribbler = false;    // close enough to the front for the dribbler to pull it in
};

class Robot {
 public:
  /// `index` is the robot's place in the simulator's table, stored in its fixtures' tags.
  /// `realism` says whether the drive follows a jerk-limited setpoint and with what lag.
  Robot(RobotId id, const RobotSpecs& specs, const DriveParams& drive, const RobotRealism& realism,
        b2Body* body, std::uint32_t index);

  RobotId id() const { return id_; }
  const RobotSpecs& specs() const { return specs_; }
  b2Body* body() const { return body_; }

  bool present() const { return present_; }
  void set_present(bool present);

  /// Takes a validated command at simulated time `now` [s].
  void set_command(const RobotCommand& command, double now);

  /// Applies the force and torque with which the onboard controller tracks the commanded
  /// velocity during the coming step.
  void apply_drive(double now, double dt);
  /// Forgets the onboard controller's setpoint (after a teleport): it restarts from the robot's
  /// velocity.
  void reset_drive() { setpoint_valid_ = false; }

  /// The kicker is charged and the current command asks for a kick.
  bool wants_kick(double now) const { return kick_armed_ && now >= recharged_at_; }
  /// Kick speed [m/s] (3D, clamped to the robot's maximum for the kind) and angle [rad].
  double kick_speed() const;
  double kick_angle() const { return kick_angle_; }
  /// Records that the kicker fired at `now`: it disarms and recharges.
  void kicked(double now, double recharge_time);

  bool dribbler_on() const { return dribbler_speed_ > 0.0; }
  /// Factor [> 0] on the dribbler's pull limit for the ball held now (realism
  /// dribbler_pull_noise; 1 without it).
  double pull_scale() const { return pull_scale_; }
  void set_pull_scale(double scale) { pull_scale_ = scale; }

  /// Gives the robot its ball-facing hull while the ball is near and takes it away when the ball
  /// is far: the hull's four fixtures would otherwise cost every robot a broad-phase update per
  /// step, which is most of the step's time. `ball_distance` is centre to centre [m].
  void update_ball_hull(double ball_distance, double attach_distance, double detach_distance);
  bool has_ball_hull() const { return hull_[0] != nullptr; }

  BallRelation& ball_relation() { return ball_relation_; }
  const BallRelation& ball_relation() const { return ball_relation_; }

  Vec2 position() const;
  double orientation() const;
  Vec2 velocity() const;
  double angular_velocity() const;
  Vec2 heading() const;
  /// cos and sin of orientation(), worked out once per orientation: a step asks for them
  /// several times (the drive, the ball relation, the dribbler) while the body stands still
  /// between Box2D steps.
  struct HeadingTrig {
    double cos = 1.0;
    double sin = 0.0;
  };
  const HeadingTrig& heading_trig() const;

 private:
  /// The realistic controller: the acceleration `acc` [m/s^2] and `alpha` [rad/s^2] with which
  /// the wheels follow the setpoint, itself moved towards the target this step.
  void drive_setpoint(const Vec2& target, double target_omega, double dt, Vec2& acc, double& alpha);

  RobotId id_;
  RobotSpecs specs_;
  DriveParams drive_;
  WheelKinematics wheels_;
  b2Body* body_;
  std::uint32_t hull_index_;
  BallHull hull_{};
  bool present_ = true;

  MoveCommand move_ = NoMove{};
  double last_command_time_ = -1.0e9;  // [s] long ago: a new robot stands still
  bool kick_armed_ = false;
  double kick_speed_ = 0.0;      // [m/s] as commanded
  double kick_angle_ = 0.0;      // [rad]
  double recharged_at_ = 0.0;    // [s]
  double dribbler_speed_ = 0.0;  // [rpm]
  BallRelation ball_relation_;
  double pull_scale_ = 1.0;

  // The onboard controller's setpoint, when the realism asks for a jerk limit or a wheel lag.
  bool setpoint_drive_ = false;  // follow a setpoint at all (else the ideal controller)
  bool jerk_limit_ = false;
  bool drive_response_ = false;  // the wheels lag behind the setpoint (specs.drive_time_constant)
  double lag_dt_ = 0.0;          // [s] the step lag_ was worked out for
  double lag_ = 1.0;             // part [0-1] of the setpoint error the wheels remove per step
  bool setpoint_valid_ = false;
  Vec2 setpoint_velocity_ = Vec2::Zero();      // [m/s] field frame
  Vec2 setpoint_acceleration_ = Vec2::Zero();  // [m/s^2] of the last step
  double setpoint_omega_ = 0.0;                // [rad/s]
  double setpoint_alpha_ = 0.0;                // [rad/s^2] of the last step

  // heading_trig() of the orientation with the bits heading_bits_ (compared bit for bit: -0
  // and +0 have sines of either sign), when heading_known_.
  mutable bool heading_known_ = false;
  mutable std::uint64_t heading_bits_ = 0;
  mutable HeadingTrig heading_trig_;
};

}  // namespace susano::sim
