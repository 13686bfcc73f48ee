// Open angles of a target segment: a free goal, one obstacle in the middle, merged obstacles, an
// obstacle on the cone's edge, and the ones that must be ignored (behind, outside, around).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ai/evaluation/open_angles.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-9;
// A goal 2 m wide, 4 m ahead of the origin: seen within +-atan(1/4) = +-0.244979 rad.
const Segment kGoal{Vec2(4.0, -1.0), Vec2(4.0, 1.0)};
const double kHalf = std::atan(0.25);

TEST(OpenAngles, NothingInTheWay) {
  const OpenAngles a = open_angles(Vec2::Zero(), kGoal, {});
  ASSERT_EQ(a.count, 1);
  EXPECT_NEAR(a.reference, 0.0, kEps);
  EXPECT_NEAR(a.intervals[0].from, -kHalf, kEps);
  EXPECT_NEAR(a.intervals[0].to, kHalf, kEps);
  EXPECT_NEAR(a.total_open(), 2.0 * kHalf, kEps);
  EXPECT_NEAR(a.intervals[0].from_point.y(), -1.0, kEps);
  EXPECT_NEAR(a.intervals[0].to_point.y(), 1.0, kEps);
}

TEST(OpenAngles, OneObstacleSplitsTheGoal) {
  // A disc of 0.2 at 2 m blocks +-asin(0.1) = +-0.100167 rad, which meets the goal line at
  // y = +-4 tan(0.100167) = +-0.402015.
  const std::vector<Circle> obstacles = {{Vec2(2.0, 0.0), 0.2}};
  const OpenAngles a = open_angles(Vec2::Zero(), kGoal, obstacles);
  ASSERT_EQ(a.count, 2);
  const double b = std::asin(0.1);
  EXPECT_NEAR(a.intervals[0].from, -kHalf, kEps);
  EXPECT_NEAR(a.intervals[0].to, -b, kEps);
  EXPECT_NEAR(a.intervals[1].from, b, kEps);
  EXPECT_NEAR(a.intervals[1].to, kHalf, kEps);
  EXPECT_NEAR(a.intervals[0].to_point.y(), -4.0 * std::tan(b), kEps);
  EXPECT_NEAR(a.intervals[0].to_point.x(), 4.0, kEps);
  // Equal widths: the first (clockwise) one is the widest.
  EXPECT_EQ(a.widest(), &a.intervals[0]);
  EXPECT_NEAR(target_point(a, Vec2::Zero(), kGoal, a.widest()->middle()).y(),
              4.0 * std::tan(-0.5 * (kHalf + b)), kEps);
}

TEST(OpenAngles, OverlappingObstaclesMerge) {
  // Discs of 0.2 at (2, +-0.1): each at +-atan(0.05) with half width asin(0.2 / 2.002498);
  // together they block [-0.150000, 0.150000].
  const std::vector<Circle> obstacles = {{Vec2(2.0, 0.1), 0.2}, {Vec2(2.0, -0.1), 0.2}};
  const OpenAngles a = open_angles(Vec2::Zero(), kGoal, obstacles);
  ASSERT_EQ(a.count, 2);
  const double edge = std::atan(0.05) + std::asin(0.2 / std::hypot(2.0, 0.1));
  EXPECT_NEAR(a.intervals[0].to, -edge, kEps);
  EXPECT_NEAR(a.intervals[1].from, edge, kEps);
  EXPECT_NEAR(a.total_open(), 2.0 * (kHalf - edge), kEps);
}

TEST(OpenAngles, ObstacleOnTheEdgeIsCut) {
  // A disc of 0.1 at (3, 0.75) sits on the left edge (0.75 / 3 = 1 / 4): it blocks from
  // atan(0.25) - asin(0.1 / 3.092329) to the edge.
  const std::vector<Circle> obstacles = {{Vec2(3.0, 0.75), 0.1}};
  const OpenAngles a = open_angles(Vec2::Zero(), kGoal, obstacles);
  ASSERT_EQ(a.count, 1);
  EXPECT_NEAR(a.intervals[0].from, -kHalf, kEps);
  EXPECT_NEAR(a.intervals[0].to, kHalf - std::asin(0.1 / std::hypot(3.0, 0.75)), kEps);
}

TEST(OpenAngles, IgnoredObstacles) {
  const std::vector<Circle> obstacles = {
      {Vec2(5.0, 0.0), 0.2},    // behind the goal line
      {Vec2(-1.0, 0.0), 0.2},   // behind the point
      {Vec2(-0.05, 0.0), 0.1},  // around the point, but centred behind it
      {Vec2(2.0, 2.0), 0.2},    // outside the cone
      {Vec2(4.1, 0.5), 0.05}};  // wholly behind the line, inside the cone
  const OpenAngles a = open_angles(Vec2::Zero(), kGoal, obstacles);
  ASSERT_EQ(a.count, 1);
  EXPECT_NEAR(a.total_open(), 2.0 * kHalf, kEps);
}

TEST(OpenAngles, ObstacleAroundThePointBlocksAll) {
  const std::vector<Circle> obstacles = {{Vec2(0.05, 0.0), 0.1}};
  EXPECT_EQ(open_angles(Vec2::Zero(), kGoal, obstacles).count, 0);
  EXPECT_EQ(open_angles(Vec2::Zero(), kGoal, obstacles).widest(), nullptr);
}

TEST(OpenAngles, NothingVisibleFromTheLineOrOfAPoint) {
  EXPECT_EQ(open_angles(Vec2(4.0, 3.0), kGoal, {}).count, 0);
  EXPECT_EQ(open_angles(Vec2::Zero(), Segment{Vec2(4.0, 0.0), Vec2(4.0, 0.0)}, {}).count, 0);
}

TEST(OpenAngles, NonFiniteInputSeesNothing) {
  const double nan = std::nan("");
  EXPECT_EQ(open_angles(Vec2(nan, 0.0), kGoal, {}).count, 0);
  const std::vector<Circle> obstacles = {{Vec2(nan, 0.0), 0.2}};
  EXPECT_EQ(open_angles(Vec2::Zero(), kGoal, obstacles).count, 1);  // a NaN disc blocks nothing
}

TEST(OpenAngles, TargetBehindTheViewerAtMinusX) {
  // Our own goal seen from the field: the reference is pi, the angles stay relative to it.
  const Segment own{Vec2(-4.5, 0.5), Vec2(-4.5, -0.5)};
  const OpenAngles a = open_angles(Vec2(-2.5, 0.0), own, {});
  ASSERT_EQ(a.count, 1);
  EXPECT_NEAR(std::abs(a.reference), kPi, kEps);
  EXPECT_NEAR(a.intervals[0].width(), 2.0 * std::atan(0.25), kEps);
  EXPECT_NEAR(a.intervals[0].from_point.y(), 0.5, kEps);  // clockwise edge: +y, seen facing -x
}

}  // namespace
}  // namespace susano::ai
