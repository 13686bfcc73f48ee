// The synchronised split: bisection on the share a of the limits between the axes, on the
// closed-form times of Trajectory1D::time; the phases are built once for the chosen split.
#include "ai/navigation/trajectory_2d.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace susano::ai {

namespace {

/// Steps of the search for the split (bisection 2^-16 would be far below what matters for a
/// robot); regula falsi usually stops after a few on kSplitTolerance.
constexpr int kMaxSplitIterations = 16;
/// Both axes arriving within this of each other [s] is synchronous enough: a fifteenth of an AI
/// tick, during which the axis that arrives first is nearly at rest.
constexpr double kSplitTolerance = 1e-3;

BangBangLimits scaled(const BangBangLimits& l, double factor) {
  return {l.acc_speedup * factor, l.acc_brake * factor, l.max_speed * factor};
}

double finite_or_zero(double x) {
  return std::isfinite(x) ? x : 0.0;
}

bool usable(const BangBangLimits& l) {
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  return positive(l.acc_speedup) && positive(l.acc_brake) && positive(l.max_speed);
}

/// One axis of the split search: Trajectory1D::time(s0, v0, s1, limits, emergency) for the
/// limits' share of each step, the same arithmetic with what does not depend on the share done
/// once (the search calls it a dozen times per plan, the planner hundreds of plans per tick).
class SplitAxis {
 public:
  SplitAxis(double s0, double v0, double s1)
      : distance_(std::abs(s1 - s0)), speed_((s1 >= s0 ? 1.0 : -1.0) * v0) {
    // bang_bang_time's frame: the distance as a finite number, the target ahead.
    s_ = finite_or_zero(s1 - s0);
    v_ = v0;
    if (s_ < 0.0) {
      s_ = -s_;
      v_ = -v_;
    }
  }

  /// The time [s] under `limits` (already scaled to the share) and `emergency` [m/s^2]. With
  /// kFiniteLimits the limits are known to be finite (a share of usable ones), so that only
  /// their signs need a test. Always inline: the split search calls it twice a step, and
  /// duration_bound once per sub-destination tried.
  template <bool kFiniteLimits = false>
  [[gnu::always_inline]] double time(const BangBangLimits& limits, double emergency) const {
    const bool ok = kFiniteLimits ? limits.acc_speedup > 0.0 && limits.acc_brake > 0.0 &&
                                        limits.max_speed > 0.0
                                  : usable(limits);
    if (ok) {
      const double a = emergency_deceleration(distance_, speed_, limits.acc_brake, emergency);
      if (a > 0.0) return speed_ / a;
    }
    if (s_ == 0.0 && v_ == 0.0) return 0.0;
    if (!ok) return std::numeric_limits<double>::infinity();
    if (v_ < 0.0) {
      // Moving away: brake to rest first, which adds the braking distance to the way back.
      const double t_brake = -v_ / limits.acc_brake;
      return t_brake + bang_bang_time_ahead(s_ + v_ * v_ / (2.0 * limits.acc_brake), 0.0, limits);
    }
    return bang_bang_time_ahead(s_, v_, limits);
  }

 private:
  double distance_;  // [m] |s1 - s0| (Trajectory1D::time's frame)
  double speed_;     // [m/s] towards the target
  double s_ = 0.0;   // [m] (bang_bang_time's frame)
  double v_ = 0.0;   // [m/s]
};

/// [s] taken off duration_bound so that the rounding of the phases (a few 1e-16 s) cannot lift
/// it above the duration.
constexpr double kBoundSlack = 1e-9;
/// The first guess stays this far inside (0, 1): an end gives one axis nothing.
constexpr double kMinShare = 0.01;

/// The split search's first guess: the direction of the way (the root from rest).
double first_share(double sx, double sy) {
  const double c = std::clamp(std::abs(sx) / std::hypot(sx, sy), kMinShare, 1.0 - kMinShare);
  return std::isfinite(c) ? c : std::sqrt(0.5);
}

}  // namespace

