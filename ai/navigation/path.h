// A robot's planned motion: straight to the target, or first towards a sub-destination and, from
// a switch time on, to the target (TIGERs' and Thunderbots' detour by sub-destinations).
#pragma once

#include <algorithm>
#include <limits>

#include "ai/navigation/trajectory_2d.h"

namespace susano::ai {

/// One or two bang-bang trajectories joined at a switch time. Times are from the path's start.
class Path {
 public:
  /// A path that rests at the origin.
  Path() = default;

  /// Straight to the target: `to_target` only.
  static Path direct(const Trajectory2D& to_target) {
    Path p;
    p.first_ = to_target;
    return p;
  }
  /// `to_sub_destination` until `switch_time` [s], then `to_target`, which must start from the
  /// first trajectory's state at the switch time. The sub-destination is where the first ends.
  static Path detour(const Trajectory2D& to_sub_destination, double switch_time,
                     const Trajectory2D& to_target) {
    Path p;
    p.first_ = to_sub_destination;
    p.second_ = to_target;
    p.switch_time_ = switch_time;
    p.detour_ = true;
    return p;
  }

  /// True when the path goes by a sub-destination.
  bool is_detour() const { return detour_; }
  /// Where the first trajectory heads [m] (the target for a direct path).
  Vec2 sub_destination() const { return first_.final_position(); }
  /// When the second trajectory takes over [s]; infinity for a direct path.
  double switch_time() const { return detour_ ? switch_time_ : kNever; }
  /// Time [s] until the robot rests at the target.
  double duration() const {
    return detour_ ? switch_time_ + second_.duration() : first_.duration();
  }
  /// Where the path ends [m].
  Vec2 final_position() const {
    return detour_ ? second_.final_position() : first_.final_position();
  }
  /// Position [m] at `t` [s].
  Vec2 position(double t) const {
    return detour_ && t >= switch_time_ ? second_.position(t - switch_time_) : first_.position(t);
  }
  /// Velocity [m/s] at `t` [s].
  Vec2 velocity(double t) const {
    return detour_ && t >= switch_time_ ? second_.velocity(t - switch_time_) : first_.velocity(t);
  }
  /// Positions [m] at `times` [s] (non-decreasing, `n` of them) into `out`: position() for
  /// each, walking the phases once. `scratch` holds at least `n` times. Returns the index from
  /// which on every position is the same (the path rests; n when it does not within the times).
  int sample(const double* times, int n, Vec2* out, double* scratch) const {
    int split = n;
    if (detour_) {
      split = 0;
      while (split < n && times[split] < switch_time_) ++split;
    }
    const int first_rests = sample_trajectory(first_, times, split, out);
    if (split == n) return first_rests;
    for (int k = split; k < n; ++k) scratch[k - split] = times[k] - switch_time_;
    return split + sample_trajectory(second_, scratch, n - split, out + split);
  }
  const Trajectory2D& first() const { return first_; }
  const Trajectory2D& second() const { return second_; }

 private:
  static constexpr double kNever = std::numeric_limits<double>::infinity();

  /// Trajectory2D's positions at `times` into `out`: each axis while it moves, then the rest,
  /// where both axes are at their end (most of a path check's horizon), a point at a time.
  /// Returns the index where the rest starts.
  static int sample_trajectory(const Trajectory2D& t, const double* times, int n, Vec2* out) {
    // Eigen's Vector2d stores x then y: stride 2 over the doubles of `out`.
    double* xy = out->data();
    const int x_moves = t.x().sample_motion(times, n, xy, 2);
    const int y_moves = t.y().sample_motion(times, n, xy + 1, 2);
    for (int k = x_moves; k < y_moves; ++k) out[k].x() = t.x().final_position();
    for (int k = y_moves; k < x_moves; ++k) out[k].y() = t.y().final_position();
    const Vec2 rest(t.x().final_position(), t.y().final_position());
    const int rests = std::max(x_moves, y_moves);
    for (int k = rests; k < n; ++k) out[k] = rest;
    return rests;
  }

  Trajectory2D first_;
  Trajectory2D second_;
  double switch_time_ = 0.0;
  bool detour_ = false;
};

}  // namespace susano::ai
