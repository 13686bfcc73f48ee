// Motion control of one robot: the state a plan starts from (its velocity from its own commands
// while the tracker agrees, moved on over the command latency) and the velocity command that
// follows a planned path, re-planned every tick. Bang-bang per axis, synchronised in the plane.
#pragma once

#include <array>
#include <cstddef>

#include "ai/bang_bang.h"
#include "ai/navigation/approach_speed_limit.h"
#include "ai/navigation/motion_command.h"
#include "ai/navigation/path.h"
#include "ai/world_state.h"
#include "common/robot_specs.h"

namespace susano::ai {

/// How commands are made. Defaults suit Susano's lock-step match (66.7 Hz, vision delay
/// cancelled by the tracker).
struct MotionControlParams {
  /// [s] until the next command: the command is the plan's velocity at that time, which the
  /// onboard controller reaches within the tick (3 physics steps of 5 ms at 66.7 Hz).
  double tick_period = 0.015;
  /// [s] from sending a command to the robot acting on it that the world state does not already
  /// cover (radio and firmware; 0 in a lock-step match, whose commands act at the next step).
  /// The start state is moved on by this, following the commands still under way.
  double command_latency = 0.0;
  /// [s] integration step of the robot model over a tick and the latency (the simulator's
  /// physics step; the model follows the onboard controller step by step).
  double model_step = 0.005;
  /// Shares of the robot's limits that plans use, leaving headroom to correct deviations
  /// without overshooting (Susano's choice, tuned in the lock-step tests).
  double speedup_fraction = 0.9;  // of acc_speedup_absolute_max
  double brake_fraction = 0.8;    // of acc_brake_absolute_max
  double angular_fraction = 0.8;  // of the angular acceleration limits
  /// Share of the brake limits a plan may use instead of overshooting a target (Trajectory1D:
  /// when the estimate moves a little ahead on vision errors, braking harder absorbs it).
  double emergency_brake_fraction = 0.95;
  /// The state estimate between ticks: the robot's own commands move the last estimate on (the
  /// model), and the tracker's state corrects it by these shares per tick. The tracker's state
  /// is a vision delay old and predicted forward, so its velocity lags the robot's while it
  /// speeds up or brakes (by about 0.2 m/s at 4.8 m/s^2 over 40 ms), and its position is a few
  /// millimetres off near a stop. Fed back at full gain the position error makes the robot
  /// dither around its target; fed back at 0.1 the velocity lag leaks 0.02 m/s per tick into
  /// the estimate, which takes a quarter off the planned braking and overshoots by decimetres.
  /// So the model carries the velocity almost alone and the tracker the slow part of the
  /// position (Susano's choice, tuned in the lock-step tests).
  double position_gain = 0.1;
  double velocity_gain = 0.01;
  double orientation_gain = 0.1;
  double angular_velocity_gain = 0.01;
  /// A tracker state further than these from the model's is taken as it is: the robot was
  /// pushed, blocked or moved (Susano's choice: well above vision noise and delay errors).
  double position_band = 0.05;         // [m]
  double velocity_band = 0.6;          // [m/s]
  double orientation_band = 0.1;       // [rad]
  double angular_velocity_band = 2.0;  // [rad/s]
  /// [m/s] a speed cap from the rules (STOP 1.5 m/s) is planned this much lower, so that the
  /// tracker's noise and the controller's overshoot stay below it.
  double speed_cap_margin = 0.2;
  /// Arrival: closer than arrival_distance [m] and slower than arrival_speed [m/s] (by the
  /// estimate and by the tracker, which sees a stop only after the vision delay), the robot
  /// holds still (no command dithering on vision noise) until it is arrival_release_distance
  /// [m] away from the target; likewise for the heading.
  double arrival_distance = 0.003;
  double arrival_speed = 0.05;
  double arrival_release_distance = 0.02;
  double arrival_angle = 0.01;          // [rad]
  double arrival_angular_speed = 0.2;   // [rad/s]
  double arrival_release_angle = 0.04;  // [rad]
  /// [s] a longer gap since the last command means the robot has stopped on its own (the
  /// onboard command timeout): the model starts afresh from the tracker.
  double max_command_gap = 0.1;
};

/// The state a plan starts from (team frame).
struct MotionState {
  Vec2 position = Vec2::Zero();   // [m]
  Vec2 velocity = Vec2::Zero();   // [m/s]
  double orientation = 0.0;       // [rad]
  double angular_velocity = 0.0;  // [rad/s]
  double time = 0.0;              // [s] when the command sent now takes effect
};

/// The translational limits a plan uses: the robot's, shared by the params' fractions, the speed
/// capped at `max_speed` [m/s] minus the params' margin when a cap is given (infinity: none).
BangBangLimits planning_limits(const RobotLimits& robot, const MotionControlParams& params,
                               double max_speed);
/// The rotational limits a plan uses.
BangBangLimits planning_angular_limits(const RobotLimits& robot, const MotionControlParams& params);
/// The braking [m/s^2] a plan may use instead of overshooting.
double emergency_brake(const RobotLimits& robot, const MotionControlParams& params);
/// The same for the rotation [rad/s^2].
double emergency_angular_brake(const RobotLimits& robot, const MotionControlParams& params);

/// One robot's motion controller. Keeps the commands it sent (a few ticks) and its estimate of
/// the robot's velocity.
class MotionController {
 public:
  explicit MotionController(const MotionControlParams& params = {}) : params_(params) {}