double Trajectory2D::duration_bound(const Vec2& p0, const Vec2& v0, const Vec2& p1,
                                    const BangBangLimits& limits, double emergency_brake) {
  if (!BangBangAxis::usable(limits)) return 0.0;
  const double x0 = finite_or_zero(p0.x()), y0 = finite_or_zero(p0.y());
  const double x1 = finite_or_zero(p1.x()), y1 = finite_or_zero(p1.y());
  const double vx = finite_or_zero(v0.x()), vy = finite_or_zero(v0.y());
  const double sx = x1 - x0, sy = y1 - y0;
  double bound;
  if (sx == 0.0 && vx == 0.0) {
    bound = Trajectory1D::time(y0, vy, y1, limits, emergency_brake);
  } else if (sy == 0.0 && vy == 0.0) {
    bound = Trajectory1D::time(x0, vx, x1, limits, emergency_brake);
  } else {
    const double c = first_share(sx, sy);
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
    // The limits are usable (tested above): their shares are finite.
    bound = std::min(SplitAxis(x0, vx, x1).time<true>(scaled(limits, c), emergency_brake * c),
                     SplitAxis(y0, vy, y1).time<true>(scaled(limits, s), emergency_brake * s));
  }
  return std::isfinite(bound) ? std::max(0.0, bound - kBoundSlack) : 0.0;
}

Trajectory2D Trajectory2D::plan(const Vec2& p0, const Vec2& v0, const Vec2& p1,
                                const BangBangLimits& limits, double emergency_brake) {
  const double x0 = finite_or_zero(p0.x()), y0 = finite_or_zero(p0.y());
  const double x1 = finite_or_zero(p1.x()), y1 = finite_or_zero(p1.y());
  const double vx = finite_or_zero(v0.x()), vy = finite_or_zero(v0.y());
  const double sx = x1 - x0, sy = y1 - y0;

  // The shares of the limits: cx for x, cy = sqrt(1 - cx^2) for y. An axis with nothing to do
  // takes no share.
  double cx = 1.0;
  double cy = 0.0;
  if (sx == 0.0 && vx == 0.0) {
    cx = 0.0;
    cy = 1.0;
  } else if (sy == 0.0 && vy == 0.0) {
    cx = 1.0;
    cy = 0.0;
  } else {
    // The split search (best_share_split, ai/bang_bang.h) from the direction of the way: the
    // root from rest and a good first guess otherwise.
    const SplitAxis axis_x(x0, vx, x1);
    const SplitAxis axis_y(y0, vy, y1);
    const auto times = [&](double c, double& tx, double& ty) {
      const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
      tx = axis_x.time(scaled(limits, c), emergency_brake * c);
      ty = axis_y.time(scaled(limits, s), emergency_brake * s);
    };
    // A share in [0, 1] of usable limits is finite: only the signs of its limits need a test.
    const auto times_of_shares = [&](double c, double& tx, double& ty) {
      const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
      tx = axis_x.time<true>(scaled(limits, c), emergency_brake * c);
      ty = axis_y.time<true>(scaled(limits, s), emergency_brake * s);
    };
    // Strictly inside (0, 1): an end gives one axis nothing.
    const double first = first_share(sx, sy);
    const ShareSplit best =
        usable(limits)
            ? best_share_split(first, kMaxSplitIterations, kSplitTolerance, times_of_shares)
            : best_share_split(first, kMaxSplitIterations, kSplitTolerance, times);
    cx = std::clamp(best.share, 0.0, 1.0);
    cy = std::sqrt(std::max(0.0, 1.0 - cx * cx));
  }
  Trajectory2D t;
  t.x_ = Trajectory1D::plan(x0, vx, x1, scaled(limits, cx), emergency_brake * cx);
  t.y_ = Trajectory1D::plan(y0, vy, y1, scaled(limits, cy), emergency_brake * cy);
  t.duration_ = std::max(t.x_.duration(), t.y_.duration());
  return t;
}

}  // namespace susano::ai
