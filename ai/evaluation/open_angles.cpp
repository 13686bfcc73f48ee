// Open angles by a sweep: each obstacle's tangent cone, cut to the target's cone, sorted by its
// clockwise edge; the gaps between the merged cones are open. A cheap half-plane test skips the
// obstacles outside the target's cone; the sweep orders directions by a pseudo-angle (monotonic
// in the angle, no trigonometry) and turns only the open intervals' edges into angles.
#include "ai/evaluation/open_angles.h"

#include <algorithm>
#include <cmath>

namespace susano::ai {

namespace {

/// Below this [m] a length counts as zero (the point on the target's line, a point target).
constexpr double kMinLength = 1e-9;

/// A direction and its pseudo-angle relative to the reference.
struct Direction {
  double key = 0.0;             // pseudo_angle in the reference frame
  Vec2 vector = Vec2::UnitX();  // unit
};

/// The directions from the clockwise to the counter-clockwise edge of a blocked cone.
struct Blocked {
  Direction from;
  Direction to;
};

/// A stand-in for the angle of (x, y) in (-2, 2], monotonic in the angle over (-pi, pi):
/// 1 - x / (|x| + |y|) with the sign of y. (x, y) must not be zero.
double pseudo_angle(double x, double y) {
  return std::copysign(1.0 - x / (std::abs(x) + std::abs(y)), y);
}

}  // namespace

double OpenAngles::total_open() const {
  double sum = 0.0;
  for (int i = 0; i < count; ++i) sum += intervals[i].width();
  return sum;
}

const AngleInterval* OpenAngles::widest() const {
  const AngleInterval* best = nullptr;
  for (int i = 0; i < count; ++i) {
    if (!best || intervals[i].width() > best->width()) best = &intervals[i];
  }
  return best;
}

Vec2 target_point(const OpenAngles& angles, const Vec2& from, const Segment& target,
                  double relative) {
  const auto hit = line_intersection(from, unit_vector(angles.reference + relative), target.a,
                                     target.b - target.a);
  return hit ? *hit : from;
}

ViewCone::ViewCone(const Vec2& from, const Segment& target) : from_(from) {
  const Vec2 along = target.b - target.a;
  const double length = along.norm();
  if (!(length >= kMinLength)) return;  // also NaN
  normal_ = perpendicular(along) / length;
  depth_ = (target.a - from).dot(normal_);
  if (depth_ < 0.0) {
    normal_ = -normal_;
    depth_ = -depth_;
  }
  if (!(depth_ >= kMinLength)) return;  // also NaN
  const Vec2 da = target.a - from;
  const Vec2 db = target.b - from;
  const bool a_first = cross(da, db) >= 0.0;  // b is counter-clockwise of a
  end_lo_ = a_first ? target.a : target.b;
  end_hi_ = a_first ? target.b : target.a;
  edge_lo_ = (end_lo_ - from).normalized();
  edge_hi_ = (end_hi_ - from).normalized();
  valid_ = true;
}

bool ViewCone::may_block(const Vec2& center, double radius) const {
  if (!valid_) return false;
  const Vec2 d = center - from_;
  const double r = std::max(0.0, radius);
  // Wholly behind the target's line, or centred behind the point (a robot behind the ball,
  // even touching it, does not stand in a ball leaving it forwards).
  const double depth = d.dot(normal_);
  if (depth - r >= depth_ || depth <= 0.0) return false;
  // Outside the cone's half-planes by more than the radius: cannot touch it.
  return cross(edge_hi_, d) <= r && cross(edge_lo_, d) >= -r;
}

OpenAngles open_angles(const Vec2& from, const Segment& target, std::span<const Circle> obstacles) {
  OpenAngles out;
  const ViewCone cone(from, target);
  if (!cone.valid()) return out;
  const Vec2 to_middle = 0.5 * (target.a + target.b) - from;
  out.reference = angle_of(to_middle);
  const Vec2 ref = to_middle.normalized();
  const auto direction = [&ref](const Vec2& unit) {
    return Direction{pseudo_angle(ref.dot(unit), cross(ref, unit)), unit};
  };
  const auto angle = [&ref](const Direction& d) {
    return std::atan2(cross(ref, d.vector), ref.dot(d.vector));  // in (-pi/2, pi/2) in the cone
  };
  const Direction lo = direction(cone.clockwise_edge());
  const Direction hi = direction(cone.counter_clockwise_edge());
  out.visible = {angle(lo), angle(hi), cone.clockwise_end(), cone.counter_clockwise_end()};

  // A disc's cone splits in two when it wraps behind the point (both parts then touch the
  // target's ends, so the open intervals stay at most one more than the discs).
  std::array<Blocked, 2 * kMaxOpenAngleObstacles> blocked;
  int n_blocked = 0;
  const auto block = [&](const Direction& a, const Direction& b) {
    const Direction& from_dir = a.key > lo.key ? a : lo;
    const Direction& to_dir = b.key < hi.key ? b : hi;
    if (from_dir.key < to_dir.key) blocked[n_blocked++] = {from_dir, to_dir};
  };
  const std::size_t n =
      std::min(obstacles.size(), static_cast<std::size_t>(kMaxOpenAngleObstacles));
  for (std::size_t k = 0; k < n; ++k) {
    const Circle& c = obstacles[k];
    const double r = std::max(0.0, c.radius);
    if (!cone.may_block(c.center, r)) continue;
    const Vec2 d = c.center - from;
    const double distance = d.norm();
    if (distance <= r) return out;  // around the point: everything is blocked
    // The tangents: the centre's direction turned by -+asin(r / distance), without trigonometry.
    const Vec2 u = d / distance;
    const double s = r / distance;
    const double co = std::sqrt(1.0 - s * s);
    const Direction cw = direction(Vec2(u.x() * co + u.y() * s, -u.x() * s + u.y() * co));
    const Direction ccw = direction(Vec2(u.x() * co - u.y() * s, u.x() * s + u.y() * co));
    if (cw.key <= ccw.key) {
      block(cw, ccw);
    } else {
      // The cone wraps through the direction opposite the reference: two parts.
      block(cw, Direction{2.0, -ref});
      block(Direction{-2.0, -ref}, ccw);
    }
  }
  // Insertion sort by the clockwise edge (few entries; stable, so equal edges keep their order).
  for (int i = 1; i < n_blocked; ++i) {
    const Blocked b = blocked[i];
    int j = i - 1;
    for (; j >= 0 && blocked[j].from.key > b.from.key; --j) blocked[j + 1] = blocked[j];
    blocked[j + 1] = b;
  }
  // Where a direction from the point meets the target's line.
  const Vec2& a_end = cone.clockwise_end();
  const Vec2 along = cone.counter_clockwise_end() - a_end;
  const auto point_of = [&](const Direction& d) {
    const double denominator = cross(d.vector, along);
    if (denominator == 0.0) return from;
    return Vec2(from + (cross(a_end - from, along) / denominator) * d.vector);
  };
  const auto add_open = [&](const Direction& a, const Direction& b) {
    if (b.key <= a.key) return;
    AngleInterval& iv = out.intervals[out.count++];
    iv.from = a.key == lo.key ? out.visible.from : angle(a);
    iv.to = b.key == hi.key ? out.visible.to : angle(b);
    iv.from_point = a.key == lo.key ? out.visible.from_point : point_of(a);
    iv.to_point = b.key == hi.key ? out.visible.to_point : point_of(b);
  };
  Direction cursor = lo;
  for (int i = 0; i < n_blocked; ++i) {
    add_open(cursor, blocked[i].from);
    if (blocked[i].to.key > cursor.key) cursor = blocked[i].to;
  }
  add_open(cursor, hi);
  return out;
}

}  // namespace susano::ai