  /// The state a plan made now starts from: the last estimate moved on by the robot's own
  /// commands and corrected towards the tracked state by the params' gains (the tracked state
  /// itself when it is further off than the bands, or without a recent command), then moved on
  /// over the command latency. `time` [s] is the world state's time. Call once per tick, before
  /// follow().
  MotionState start_state(const TrackedRobot& robot, double time, const RobotLimits& limits);

  /// The command that follows `path` from `start` (its velocity one tick ahead, capped at
  /// `max_speed` [m/s]) and turns towards `orientation` [rad] by a bang-bang rotation under
  /// `angular_limits` (braking up to `angular_emergency` [rad/s^2] rather than overshooting).
  /// With `may_hold`, a robot that has arrived holds still (see the params). With `approach`,
  /// the velocity's parts towards opponents are cut to their limits. The command is remembered
  /// for the model.
  MotionCommand follow(const MotionState& start, const Path& path, double orientation,
                       const BangBangLimits& angular_limits, double angular_emergency,
                       double max_speed, bool may_hold, const ApproachLimits* approach = nullptr);

  /// A command to brake to rest where the robot is (remembered for the model).
  MotionCommand brake(const MotionState& start);

  /// Forgets the commands and the estimate (a robot that left the field).
  void reset();

  const MotionControlParams& params() const { return params_; }
  /// True while the robot holds on its target.
  bool holding() const { return holding_position_; }

 private:
  struct Sent {
    double time = 0.0;             // [s] sent
    Vec2 velocity = Vec2::Zero();  // [m/s]
    double angular = 0.0;          // [rad/s]
  };
  static constexpr std::size_t kHistory = 16;

  void remember(double time, const MotionCommand& command);
  /// The command the robot acts on at `time` [s], if any.
  const Sent* acting_at(double time) const;
  /// Follows the commands from `from` to `to` [s]: velocity and, when `position` is given, the
  /// position.
  void integrate(double from, double to, const RobotLimits& limits, Vec2& velocity, double& omega,
                 Vec2* position, double* orientation) const;

  MotionControlParams params_;
  std::array<Sent, kHistory> sent_{};
  std::size_t sent_count_ = 0;  // valid entries, newest at (sent_next_ - 1)
  std::size_t sent_next_ = 0;
  bool has_estimate_ = false;
  double estimate_time_ = 0.0;  // [s]
  Vec2 estimate_position_ = Vec2::Zero();
  Vec2 estimate_velocity_ = Vec2::Zero();
  double estimate_orientation_ = 0.0;
  double estimate_omega_ = 0.0;
  bool holding_position_ = false;
  bool holding_heading_ = false;
  // The tracker's state of the last start_state() (the hold waits for it too).
  Vec2 measured_position_ = Vec2::Zero();
  double measured_speed_ = 0.0;
  double measured_angular_speed_ = 0.0;
};

}  // namespace susano::ai
