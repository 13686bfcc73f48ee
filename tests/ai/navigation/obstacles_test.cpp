// Obstacles: the signed distance of every shape, pushing a point out, and the collision check
// (hand-computed collision times, the continuous check between samples, leaving an obstacle the
// path starts in, relevance) against a brute-force reference without the broad phase.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ai/navigation/obstacles.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-9;

/// 0.05 s to 1 s, then 0.1 s to 4 s: the planner's default grid.
CollisionGrid default_grid() {
  CollisionGrid g;
  g.fine_step = 0.05;
  g.fine_count = 21;
  g.coarse_step = 0.1;
  g.count = 51;
  return g;
}

/// A path at constant velocity from `p` sampled on `grid`.
std::vector<Vec2> straight(const CollisionGrid& grid, const Vec2& p, const Vec2& v) {
  std::vector<Vec2> s;
  for (int k = 0; k < grid.count; ++k) s.push_back(p + v * grid.time(k));
  return s;
}

TEST(CollisionGrid, FineThenCoarse) {
  const CollisionGrid g = default_grid();
  EXPECT_NEAR(g.time(0), 0.0, kEps);
  EXPECT_NEAR(g.time(20), 1.0, kEps);
  EXPECT_NEAR(g.time(21), 1.1, kEps);
  EXPECT_NEAR(g.horizon(), 4.0, kEps);
  EXPECT_EQ(g.index_at(0.52), 10);
  EXPECT_EQ(g.index_at(2.04), 30);
  EXPECT_EQ(g.index_at(99.0), 50);
  EXPECT_EQ(g.index_at(-1.0), 0);
}

TEST(Obstacles, SignedDistances) {
  const CollisionGrid g = default_grid();
  // A robot at (1, 0) moving at 1 m/s along x for 0.5 s, kept 0.2 m away, growing 0.1 m/s.
  const Obstacle m = make_moving_circle(ObstacleSource::kTheirRobot, 3, Vec2(1.0, 0.0),
                                        Vec2(1.0, 0.0), 0.2, 0.5, 0.1, g);
  // At 0.3 s: centre (1.3, 0), clearance 0.23.
  EXPECT_NEAR(obstacle_distance(m, Vec2(1.3, 0.5), 6, g), 0.5 - 0.23, kEps);
  // At 1.5 s it stands at (1.5, 0), clearance 0.35.
  EXPECT_NEAR(obstacle_distance(m, Vec2(1.5, 1.0), g.index_at(1.5), g), 1.0 - 0.35, kEps);
  EXPECT_TRUE(circle_centre(m, 40, g).isApprox(Vec2(1.5, 0.0)));
  // The same robot with its uncertainty growing for 1 s only: 0.3 m from 1 s on, also at 4 s.
  const Obstacle capped = make_moving_circle(ObstacleSource::kTheirRobot, 3, Vec2(1.0, 0.0),
                                             Vec2(1.0, 0.0), 0.2, 0.5, 0.1, g, 1.0);
  EXPECT_NEAR(obstacle_distance(capped, Vec2(1.3, 0.5), 6, g), 0.5 - 0.23, kEps);
  EXPECT_NEAR(obstacle_distance(capped, Vec2(1.5, 1.0), g.index_at(1.5), g), 1.0 - 0.3, kEps);
  EXPECT_NEAR(obstacle_distance(capped, Vec2(1.5, 1.0), g.count - 1, g), 1.0 - 0.3, kEps);

  const Obstacle r =
      make_rectangle(ObstacleSource::kOwnDefenseArea, {Vec2(0.0, 0.0), Vec2(1.0, 1.0)}, 0.1);
  EXPECT_NEAR(obstacle_distance(r, Vec2(2.0, 0.5), 0, g), 0.9, kEps);
  EXPECT_NEAR(obstacle_distance(r, Vec2(0.5, 0.5), 0, g), -0.6, kEps);
  EXPECT_NEAR(obstacle_distance(r, Vec2(2.0, 2.0), 0, g), std::sqrt(2.0) - 0.1, kEps);

  const Obstacle out = make_outside_rectangle(ObstacleSource::kFieldBoundary,
                                              {Vec2(-1.0, -1.0), Vec2(1.0, 1.0)}, 0.1);
  EXPECT_NEAR(obstacle_distance(out, Vec2(0.0, 0.0), 0, g), 0.9, kEps);
  EXPECT_NEAR(obstacle_distance(out, Vec2(1.5, 0.0), 0, g), -0.6, kEps);

  const Obstacle st =
      make_stadium(ObstacleSource::kKeepOffSegment, Segment{Vec2(0, 0), Vec2(2, 0)}, 0.5);
  EXPECT_NEAR(obstacle_distance(st, Vec2(1.0, 1.0), 0, g), 0.5, kEps);
  EXPECT_NEAR(obstacle_distance(st, Vec2(3.0, 0.0), 0, g), 0.5, kEps);

  // x > 0 forbidden for a robot side 0.1 from it.
  const Obstacle h = make_half_plane(ObstacleSource::kHalfPlane, Vec2(2.0, 0.0), 0.0, 0.1);
  EXPECT_NEAR(obstacle_distance(h, Vec2(-1.0, 5.0), 0, g), 0.9, kEps);
  EXPECT_NEAR(obstacle_distance(h, Vec2(0.05, 0.0), 0, g), -0.15, kEps);
}

