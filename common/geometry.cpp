// Plane geometry: closed-form distances and intersections with explicit tolerances.
#include "common/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace susano {

namespace {

/// Two points closer than this count as touching [m]: far below anything measurable on a field
/// (vision resolution is about 1 mm) and far above double rounding at field scale (about 1e-15 m).
constexpr double kLengthTolerance = 1e-9;
/// Directions whose angle has a sine below this are parallel.
constexpr double kParallelSine = 1e-12;

bool is_zero(const Vec2& v) {
  return v.squaredNorm() == 0.0;
}

/// Parameter along `direction` (in units of |direction|) of the projection of `p - origin`.
double project(const Vec2& p, const Vec2& origin, const Vec2& direction) {
  return (p - origin).dot(direction) / direction.squaredNorm();
}

bool parallel(const Vec2& u, const Vec2& v) {
  return std::abs(cross(u, v)) <= kParallelSine * u.norm() * v.norm();
}

/// The overlap of a collinear segment `t` with the set {origin + u d : lo <= u <= hi}: the
/// parameter of its start, or nullopt when there is no overlap. `t` must lie on the line.
std::optional<double> collinear_overlap_start(const Vec2& origin, const Vec2& d, double lo,
                                              double hi, const Segment& t) {
  const double ta = project(t.a, origin, d);
  const double tb = project(t.b, origin, d);
  const double tolerance = kLengthTolerance / d.norm();
  const double start = std::max(lo, std::min(ta, tb));
  const double end = std::min(hi, std::max(ta, tb));
  if (!(start <= end + tolerance)) return std::nullopt;  // no overlap (or NaN input)
  return start;
}

/// [rad] |angle| up to which normalize_angle subtracts a turn instead of calling
/// std::remainder: three half-turns, where the subtraction is still exact.
constexpr double kNormalizeFastRange = 3.0 * kPi;

}  // namespace

double normalize_angle(double angle) {
  // Within three half-turns of the interval one subtraction of a turn is exact (Sterbenz: both
  // operands within a factor of two), so the branches give exactly std::remainder's result,
  // at a fraction of its cost (angles in the AI are nearly always differences of two
  // normalized angles).
  if (angle > -kPi && angle <= kPi) return angle;
  if (angle > kPi && angle <= kNormalizeFastRange) {
    const double r = angle - kTwoPi;
    return r > kPi ? r - kTwoPi : r;
  }
  if (angle < -kPi && angle >= -kNormalizeFastRange) {
    const double r = angle + kTwoPi;
    if (r == 0.0) return -0.0;  // std::remainder's zero takes the sign of its argument
    return r <= -kPi ? r + kTwoPi : r;
  }
  if (!std::isfinite(angle)) return angle;
  // std::remainder gives [-pi, pi]; move -pi to +pi so the interval is (-pi, pi].
  double r = std::remainder(angle, kTwoPi);
  if (r <= -kPi) r += kTwoPi;
  return r;
}

double angle_difference(double to, double from) {
  return normalize_angle(to - from);
}

Vec2 unit_vector(double angle) {
  return {std::cos(angle), std::sin(angle)};
}

double angle_of(const Vec2& v) {
  if (is_zero(v)) return 0.0;
  return normalize_angle(std::atan2(v.y(), v.x()));
}

