// Bang-bang motion in the plane by synchronised axes (TIGERs' BangBangTrajectory2D): the limits
// are shared between x and y so that both arrive together, which from rest is the straight line.
#pragma once

#include "ai/navigation/trajectory_1d.h"
#include "common/geometry.h"

namespace susano::ai {

/// Two one-axis trajectories that end together at a point, at rest.
class Trajectory2D {
 public:
  /// A trajectory that rests at the origin.
  Trajectory2D() = default;

  /// The motion from `p0` [m] at `v0` [m/s] to rest at `p1` [m]: x gets the limits scaled by
  /// cos(a), y by sin(a), with a in [0, pi/2] found by a bracketed search (regula falsi) so that
  /// both axes take the same time (as bang_bang_time_2d). The acceleration vector then stays within
  /// `limits` in magnitude, and so does the speed. `emergency_brake` [m/s^2] is shared the same way
  /// (see Trajectory1D::plan).
  static Trajectory2D plan(const Vec2& p0, const Vec2& v0, const Vec2& p1,
                           const BangBangLimits& limits, double emergency_brake = 0.0);

  /// A lower bound [s] on plan(p0, v0, p1, limits, emergency_brake).duration() for a sixth of
  /// its cost (one step of the split search): whatever the split, one axis needs at least as
  /// long as the faster one needs at any given split, since each axis is slower with a smaller
  /// share. 0 when the limits are unusable.
  static double duration_bound(const Vec2& p0, const Vec2& v0, const Vec2& p1,
                               const BangBangLimits& limits, double emergency_brake = 0.0);

  /// Time [s] until both axes rest at the target.
  double duration() const { return duration_; }
  /// Position [m] at `t` [s] from the start.
  Vec2 position(double t) const { return {x_.position(t), y_.position(t)}; }
  /// Velocity [m/s] at `t` [s].
  Vec2 velocity(double t) const { return {x_.velocity(t), y_.velocity(t)}; }
  /// Acceleration [m/s^2] at `t` [s].
  Vec2 acceleration(double t) const { return {x_.acceleration(t), y_.acceleration(t)}; }
  /// The point where it ends [m].
  Vec2 final_position() const { return {x_.final_position(), y_.final_position()}; }
  const Trajectory1D& x() const { return x_; }
  const Trajectory1D& y() const { return y_; }

 private:
  Trajectory1D x_;
  Trajectory1D y_;
  double duration_ = 0.0;
};

}  // namespace susano::ai