TEST(Obstacles, PushOut) {
  const CollisionGrid g = default_grid();
  const Obstacle c = make_moving_circle(ObstacleSource::kBallZone, 0, Vec2(0.0, 0.0), Vec2::Zero(),
                                        0.64, 0.5, 0.0, g);
  EXPECT_TRUE(push_out(c, Vec2(0.3, 0.0), 0, g, 0.01).isApprox(Vec2(0.65, 0.0)));
  EXPECT_TRUE(push_out(c, Vec2(2.0, 0.0), 0, g, 0.01).isApprox(Vec2(2.0, 0.0)));
  const Obstacle r =
      make_rectangle(ObstacleSource::kOpponentDefenseArea, {Vec2(4.0, -1.0), Vec2(5.0, 1.0)}, 0.3);
  // Inside: out through the nearest side, the left one (0.2 from it), to 0.3 beyond it.
  EXPECT_TRUE(push_out(r, Vec2(4.2, 0.5), 0, g, 0.0).isApprox(Vec2(3.7, 0.5)));
  // Close outside: straight away from the rectangle.
  EXPECT_TRUE(push_out(r, Vec2(3.9, 0.0), 0, g, 0.0).isApprox(Vec2(3.7, 0.0)));
  const Obstacle out = make_outside_rectangle(ObstacleSource::kFieldBoundary,
                                              {Vec2(-6.0, -4.5), Vec2(6.0, 4.5)}, 0.1);
  EXPECT_TRUE(push_out(out, Vec2(7.0, 5.0), 0, g, 0.0).isApprox(Vec2(5.9, 4.4)));
  const Obstacle h = make_half_plane(ObstacleSource::kHalfPlane, Vec2(1.0, 0.0), 0.0, 0.1);
  EXPECT_TRUE(push_out(h, Vec2(0.5, 2.0), 0, g, 0.0).isApprox(Vec2(-0.1, 2.0)));
  const Obstacle st =
      make_stadium(ObstacleSource::kKeepOffSegment, Segment{Vec2(0, 0), Vec2(2, 0)}, 0.5);
  EXPECT_TRUE(push_out(st, Vec2(1.0, 0.2), 0, g, 0.0).isApprox(Vec2(1.0, 0.5)));
}

