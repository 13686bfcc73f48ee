// Tests of common/geometry: angles, segments, circles, distances and intersections.
#include "common/geometry.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace susano {
namespace {

constexpr double kEps = 1e-12;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

void expect_near(const Vec2& actual, const Vec2& expected, double tolerance = kEps) {
  EXPECT_NEAR(actual.x(), expected.x(), tolerance);
  EXPECT_NEAR(actual.y(), expected.y(), tolerance);
}

TEST(Angles, NormalizeIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(normalize_angle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(normalize_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(normalize_angle(-kPi), kPi);  // -pi is outside (-pi, pi]
  EXPECT_DOUBLE_EQ(normalize_angle(3.0 * kPi), kPi);
  EXPECT_NEAR(normalize_angle(kTwoPi + 0.5), 0.5, kEps);
  EXPECT_NEAR(normalize_angle(-kTwoPi - 0.5), -0.5, kEps);
  EXPECT_NEAR(normalize_angle(1.5 * kPi), -0.5 * kPi, kEps);
  EXPECT_NEAR(normalize_angle(100.0), 100.0 - 32.0 * kPi, 1e-12);  // 100 rad = 15.9 turns
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double n = normalize_angle(a);
    EXPECT_GT(n, -kPi);
    EXPECT_LE(n, kPi);
    EXPECT_NEAR(std::cos(n), std::cos(a), 1e-12);
    EXPECT_NEAR(std::sin(n), std::sin(a), 1e-12);
  }
  EXPECT_TRUE(std::isnan(normalize_angle(kNaN)));
}

TEST(Angles, NormalizeIsBitIdenticalToRemainder) {
  // The fast path near the interval must not change a single result (matches hash them).
  const auto reference = [](double a) {
    double r = std::remainder(a, kTwoPi);
    if (r <= -kPi) r += kTwoPi;
    return r;
  };
  const double specials[] = {kPi,
                             -kPi,
                             3.0 * kPi,
                             -3.0 * kPi,
                             kTwoPi,
                             -kTwoPi,
                             -0.0,
                             0.0,
                             std::nextafter(kPi, 10.0),
                             std::nextafter(-kPi, -10.0),
                             std::nextafter(3.0 * kPi, 0.0),
                             std::nextafter(3.0 * kPi, 10.0),
                             std::nextafter(-3.0 * kPi, 0.0),
                             std::nextafter(-3.0 * kPi, -10.0)};
  for (double a : specials) {
    EXPECT_EQ(normalize_angle(a), reference(a)) << a;
    EXPECT_EQ(std::signbit(normalize_angle(a)), std::signbit(reference(a))) << a;
  }
  for (double a = -12.0; a < 12.0; a += 1.0e-4) EXPECT_EQ(normalize_angle(a), reference(a)) << a;
}

TEST(Angles, DifferenceIsShortestSignedRotation) {
  EXPECT_NEAR(angle_difference(0.1, -0.1), 0.2, kEps);
  EXPECT_NEAR(angle_difference(-0.1, 0.1), -0.2, kEps);
  // From 170 to -170 degrees is +20 degrees across the +-pi seam.
  EXPECT_NEAR(angle_difference(to_radians(-170.0), to_radians(170.0)), to_radians(20.0), kEps);
  EXPECT_NEAR(angle_difference(to_radians(170.0), to_radians(-170.0)), to_radians(-20.0), kEps);
}

TEST(Angles, Conversions) {
  EXPECT_DOUBLE_EQ(to_radians(180.0), kPi);
  EXPECT_DOUBLE_EQ(to_degrees(kPi / 2.0), 90.0);
  static_assert(to_radians(0.0) == 0.0);
  EXPECT_NEAR(to_degrees(to_radians(37.5)), 37.5, kEps);
}

TEST(Angles, UnitVectorAngleOfAndRotate) {
  expect_near(unit_vector(0.0), {1.0, 0.0});
  expect_near(unit_vector(kPi / 2.0), {0.0, 1.0});
  EXPECT_NEAR(unit_vector(1.234).norm(), 1.0, kEps);
  EXPECT_NEAR(angle_of({0.0, 2.0}), kPi / 2.0, kEps);
  EXPECT_NEAR(angle_of({-1.0, 0.0}), kPi, kEps);
  EXPECT_NEAR(angle_of({-1.0, -1.0}), -0.75 * kPi, kEps);
  EXPECT_DOUBLE_EQ(angle_of(Vec2::Zero()), 0.0);
  EXPECT_NEAR(angle_of(unit_vector(2.5)), 2.5, kEps);
  expect_near(rotate({1.0, 0.0}, kPi / 2.0), {0.0, 1.0});
  expect_near(rotate({2.0, 1.0}, kPi), {-2.0, -1.0});
  expect_near(perpendicular({2.0, 1.0}), {-1.0, 2.0});
  EXPECT_DOUBLE_EQ(cross({1.0, 0.0}, {0.0, 1.0}), 1.0);
  EXPECT_DOUBLE_EQ(cross({0.0, 1.0}, {1.0, 0.0}), -1.0);
}

TEST(Vec2Helpers, IsFinite) {
  EXPECT_TRUE(is_finite({1.0, -2.0}));
  EXPECT_FALSE(is_finite({kNaN, 0.0}));
  EXPECT_FALSE(is_finite({0.0, kInf}));
  EXPECT_FALSE(is_finite({-kInf, 0.0}));
}

TEST(SegmentTest, LengthDirectionPointAt) {
  const Segment s{{1.0, 1.0}, {4.0, 5.0}};  // 3-4-5 triangle
  EXPECT_DOUBLE_EQ(s.length(), 5.0);
  expect_near(s.direction(), {0.6, 0.8});
  expect_near(s.point_at(0.0), s.a);
  expect_near(s.point_at(1.0), s.b);
  expect_near(s.point_at(0.5), {2.5, 3.0});
  expect_near(s.point_at(2.0), {7.0, 9.0});  // not clamped
  const Segment point{{2.0, 3.0}, {2.0, 3.0}};
  EXPECT_DOUBLE_EQ(point.length(), 0.0);
  expect_near(point.direction(), Vec2::Zero());
}

TEST(SegmentTest, ClosestPointAndDistance) {
  const Segment s{{0.0, 0.0}, {4.0, 0.0}};
  expect_near(s.closest_point({2.0, 3.0}), {2.0, 0.0});
  expect_near(s.closest_point({-1.0, 1.0}), {0.0, 0.0});
  expect_near(s.closest_point({7.0, -4.0}), {4.0, 0.0});
  EXPECT_DOUBLE_EQ(s.distance_to({2.0, 3.0}), 3.0);
  EXPECT_DOUBLE_EQ(s.distance_to({7.0, -4.0}), 5.0);  // to b: 3-4-5
  EXPECT_DOUBLE_EQ(point_segment_distance({-3.0, 4.0}, s), 5.0);
  EXPECT_DOUBLE_EQ(point_segment_distance({1.0, 0.0}, s), 0.0);
  const Segment point{{1.0, 1.0}, {1.0, 1.0}};
  EXPECT_DOUBLE_EQ(point_segment_distance({4.0, 5.0}, point), 5.0);
}

TEST(Distances, PointLine) {
  EXPECT_DOUBLE_EQ(point_line_distance({5.0, 2.0}, {0.0, 0.0}, {1.0, 0.0}), 2.0);
  EXPECT_DOUBLE_EQ(point_line_distance({-5.0, -2.0}, {0.0, 0.0}, {3.0, 0.0}), 2.0);
  EXPECT_DOUBLE_EQ(point_line_distance({3.0, 4.0}, {0.0, 0.0}, Vec2::Zero()), 5.0);
}

TEST(CircleTest, Contains) {
  const Circle c{{1.0, 1.0}, 2.0};
  EXPECT_TRUE(c.contains({1.0, 1.0}));
  EXPECT_TRUE(c.contains({3.0, 1.0}));  // boundary
  EXPECT_FALSE(c.contains({3.0, 1.1}));
  EXPECT_FALSE(c.contains({kNaN, 1.0}));
}

TEST(RectTest, CenteredGrownAndCentre) {
  const Rect r = Rect::centered({1.0, -1.0}, 2.0, 0.5);
  EXPECT_EQ(r.min, Vec2(-1.0, -1.5));
  EXPECT_EQ(r.max, Vec2(3.0, -0.5));
  EXPECT_EQ(r.center(), Vec2(1.0, -1.0));
  const Rect g = r.grown(0.5);
  EXPECT_EQ(g.min, Vec2(-1.5, -2.0));
  EXPECT_EQ(g.max, Vec2(3.5, 0.0));
  EXPECT_EQ(r.grown(-0.25).max, Vec2(2.75, -0.75));
}

TEST(RectTest, ContainsWithMargins) {
  const Rect r{{0.0, 0.0}, {4.0, 2.0}};
  EXPECT_TRUE(r.contains({2.0, 1.0}));
  EXPECT_TRUE(r.contains({4.0, 2.0}));  // edges belong to it
  EXPECT_FALSE(r.contains({4.0 + 1e-12, 1.0}));
  // A positive margin grows it with rounded corners: within 0.5 of the corner (4, 2).
  EXPECT_TRUE(r.contains({4.3, 2.3}, 0.5));   // 0.424 from the corner
  EXPECT_FALSE(r.contains({4.4, 2.4}, 0.5));  // 0.566 from the corner
  EXPECT_TRUE(r.contains({4.5, 1.0}, 0.5));   // straight out from a side
  // A negative margin: at least that far inside.
  EXPECT_TRUE(r.contains({1.0, 1.0}, -0.5));
  EXPECT_FALSE(r.contains({0.4, 1.0}, -0.5));
  EXPECT_FALSE(r.contains({kNaN, 1.0}));
  EXPECT_FALSE(r.contains({kNaN, 1.0}, 0.5));
}

TEST(RectTest, SignedDistanceIsNegativeInside) {
  const Rect r{{0.0, 0.0}, {4.0, 2.0}};
  EXPECT_DOUBLE_EQ(r.signed_distance({2.0, 1.0}), -1.0);  // nearest side y = 0 or y = 2
  EXPECT_DOUBLE_EQ(r.signed_distance({3.5, 1.0}), -0.5);
  EXPECT_DOUBLE_EQ(r.signed_distance({4.0, 1.0}), 0.0);
  EXPECT_DOUBLE_EQ(r.signed_distance({5.0, 1.0}), 1.0);
  EXPECT_DOUBLE_EQ(r.signed_distance({7.0, 6.0}), 5.0);  // hypot(3, 4) from the corner
  // contains(p, m) is signed_distance(p) <= m.
  for (const Vec2& p : {Vec2(4.3, 2.3), Vec2(4.4, 2.4), Vec2(0.4, 1.0), Vec2(-0.2, -0.1)}) {
    for (const double m : {-0.5, 0.0, 0.5}) {
      EXPECT_EQ(r.contains(p, m), r.signed_distance(p) <= m) << p.transpose() << " " << m;
    }
  }
}

TEST(RectTest, ClampInside) {
  const Rect r{{0.0, 0.0}, {4.0, 2.0}};
  EXPECT_EQ(r.clamp_inside({5.0, -1.0}), Vec2(4.0, 0.0));
  EXPECT_EQ(r.clamp_inside({1.0, 1.0}), Vec2(1.0, 1.0));
  EXPECT_EQ(r.clamp_inside({5.0, 3.0}, 0.5), Vec2(3.5, 1.5));
  EXPECT_EQ(r.clamp_inside({5.0, 3.0}, -0.5), Vec2(4.5, 2.5));
  // Shrunk to nothing along y (and x): the centre's coordinate.
  EXPECT_EQ(r.clamp_inside({5.0, 3.0}, 1.5), Vec2(2.5, 1.0));
  EXPECT_EQ(r.clamp_inside({5.0, 3.0}, 3.0), Vec2(2.0, 1.0));
}

TEST(SegmentIntersection, Crossing) {
  const auto p = segment_intersection({{0.0, 0.0}, {2.0, 2.0}}, {{0.0, 2.0}, {2.0, 0.0}});
  ASSERT_TRUE(p);
  expect_near(*p, {1.0, 1.0});
}

TEST(SegmentIntersection, MissingAndTouching) {
  // The lines cross at (3, 3), outside the first segment.
  EXPECT_FALSE(segment_intersection({{0.0, 0.0}, {2.0, 2.0}}, {{0.0, 6.0}, {6.0, 0.0}}));
  // End point on the other segment (a T): counts.
  const auto t = segment_intersection({{0.0, 0.0}, {2.0, 0.0}}, {{1.0, 0.0}, {1.0, 5.0}});
  ASSERT_TRUE(t);
  expect_near(*t, {1.0, 0.0});
  // Shared end point.
  const auto e = segment_intersection({{0.0, 0.0}, {1.0, 1.0}}, {{1.0, 1.0}, {2.0, 0.0}});
  ASSERT_TRUE(e);
  expect_near(*e, {1.0, 1.0});
}

TEST(SegmentIntersection, ParallelAndCollinear) {
  EXPECT_FALSE(segment_intersection({{0.0, 0.0}, {2.0, 0.0}}, {{0.0, 1.0}, {2.0, 1.0}}));
  // Collinear, disjoint.
  EXPECT_FALSE(segment_intersection({{0.0, 0.0}, {1.0, 0.0}}, {{2.0, 0.0}, {3.0, 0.0}}));
  // Collinear, overlapping: the overlap point closest to s.a.
  const auto o = segment_intersection({{0.0, 0.0}, {4.0, 0.0}}, {{3.0, 0.0}, {1.0, 0.0}});
  ASSERT_TRUE(o);
  expect_near(*o, {1.0, 0.0});
  const auto r = segment_intersection({{4.0, 0.0}, {0.0, 0.0}}, {{1.0, 0.0}, {3.0, 0.0}});
  ASSERT_TRUE(r);
  expect_near(*r, {3.0, 0.0});
  // Overlap starting at s.a.
  const auto inside = segment_intersection({{1.0, 0.0}, {2.0, 0.0}}, {{0.0, 0.0}, {4.0, 0.0}});
  ASSERT_TRUE(inside);
  expect_near(*inside, {1.0, 0.0});
}

TEST(SegmentIntersection, DegenerateSegments) {
  const auto on = segment_intersection({{1.0, 0.0}, {1.0, 0.0}}, {{0.0, 0.0}, {2.0, 0.0}});
  ASSERT_TRUE(on);
  expect_near(*on, {1.0, 0.0});
  EXPECT_FALSE(segment_intersection({{1.0, 1.0}, {1.0, 1.0}}, {{0.0, 0.0}, {2.0, 0.0}}));
  const auto other = segment_intersection({{0.0, 0.0}, {2.0, 0.0}}, {{1.5, 0.0}, {1.5, 0.0}});
  ASSERT_TRUE(other);
  expect_near(*other, {1.5, 0.0});
}

TEST(LineIntersection, CrossingAndParallel) {
  const auto p = line_intersection({0.0, 0.0}, {1.0, 0.0}, {5.0, -3.0}, {0.0, 2.0});
  ASSERT_TRUE(p);
  expect_near(*p, {5.0, 0.0});
  EXPECT_FALSE(line_intersection({0.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}, {2.0, 2.0}));
  EXPECT_FALSE(line_intersection({0.0, 0.0}, Vec2::Zero(), {0.0, 1.0}, {1.0, 0.0}));
}

TEST(CircleIntersection, LineThroughCircle) {
  const Circle c{{0.0, 0.0}, 5.0};
  // Horizontal line y = 3 meets x^2 + 9 = 25 at x = -4 and 4.
  const Intersections two = line_circle_intersections({-10.0, 3.0}, {1.0, 0.0}, c);
  ASSERT_EQ(two.size(), 2u);
  expect_near(two[0], {-4.0, 3.0});
  expect_near(two[1], {4.0, 3.0});
  // The same line walked the other way gives the other order.
  const Intersections back = line_circle_intersections({10.0, 3.0}, {-2.0, 0.0}, c);
  ASSERT_EQ(back.size(), 2u);
  expect_near(back[0], {4.0, 3.0});
  // Tangent: one point.
  const Intersections tangent = line_circle_intersections({0.0, 5.0}, {1.0, 0.0}, c);
  ASSERT_EQ(tangent.size(), 1u);
  expect_near(tangent[0], {0.0, 5.0});
  EXPECT_TRUE(line_circle_intersections({0.0, 5.1}, {1.0, 0.0}, c).empty());
  EXPECT_TRUE(line_circle_intersections({0.0, 0.0}, Vec2::Zero(), c).empty());
  EXPECT_TRUE(line_circle_intersections({0.0, 0.0}, {1.0, 0.0}, {{0.0, 0.0}, -1.0}).empty());
  int n = 0;
  for (const Vec2& p : two) {
    EXPECT_NEAR(p.norm(), 5.0, kEps);
    ++n;
  }
  EXPECT_EQ(n, 2);
}

TEST(CircleIntersection, Segment) {
  const Circle c{{0.0, 0.0}, 5.0};
  // From inside to outside: one crossing at (4, 3).
  const Intersections out = segment_circle_intersections({{0.0, 3.0}, {10.0, 3.0}}, c);
  ASSERT_EQ(out.size(), 1u);
  expect_near(out[0], {4.0, 3.0});
  // Through: two, ordered from a to b.
  const Intersections through = segment_circle_intersections({{6.0, 3.0}, {-6.0, 3.0}}, c);
  ASSERT_EQ(through.size(), 2u);
  expect_near(through[0], {4.0, 3.0});
  expect_near(through[1], {-4.0, 3.0});
  // Entirely inside or outside: none.
  EXPECT_TRUE(segment_circle_intersections({{-1.0, 0.0}, {1.0, 0.0}}, c).empty());
  EXPECT_TRUE(segment_circle_intersections({{6.0, 0.0}, {8.0, 0.0}}, c).empty());
  // Ending exactly on the circle.
  const Intersections touch = segment_circle_intersections({{0.0, 3.0}, {4.0, 3.0}}, c);
  ASSERT_EQ(touch.size(), 1u);
  expect_near(touch[0], {4.0, 3.0});
  // A point segment on the boundary.
  EXPECT_EQ(segment_circle_intersections({{3.0, 4.0}, {3.0, 4.0}}, c).size(), 1u);
  EXPECT_TRUE(segment_circle_intersections({{3.0, 3.0}, {3.0, 3.0}}, c).empty());
}

TEST(RaySegmentIntersection, HitsMissesAndBehind) {
  const Segment wall{{3.0, -1.0}, {3.0, 1.0}};
  const auto hit = ray_segment_intersection({0.0, 0.0}, {1.0, 0.0}, wall);
  ASSERT_TRUE(hit);
  expect_near(*hit, {3.0, 0.0});
  // Direction length does not matter.
  const auto hit2 = ray_segment_intersection({0.0, 0.0}, {0.01, 0.0}, wall);
  ASSERT_TRUE(hit2);
  expect_near(*hit2, {3.0, 0.0});
  // Segment behind the origin.
  EXPECT_FALSE(ray_segment_intersection({0.0, 0.0}, {-1.0, 0.0}, wall));
  // Aimed past the end (the line crosses x = 3 at y = 1.5).
  EXPECT_FALSE(ray_segment_intersection({0.0, 0.0}, {2.0, 1.0}, wall));
  // Through the end point (y = 1 at x = 3).
  const auto corner = ray_segment_intersection({0.0, 0.0}, {3.0, 1.0}, wall);
  ASSERT_TRUE(corner);
  expect_near(*corner, {3.0, 1.0});
}

TEST(RaySegmentIntersection, AlongTheSegment) {
  const Segment s{{2.0, 0.0}, {5.0, 0.0}};
  const auto ahead = ray_segment_intersection({0.0, 0.0}, {1.0, 0.0}, s);
  ASSERT_TRUE(ahead);
  expect_near(*ahead, {2.0, 0.0});
  const auto from_inside = ray_segment_intersection({3.0, 0.0}, {1.0, 0.0}, s);
  ASSERT_TRUE(from_inside);
  expect_near(*from_inside, {3.0, 0.0});
  EXPECT_FALSE(ray_segment_intersection({6.0, 0.0}, {1.0, 0.0}, s));
  EXPECT_FALSE(ray_segment_intersection({0.0, 1.0}, {1.0, 0.0}, s));  // parallel, offset
  // Zero direction: only the origin itself can be on the segment.
  EXPECT_TRUE(ray_segment_intersection({3.0, 0.0}, Vec2::Zero(), s));
  EXPECT_FALSE(ray_segment_intersection({0.0, 0.0}, Vec2::Zero(), s));
}

TEST(Intersections, NaNInputsGiveNoPoints) {
  const Vec2 nan(kNaN, 0.0);
  EXPECT_FALSE(segment_intersection({nan, {1.0, 1.0}}, {{0.0, 1.0}, {1.0, 0.0}}));
  EXPECT_TRUE(segment_circle_intersections({nan, {1.0, 1.0}}, {{0.0, 0.0}, 1.0}).empty());
  EXPECT_FALSE(ray_segment_intersection(nan, {1.0, 0.0}, {{3.0, -1.0}, {3.0, 1.0}}));
}

}  // namespace
}  // namespace susano
