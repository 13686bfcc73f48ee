// A time-optimal bang-bang (trapezoidal) motion along one axis from a position and velocity to a
// point, arriving at rest: the phases themselves, so that a controller can read the velocity to
// command and a planner the position at any time. The times agree with ai/bang_bang.h.
#pragma once

#include <array>

#include "ai/bang_bang.h"

namespace susano::ai {

/// The deceleration [m/s^2] that stops `speed` [m/s] (towards the target) exactly on a target
/// `distance` [m] ahead, when braking at `nominal` would overshoot and that deceleration is at
/// most `emergency`; 0 otherwise (see Trajectory1D::plan).
inline double emergency_deceleration(double distance, double speed, double nominal,
                                     double emergency) {
  if (!(emergency > nominal) || !(speed > 0.0) || !(distance > 0.0)) return 0.0;
  const double needed = speed * speed / (2.0 * distance);
  return needed >= nominal && needed <= emergency ? needed : 0.0;
}

/// One axis of motion: up to four phases of constant acceleration, then rest at the target.
class Trajectory1D {
 public:
  /// A trajectory that rests at 0.
  Trajectory1D() = default;

  /// The time-optimal motion from `s0` [m] at `v0` [m/s] to rest at `s1` [m] under `limits`
  /// (the cases of bang_bang_time: brake first when moving away or too fast to stop in time
  /// and come back; brake down to max_speed when above it; otherwise speed up, cruise if
  /// max_speed is reached, brake onto the point). When the robot is too fast to stop in time
  /// at acc_brake but not at `emergency_brake` [m/s^2], it brakes at once exactly as hard as it
  /// must to stop on the point instead of overshooting. Non-finite inputs count as 0; with
  /// unusable limits (not positive or not finite) the trajectory rests at `s0`.
  static Trajectory1D plan(double s0, double v0, double s1, const BangBangLimits& limits,
                           double emergency_brake = 0.0);

  /// The duration plan() would give, without building the phases.
  static double time(double s0, double v0, double s1, const BangBangLimits& limits,
                     double emergency_brake = 0.0);

  /// Total time [s] until the trajectory rests at the target.
  double duration() const { return duration_; }
  /// Where it rests at the end [m].
  double final_position() const { return final_position_; }
  /// Position [m] at `t` [s] from the start (t <= 0: the start; t >= duration: the target).
  double position(double t) const;
  /// Velocity [m/s] at `t` [s] (0 after the end).
  double velocity(double t) const;
  /// Acceleration [m/s^2] of the phase that contains `t` [s] (0 after the end).
  double acceleration(double t) const;
  /// Number of phases with a non-zero duration (0 to 4).
  int phase_count() const { return count_; }
  /// Positions [m] at `times` [s] (non-decreasing) into `out[k * stride]`: position() for each,
  /// walking the phases once.
  void sample(const double* times, int n, double* out, int stride) const;
  /// The same up to the first time at which the trajectory rests at final_position(): returns
  /// its index (n when none), and leaves `out` from there on as it is (for a caller that fills
  /// the rest of both axes at once).
  int sample_motion(const double* times, int n, double* out, int stride) const;

 private:
  struct Phase {
    double t0 = 0.0;   // [s] start time
    double s0 = 0.0;   // [m] position at t0
    double v0 = 0.0;   // [m/s] velocity at t0
    double acc = 0.0;  // [m/s^2]
  };
  static constexpr int kMaxPhases = 4;

  void append(double duration, double acc);
  int phase_at(double t) const;

  std::array<Phase, kMaxPhases> phases_{};
  int count_ = 0;
  double duration_ = 0.0;
  double final_position_ = 0.0;
  // The state after the last appended phase, while planning.
  double end_s_ = 0.0;
  double end_v_ = 0.0;
};

}  // namespace susano::ai