TEST(Obstacles, FirstCollisionWithAStandingRobot) {
  const CollisionGrid g = default_grid();
  ObstacleSet set(g);
  set.add(make_moving_circle(ObstacleSource::kTheirRobot, 0, Vec2(2.0, 0.0), Vec2::Zero(), 0.5, 0.5,
                             0.0, g));
  // At 1 m/s along x: 0.5 m away at 1.5 s exactly (no collision yet), 0.4 m at 1.6 s.
  const CollisionCheck c = first_collision(straight(g, Vec2::Zero(), Vec2(1.0, 0.0)), set, {});
  ASSERT_TRUE(c.collides());
  EXPECT_NEAR(c.time, 1.6, kEps);
  EXPECT_EQ(c.obstacle, 0);
  // Passing 0.6 m beside it: free.
  EXPECT_FALSE(first_collision(straight(g, Vec2(0.0, 0.6), Vec2(1.0, 0.0)), set, {}).collides());
  // With 0.15 m more clearance asked (a hysteresis margin), it collides.
  CollisionCheckParams p;
  p.extra_margin = 0.15;
  EXPECT_TRUE(first_collision(straight(g, Vec2(0.0, 0.6), Vec2(1.0, 0.0)), set, p).collides());
}

TEST(Obstacles, AFastCrossingBetweenSamplesIsCaught) {
  const CollisionGrid g = default_grid();
  ObstacleSet set(g);
  // A ball-sized obstacle at 20 m/s: 0.6 m before the robot at 0 s, 0.4 m past it at 0.05 s.
  set.add(make_moving_circle(ObstacleSource::kBall, 0, Vec2(-0.6, 0.0), Vec2(20.0, 0.0), 0.3, 4.0,
                             0.0, g));
  const std::vector<Vec2> standing(static_cast<std::size_t>(g.count), Vec2::Zero());
  // Both samples are clear (0.3 m and 0.1 m beyond the clearance); the segment between is not.
  EXPECT_GT(obstacle_distance(set[0], Vec2::Zero(), 0, g), 0.0);
  EXPECT_GT(obstacle_distance(set[0], Vec2::Zero(), 1, g), 0.0);
  const CollisionCheck c = first_collision(standing, set, {});
  ASSERT_TRUE(c.collides());
  EXPECT_NEAR(c.time, 0.05, kEps);
}

TEST(Obstacles, LeavingAnObstacleThePathStartsIn) {
  const CollisionGrid g = default_grid();
  ObstacleSet set(g);
  // 0.5 m around the ball at the origin; the robot starts 0.1 m from it (0.4 deep).
  set.add(make_moving_circle(ObstacleSource::kBallZone, 0, Vec2::Zero(), Vec2::Zero(), 0.5, 0.5,
                             0.0, g));
  EXPECT_FALSE(first_collision(straight(g, Vec2(0.1, 0.0), Vec2(1.0, 0.0)), set, {}).collides());
  // Going deeper counts at once.
  const CollisionCheck in = first_collision(straight(g, Vec2(0.1, 0.0), Vec2(-1.0, 0.0)), set, {});
  ASSERT_TRUE(in.collides());
  EXPECT_NEAR(in.time, 0.05, kEps);
  // Staying inside counts at the escape deadline: 0.3 s + 0.4 m at 1 m/s.
  const std::vector<Vec2> stay(static_cast<std::size_t>(g.count), Vec2(0.1, 0.0));
  const CollisionCheck stuck = first_collision(stay, set, {});
  ASSERT_TRUE(stuck.collides());
  EXPECT_NEAR(stuck.time, 0.7, kEps);
}

TEST(Obstacles, RelevanceEndsAnObstaclesSay) {
  const CollisionGrid g = default_grid();
  ObstacleSet set(g);
  Obstacle o = make_moving_circle(ObstacleSource::kOurRobot, 4, Vec2(2.0, 0.0), Vec2::Zero(), 0.5,
                                  0.5, 0.0, g);
  o.relevance = 1.0;
  set.add(o);
  // The collision at 1.6 s comes after the obstacle's relevance.
  EXPECT_FALSE(first_collision(straight(g, Vec2::Zero(), Vec2(1.0, 0.0)), set, {}).collides());
  EXPECT_TRUE(first_collision(straight(g, Vec2::Zero(), Vec2(2.0, 0.0)), set, {}).collides());
}

