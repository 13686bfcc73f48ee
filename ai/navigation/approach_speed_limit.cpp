#include "ai/navigation/approach_speed_limit.h"

#include <algorithm>
#include <cmath>

namespace susano::ai {

namespace {
/// Rounds of cutting: a cut along one line can add to the part along another that points the
/// other way; three rounds settle the cases of two or three opponents around a robot.
constexpr int kCutRounds = 3;
/// [m/s] a part this far over its limit counts as within it (rounding).
constexpr double kSpeedTolerance = 1e-9;
}  // namespace

void ApproachLimits::add(const ApproachLimit& limit) {
  if (count_ < kMaxLimits) {
    limits_[static_cast<std::size_t>(count_++)] = limit;
    return;
  }
  auto loosest = std::max_element(limits_.begin(), limits_.end(),
                                  [](const ApproachLimit& a, const ApproachLimit& b) {
                                    return a.max_speed < b.max_speed;
                                  });
  if (limit.max_speed < loosest->max_speed) *loosest = limit;
}

Vec2 ApproachLimits::apply(const Vec2& velocity) const {
  Vec2 v = velocity;
  for (int round = 0; round < kCutRounds; ++round) {
    bool cut = false;
    for (int i = 0; i < count_; ++i) {
      const ApproachLimit& l = limits_[static_cast<std::size_t>(i)];
      const double excess = v.dot(l.direction) - l.max_speed;
      if (excess > kSpeedTolerance) {
        v -= excess * l.direction;
        cut = true;
      }
    }
    if (!cut) break;
  }
  return v;
}

double max_approach_speed(double gap, double their_approach, const ApproachParams& params) {
  const double braking = 2.0 * std::max(0.0, params.deceleration) * std::max(0.0, gap);
  const double c = std::max(0.0, params.contact_speed);
  const double w = their_approach;
  const double b = c + std::max(0.0, w);
  const double own = c + (std::sqrt(b * b + braking) - b);
  const double s2 = params.closing_speed * params.closing_speed;
  // Behind a robot that moves away at r = -w, which may brake as hard as ours: the closing
  // speed v - r holds while both brake, until it stands after r / a; then ours brakes alone.
  // (v - r) r / a + ((v - r)^2 - s^2) / (2a) = gap gives v^2 = r^2 + s^2 + 2a gap.
  const double closing = w >= 0.0 ? std::sqrt(s2 + braking) - w : std::sqrt(w * w + s2 + braking);
  return std::max(own, closing);
}

void approach_limits(const Vec2& position, const Vec2& velocity,
                     std::span<const TrackedRobot> theirs, double lead, double contact_distance,
                     const ApproachParams& params, ApproachLimits& out) {
  out.clear();
  if (!position.allFinite()) return;
  const Vec2 ours = velocity.allFinite() ? velocity : Vec2(Vec2::Zero());
  for (const TrackedRobot& o : theirs) {
    if (!o.position.allFinite()) continue;
    const Vec2 theirs_velocity = o.velocity.allFinite() ? o.velocity : Vec2(Vec2::Zero());
    const Vec2 offset = o.position + theirs_velocity * lead - position;
    const double distance = offset.norm();
    if (distance <= 0.0 || distance - contact_distance > params.range) continue;
    const Vec2 towards = offset / distance;
    const double their_approach = -theirs_velocity.dot(towards);
    // The gap as it will be when braking takes hold.
    const double closing = std::max(0.0, ours.dot(towards) + their_approach);
    const double gap = distance - contact_distance - closing * params.reaction_time;
    out.add({towards, max_approach_speed(gap, their_approach, params)});
  }
}

}  // namespace susano::ai
