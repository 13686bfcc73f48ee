// Bang-bang motion times in closed form (one axis) and by bisection over the split of the
// limits (two axes). Symbols: s distance, v0 initial speed, a_u speed-up, a_b braking, v_m max.
#include "ai/bang_bang.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace susano::ai {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Steps of the search for the synchronized-axes split (bisection alone would reach 2^-30).
constexpr int kMaxSplitIterations = 30;
/// The first guess stays this far inside (0, 1): an end gives one axis nothing.
constexpr double kMinShare = 0.01;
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
  // An axis with nothing to do takes no share of the limits.
  if (sx == 0.0 && vx == 0.0) return bang_bang_time(sy, vy, full);
  if (sy == 0.0 && vy == 0.0) return bang_bang_time(sx, vx, full);
  if (!usable(full)) return kInfinity;
  // As Trajectory2D::plan: the direction of the way as the first guess (the root from rest).
  double c = std::clamp(std::abs(sx) / std::hypot(sx, sy), kMinShare, 1.0 - kMinShare);
  if (!std::isfinite(c)) c = std::sqrt(0.5);
  const ShareSplit best =
      best_share_split(c, kMaxSplitIterations, kSplitTolerance, [&](double share, double& tx,
                                                                    double& ty) {
        // Shares in [0, 1] of the usable limits (tested above): finite.
        tx = axis_x.time<true>(scaled(full, share));
        ty = axis_y.time<true>(scaled(full, std::sqrt(std::max(0.0, 1.0 - share * share))));
      });
  return best.time;
}

}  // namespace susano::ai