/// The first collision sample by sample, obstacle by obstacle, with no broad phase.
CollisionCheck brute_force(const std::vector<Vec2>& path, const ObstacleSet& set) {
  const CollisionGrid& g = set.grid();
  CollisionCheck best;
  for (int i = 0; i < set.size(); ++i) {
    const Obstacle& o = set[i];
    for (int k = 1; k < g.count; ++k) {
      double d;
      if (is_circle(o)) {
        // The closest point of the relative segment.
        const Vec2 a = path[k - 1] - circle_centre(o, k - 1, g);
        const Vec2 b = path[k] - circle_centre(o, k, g);
        const Vec2 ab = b - a;
        const double t =
            ab.squaredNorm() > 0.0 ? std::clamp(-a.dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        d = (a + t * ab).norm() - circle_radius(o, k, g);
      } else {
        d = obstacle_distance(o, path[k], k, g);
      }
      if (d < 0.0) {
        if (g.time(k) < best.time) best = CollisionCheck{g.time(k), i};
        break;
      }
    }
  }
  return best;
}

TEST(Obstacles, TheBroadPhaseChangesNothing) {
  const CollisionGrid g = default_grid();
  ObstacleSet set(g);
  // A crowd: robots standing and moving in a grid, two areas, the field; paths fanning out.
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 4; ++j) {
      const Vec2 p(-2.0 + 1.1 * i, -1.5 + 1.0 * j);
      const Vec2 v = (i + j) % 3 == 0 ? Vec2(0.0, 0.0) : Vec2(0.3 * (j - 1.5), 0.4 * (2 - i));
      set.add(make_moving_circle(ObstacleSource::kTheirRobot, static_cast<std::uint32_t>(i * 4 + j),
                                 p, v, 0.24, 0.5, 0.1, g));
    }
  }
  set.add(make_rectangle(ObstacleSource::kOpponentDefenseArea, {Vec2(4.2, -1.8), Vec2(6.0, 1.8)},
                         0.14));
  set.add(make_outside_rectangle(ObstacleSource::kFieldBoundary, {Vec2(-6.3, -4.8), Vec2(6.3, 4.8)},
                                 0.11));
  int collisions = 0;
  for (int a = 0; a < 36; ++a) {
    const Vec2 v = unit_vector(a * kTwoPi / 36.0) * (0.5 + 0.07 * a);
    const std::vector<Vec2> path = straight(g, Vec2(-3.0, 0.2), v);
    const CollisionCheck fast = first_collision(path, set, {});
    const CollisionCheck slow = brute_force(path, set);
    EXPECT_EQ(fast.obstacle, slow.obstacle) << a;
    EXPECT_EQ(fast.time, slow.time) << a;
    collisions += fast.collides();
  }
  // Most of them run into something.
  EXPECT_GT(collisions, 20);
}

TEST(Obstacles, SetCapacityAndKnownBoxes) {
  const CollisionGrid g = default_grid();
  ObstacleSet set(g);
  for (int i = 0; i < ObstacleSet::kCapacity + 6; ++i) {
    set.add(make_moving_circle(ObstacleSource::kTheirRobot, 0, Vec2(i, 0.0), Vec2::Zero(), 0.2, 0.5,
                               0.0, g));
  }
  EXPECT_EQ(set.size(), ObstacleSet::kCapacity);
  EXPECT_EQ(set.dropped(), 6);
  set.clear();
  EXPECT_EQ(set.size(), 0);
  // A sampled circle with its boxes known reaches as far as one whose boxes are computed.
  const std::vector<Vec2> path = straight(g, Vec2(-1.0, 0.0), Vec2(0.5, 0.25));
  std::array<AxisRectangle, ObstacleSet::kMaxChunks> boxes;
  chunk_boxes(path, boxes);
  const Obstacle o = make_sampled_circle(ObstacleSource::kOurRobot, 2, path, 0.24);
  set.add(o);
  set.add(o, boxes);
  for (int c = 0; c < set.chunks(); ++c) {
    EXPECT_TRUE(set.chunk_reach(0, c).min.isApprox(set.chunk_reach(1, c).min)) << c;
    EXPECT_TRUE(set.chunk_reach(0, c).max.isApprox(set.chunk_reach(1, c).max)) << c;
  }
}

}  // namespace
}  // namespace susano::ai
