// Plane geometry on Eigen vectors in the field frame: angles, segments, circles, and distance and
// intersection helpers. Pure functions; lengths in whatever unit the caller uses (metres in
// Susano).
#pragma once

#include <array>
#include <cstddef>
#include <numbers>
#include <optional>

#include <Eigen/Core>

namespace susano {

/// A point or a vector in the plane [m].
using Vec2 = Eigen::Vector2d;

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

// ---- angles [rad], counter-clockwise from +x -------------------------------------------------

/// `angle` [rad] wrapped into (-pi, pi]. A non-finite angle is returned unchanged.
double normalize_angle(double angle);
/// The signed smallest rotation [rad] from `from` to `to`, in (-pi, pi].
double angle_difference(double to, double from);
/// Degrees to radians.
constexpr double to_radians(double degrees) {
  return degrees * (kPi / 180.0);
}
/// Radians to degrees.
constexpr double to_degrees(double radians) {
  return radians * (180.0 / kPi);
}
/// The unit vector at `angle` [rad].
Vec2 unit_vector(double angle);
/// The direction [rad] of `v` in (-pi, pi]; 0 for the zero vector.
double angle_of(const Vec2& v);
/// `v` rotated counter-clockwise by `angle` [rad].
Vec2 rotate(const Vec2& v, double angle);
/// `v` rotated counter-clockwise by 90 degrees.
inline Vec2 perpendicular(const Vec2& v) {
  return {-v.y(), v.x()};
}
/// The z component of the 3D cross product a x b (positive when b is counter-clockwise of a).
inline double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}
/// True when both coordinates are finite (neither NaN nor infinite).
bool is_finite(const Vec2& v);

// ---- shapes -----------------------------------------------------------------------------------

/// The straight segment from `a` to `b`. A segment with a == b is a point.
struct Segment {
  Vec2 a = Vec2::Zero();  // [m] start
  Vec2 b = Vec2::Zero();  // [m] end

  /// Length [m].
  double length() const { return (b - a).norm(); }
  /// Unit vector from a to b; the zero vector when the segment is a point.
  Vec2 direction() const;
  /// The point a + t (b - a); t = 0 is a, t = 1 is b (not clamped).
  Vec2 point_at(double t) const { return a + t * (b - a); }
  /// The point of the segment closest to `p`.
  Vec2 closest_point(const Vec2& p) const;
  /// Distance [m] from `p` to the closest point of the segment.
  double distance_to(const Vec2& p) const { return (p - closest_point(p)).norm(); }
};

/// A circle (or the disc it bounds, for `contains`).
struct Circle {
  Vec2 center = Vec2::Zero();  // [m]
  double radius = 0.0;         // [m]

  /// True when `p` is inside the disc or on its boundary.
  bool contains(const Vec2& p) const { return (p - center).squaredNorm() <= radius * radius; }
};

/// An axis-aligned rectangle [min.x, max.x] x [min.y, max.y] (or the area it bounds), edges
/// included: the field, its playing area, defense areas and goals are Rects.
struct Rect {
  Vec2 min = Vec2::Zero();  // [m] corner with the smallest coordinates
  Vec2 max = Vec2::Zero();  // [m] corner with the largest coordinates

  /// The rectangle centred on `center` with half extents `half_x` and `half_y` [m].
  static Rect centered(const Vec2& center, double half_x, double half_y);
  /// The centre [m].
  Vec2 center() const { return (min + max) / 2.0; }
  /// The rectangle moved outwards by `margin` [m] on every side (square corners); a negative
  /// margin moves the sides inwards.
  Rect grown(double margin) const;
  /// True when `p` is inside or on the edge of the rectangle grown by `margin` [m]: for a
  /// positive margin within `margin` of it (Euclidean, so the corners are rounded), for a
  /// negative margin at least -margin inside it; that is, signed_distance(p) <= margin. False
  /// for a NaN point.
  bool contains(const Vec2& p, double margin = 0.0) const;
  /// Signed distance [m] from `p` to the rectangle: outside the Euclidean distance to it
  /// (positive), inside minus the distance to the nearest side (negative or 0).
  double signed_distance(const Vec2& p) const;
  /// The point of the rectangle shrunk by `margin` [m] (grown for a negative margin) closest to
  /// `p`: its coordinates clamped. Along an axis on which the shrunk rectangle is empty, the
  /// centre's coordinate.
  Vec2 clamp_inside(const Vec2& p, double margin = 0.0) const;
};

/// Zero, one or two intersection points, ordered along the line, segment or ray they lie on.
/// Iterable with range-for; no allocation.
struct Intersections {
  std::array<Vec2, 2> points = {Vec2::Zero(), Vec2::Zero()};
  std::size_t count = 0;  // how many of `points` are valid

  bool empty() const { return count == 0; }
  std::size_t size() const { return count; }
  const Vec2& operator[](std::size_t i) const { return points[i]; }
  const Vec2* begin() const { return points.data(); }
  const Vec2* end() const { return points.data() + count; }
};

// ---- distances and intersections ---------------------------------------------------------------

/// Distance [m] from `p` to the segment `s`.
double point_segment_distance(const Vec2& p, const Segment& s);
/// Distance [m] from `p` to the infinite line through `origin` along `direction`; the distance to
/// `origin` when `direction` is zero.
double point_line_distance(const Vec2& p, const Vec2& origin, const Vec2& direction);
/// The point where segments `s` and `t` meet (end points included), or nullopt. When they overlap
/// along a common line, the point of the overlap closest to s.a.
std::optional<Vec2> segment_intersection(const Segment& s, const Segment& t);
/// Where the infinite lines through `p` along `dp` and through `q` along `dq` cross, or nullopt
/// when they are parallel (or a direction is zero).
std::optional<Vec2> line_intersection(const Vec2& p, const Vec2& dp, const Vec2& q, const Vec2& dq);
/// Where the infinite line through `origin` along `direction` meets the circle, ordered along
/// `direction` (a tangent gives one point; a zero direction gives none).
Intersections line_circle_intersections(const Vec2& origin, const Vec2& direction,
                                        const Circle& circle);
/// Where the segment meets the circle's boundary, ordered from s.a to s.b.
Intersections segment_circle_intersections(const Segment& s, const Circle& circle);
/// The first point where the ray from `origin` along `direction` meets the segment, or nullopt.
/// When the ray runs along the segment, the overlap point closest to `origin`.
std::optional<Vec2> ray_segment_intersection(const Vec2& origin, const Vec2& direction,
                                             const Segment& s);

}  // namespace susano
