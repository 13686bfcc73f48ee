// Bang-bang motion times in closed form (one axis) and by bisection over the split of the
// limits (two axes). Symbols: s distance, v0 initial speed, a_u speed-up, a_b braking, v_m max.
#include "ai/bang_bang.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace susano::ai {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Bisection steps of the synchronized-axes split: (pi / 2) / 2^30 is about 1.5e-9 rad.
constexpr int kMaxSplitIterations = 30;
/// The split is good enough when both axes arrive within this of each other [s].
constexpr double kSplitTolerance = 1e-6;

double finite_or_zero(double x) {
  return std::isfinite(x) ? x : 0.0;
}

bool usable(const BangBangLimits& l) {
  return BangBangAxis::usable(l);
}

BangBangLimits scaled(const BangBangLimits& l, double factor) {
  return {l.acc_speedup * factor, l.acc_brake * factor, l.max_speed * factor};
}

}  // namespace

double bang_bang_time(double distance, double initial_speed_along, const BangBangLimits& limits) {
  return BangBangAxis(distance, initial_speed_along).time(limits);
}

double bang_bang_time_2d(const Vec2& from, const Vec2& to, const Vec2& initial_velocity,
                         const RobotLimits& limits) {
  const BangBangLimits full = bang_bang_limits(limits);
  const Vec2 d = to - from;
  const double sx = finite_or_zero(d.x());
  const double sy = finite_or_zero(d.y());
  const double vx = finite_or_zero(initial_velocity.x());
  const double vy = finite_or_zero(initial_velocity.y());
  const BangBangAxis axis_x(sx, vx);
  const BangBangAxis axis_y(sy, vy);
  const auto time_x = [&](double a) { return axis_x.time(scaled(full, std::cos(a))); };
  const auto time_y = [&](double a) { return axis_y.time(scaled(full, std::sin(a))); };
  // An axis with nothing to do takes no share of the limits.
  if (sx == 0.0 && vx == 0.0) return bang_bang_time(sy, vy, full);
  if (sy == 0.0 && vy == 0.0) return bang_bang_time(sx, vx, full);
  if (!usable(full)) return kInfinity;
  // t_x grows with a (x gets less), t_y shrinks: bisect for t_x = t_y. The arrival time of the
  // pair is max(t_x, t_y), smallest at the crossing.
  double lo = 0.0;
  double hi = kPi / 2.0;
  double best = kInfinity;
  for (int i = 0; i < kMaxSplitIterations; ++i) {
    const double a = 0.5 * (lo + hi);
    const double tx = time_x(a);
    const double ty = time_y(a);
    best = std::min(best, std::max(tx, ty));
    if (std::abs(tx - ty) <= kSplitTolerance) break;
    if (tx < ty) {
      lo = a;
    } else {
      hi = a;
    }
  }
  return best;
}

}  // namespace susano::ai