Vec2 rotate(const Vec2& v, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

bool is_finite(const Vec2& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}

Vec2 Segment::direction() const {
  const Vec2 d = b - a;
  const double n = d.norm();
  return n > 0.0 ? Vec2(d / n) : Vec2::Zero();
}

Vec2 Segment::closest_point(const Vec2& p) const {
  const Vec2 d = b - a;
  if (is_zero(d)) return a;
  return point_at(std::clamp(project(p, a, d), 0.0, 1.0));
}

Rect Rect::centered(const Vec2& center, double half_x, double half_y) {
  return {Vec2(center.x() - half_x, center.y() - half_y),
          Vec2(center.x() + half_x, center.y() + half_y)};
}

Rect Rect::grown(double margin) const {
  return {Vec2(min.x() - margin, min.y() - margin), Vec2(max.x() + margin, max.y() + margin)};
}

bool Rect::contains(const Vec2& p, double margin) const {
  // Every comparison is written so that NaN fails.
  if (margin <= 0.0) {
    return p.x() >= min.x() - margin && p.x() <= max.x() + margin && p.y() >= min.y() - margin &&
           p.y() <= max.y() + margin;
  }
  const double dx = std::max({min.x() - p.x(), 0.0, p.x() - max.x()});
  const double dy = std::max({min.y() - p.y(), 0.0, p.y() - max.y()});
  return dx * dx + dy * dy <= margin * margin;
}

double Rect::signed_distance(const Vec2& p) const {
  const double dx = std::max(min.x() - p.x(), p.x() - max.x());
  const double dy = std::max(min.y() - p.y(), p.y() - max.y());
  if (dx <= 0.0 && dy <= 0.0) return std::max(dx, dy);
  return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
}

Vec2 Rect::clamp_inside(const Vec2& p, double margin) const {
  const auto clamp_axis = [](double v, double lo, double hi) {
    return lo <= hi ? std::clamp(v, lo, hi) : (lo + hi) / 2.0;
  };
  return {clamp_axis(p.x(), min.x() + margin, max.x() - margin),
          clamp_axis(p.y(), min.y() + margin, max.y() - margin)};
}

double point_segment_distance(const Vec2& p, const Segment& s) {
  return s.distance_to(p);
}

double point_line_distance(const Vec2& p, const Vec2& origin, const Vec2& direction) {
  if (is_zero(direction)) return (p - origin).norm();
  return std::abs(cross(direction, p - origin)) / direction.norm();
}

std::optional<Vec2> segment_intersection(const Segment& s, const Segment& t) {
  const Vec2 r = s.b - s.a;
  const Vec2 q = t.b - t.a;
  if (is_zero(r)) {
    if (t.distance_to(s.a) <= kLengthTolerance) return s.a;
    return std::nullopt;
  }
  if (!is_zero(q) && !parallel(r, q)) {
    const double denom = cross(r, q);
    const Vec2 w = t.a - s.a;
    const double u = cross(w, q) / denom;  // along s
    const double v = cross(w, r) / denom;  // along t
    const double tol_u = kLengthTolerance / r.norm();
    const double tol_v = kLengthTolerance / q.norm();
    // Written so that NaN fails every test.
    if (!(u >= -tol_u && u <= 1.0 + tol_u && v >= -tol_v && v <= 1.0 + tol_v)) {
      return std::nullopt;
    }
    return s.point_at(std::clamp(u, 0.0, 1.0));
  }
  // Parallel, or t is a point: they meet only if t lies on s's line.
  if (!(point_line_distance(t.a, s.a, r) <= kLengthTolerance &&
        point_line_distance(t.b, s.a, r) <= kLengthTolerance)) {
    return std::nullopt;
  }
  const auto start = collinear_overlap_start(s.a, r, 0.0, 1.0, t);
  if (!start) return std::nullopt;
  return s.point_at(std::clamp(*start, 0.0, 1.0));
}

std::optional<Vec2> line_intersection(const Vec2& p, const Vec2& dp, const Vec2& q,
                                      const Vec2& dq) {
  if (is_zero(dp) || is_zero(dq) || parallel(dp, dq)) return std::nullopt;
  const double u = cross(q - p, dq) / cross(dp, dq);
  return Vec2(p + u * dp);
}

Intersections line_circle_intersections(const Vec2& origin, const Vec2& direction,
                                        const Circle& circle) {
  Intersections result;
  if (is_zero(direction) || !(circle.radius >= 0.0)) return result;
  const Vec2 d = direction.normalized();
  const double foot_s = (circle.center - origin).dot(d);  // [m] along d to the foot point
  const Vec2 foot = origin + foot_s * d;
  const double h2 = circle.radius * circle.radius - (foot - circle.center).squaredNorm();
  // (r + e)^2 - r^2: how far h2 may be off when the line misses the circle by e.
  const double tolerance =
      2.0 * circle.radius * kLengthTolerance + kLengthTolerance * kLengthTolerance;
  if (!(h2 >= -tolerance)) return result;  // misses (or NaN input)
  if (h2 <= tolerance) {
    result.points[0] = foot;
    result.count = 1;
    return result;
  }
  const double h = std::sqrt(h2);
  result.points[0] = origin + (foot_s - h) * d;
  result.points[1] = origin + (foot_s + h) * d;
  result.count = 2;
  return result;
}

Intersections segment_circle_intersections(const Segment& s, const Circle& circle) {
  Intersections result;
  const double length = s.length();
  if (length == 0.0) {
    if (circle.radius >= 0.0 &&
        std::abs((s.a - circle.center).norm() - circle.radius) <= kLengthTolerance) {
      result.points[0] = s.a;
      result.count = 1;
    }
    return result;
  }
  const Intersections on_line = line_circle_intersections(s.a, s.b - s.a, circle);
  const Vec2 d = (s.b - s.a) / length;
  for (const Vec2& p : on_line) {
    const double along = (p - s.a).dot(d);  // [m]
    if (along >= -kLengthTolerance && along <= length + kLengthTolerance) {
      result.points[result.count++] = s.point_at(std::clamp(along / length, 0.0, 1.0));
    }
  }
  return result;
}

std::optional<Vec2> ray_segment_intersection(const Vec2& origin, const Vec2& direction,
                                             const Segment& s) {
  if (is_zero(direction)) {
    if (s.distance_to(origin) <= kLengthTolerance) return origin;
    return std::nullopt;
  }
  const Vec2 q = s.b - s.a;
  if (!is_zero(q) && !parallel(direction, q)) {
    const double denom = cross(direction, q);
    const Vec2 w = s.a - origin;
    const double u = cross(w, q) / denom;          // along the ray
    const double v = cross(w, direction) / denom;  // along the segment
    const double tol_u = kLengthTolerance / direction.norm();
    const double tol_v = kLengthTolerance / q.norm();
    if (!(u >= -tol_u && v >= -tol_v && v <= 1.0 + tol_v)) return std::nullopt;
    return Vec2(origin + std::max(u, 0.0) * direction);
  }
  if (!(point_line_distance(s.a, origin, direction) <= kLengthTolerance &&
        point_line_distance(s.b, origin, direction) <= kLengthTolerance)) {
    return std::nullopt;
  }
  const auto start =
      collinear_overlap_start(origin, direction, 0.0, std::numeric_limits<double>::infinity(), s);
  if (!start) return std::nullopt;
  return Vec2(origin + std::max(*start, 0.0) * direction);
}

}  // namespace susano
