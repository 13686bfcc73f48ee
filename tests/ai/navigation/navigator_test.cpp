// The navigator: the obstacles it builds from the world and the constraints, team mates by their
// paths, targets moved out of forbidden places, passing a target at a velocity, braking, robots
// that are not there, and a tick of 11 robots that allocates nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "../allocation_counter.h"
#include "ai/navigation/navigation_geometry.h"
#include "ai/navigation/navigator.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-9;

TrackedRobot robot(std::uint32_t id, bool ours, const Vec2& p, const Vec2& v = Vec2::Zero()) {
  TrackedRobot r;
  r.id = id;
  r.ours = ours;
  r.position = p;
  r.velocity = v;
  return r;
}

WorldState division_a() {
  WorldState w;
  w.field = FieldGeometry::division_a();
  w.ball.position = Vec2(1.0, 1.0);
  return w;
}

/// The first obstacle of `source` in the navigator's last set, or nullptr.
const Obstacle* find(const Navigator& nav, ObstacleSource source) {
  for (const Obstacle& o : nav.obstacles().obstacles()) {
    if (o.source == source) return &o;
  }
  return nullptr;
}

TEST(Navigator, BuildsTheObstaclesOfItsConstraints) {
  WorldState w = division_a();
  w.ours = {robot(0, true, Vec2(-1.0, 0.0)), robot(1, true, Vec2(-2.0, 0.0))};
  w.theirs = {robot(4, false, Vec2(2.0, 0.0), Vec2(0.5, 0.0))};
  Navigator nav;
  nav.begin_tick(w);
  MoveRequest request;
  request.target = Vec2(0.0, -2.0);
  request.constraints = rule_constraints(GameSituation::kStop, false, w);
  nav.move(0, request);
  const ObstacleParams p;
  // Robot radius 0.09 (RobotSpecs) and the rule margin.
  const Obstacle* ball = find(nav, ObstacleSource::kBallZone);
  ASSERT_NE(ball, nullptr);
  EXPECT_NEAR(ball->radius, 0.5 + 0.09 + p.rule_margin, kEps);
  const Obstacle* area = find(nav, ObstacleSource::kOpponentDefenseArea);
  ASSERT_NE(area, nullptr);
  EXPECT_NEAR(area->radius, 0.2 + 0.09 + p.rule_margin, kEps);
  EXPECT_NE(find(nav, ObstacleSource::kOwnDefenseArea), nullptr);
  EXPECT_NE(find(nav, ObstacleSource::kFieldBoundary), nullptr);
  // The opponent, moving, as a growing circle; our other robot (no plan yet) as standing.
  const Obstacle* them = find(nav, ObstacleSource::kTheirRobot);
  ASSERT_NE(them, nullptr);
  EXPECT_EQ(them->shape, ObstacleShape::kMovingCircle);
  EXPECT_EQ(them->b, Vec2(0.5, 0.0));
  EXPECT_NEAR(them->radius, 0.09 + 0.09 + p.robot_margin, kEps);
  const Obstacle* mate = find(nav, ObstacleSource::kOurRobot);
  ASSERT_NE(mate, nullptr);
  EXPECT_EQ(mate->id, 1u);
  EXPECT_EQ(mate->shape, ObstacleShape::kMovingCircle);
  EXPECT_EQ(nav.result(0).dropped_obstacles, 0);

  // Robot 1 planned next sees robot 0's fresh path, relevant all the way.
  nav.move(1, request);
  const Obstacle* first = find(nav, ObstacleSource::kOurRobot);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->shape, ObstacleShape::kSampledCircle);
  EXPECT_TRUE(std::isinf(first->relevance));
  // Next tick robot 0, planned first, sees robot 1's last path for the near future only.
  w.time = 0.015;
  nav.begin_tick(w);
  nav.move(0, request);
  const Obstacle* second = find(nav, ObstacleSource::kOurRobot);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(second->shape, ObstacleShape::kSampledCircle);
  EXPECT_NEAR(second->relevance, p.later_team_mate_relevance, kEps);
}

TEST(Navigator, MovesTargetsOutOfForbiddenPlaces) {
  WorldState w = division_a();
  w.ours = {robot(0, true, Vec2(-3.0, 0.0)), robot(5, true, Vec2(-5.5, 0.0))};
  Navigator nav;
  nav.begin_tick(w);
  // Into our own defense area: not for a field robot ...
  MoveRequest request;
  request.target = Vec2(-5.0, 0.5);
  nav.move(0, request);
  const AxisRectangle ours = defense_area(w.field, -1);
  EXPECT_GE(ours.signed_distance(nav.result(0).target), 0.09);
  // ... but for the keeper.
  request.constraints = rule_constraints(GameSituation::kRunning, true, w);
  nav.move(5, request);
  EXPECT_TRUE(nav.result(5).target.isApprox(Vec2(-5.0, 0.5)));
  // Beyond the walls: back inside, the radius and margin in.
  request.target = Vec2(0.0, 6.0);
  request.constraints = MotionConstraints{};
  nav.move(0, request);
  EXPECT_NEAR(
      nav.result(0).target.y(),
      w.field.carpet_half_width() - 0.09 - 0.02 - PathPlannerParams{}.hysteresis_margin - 1e-3,
      1e-6);
  // A NaN target: stay.
  request.target = Vec2(std::nan(""), 0.0);
  const MotionCommand c = nav.move(0, request);
  EXPECT_TRUE(c.velocity.allFinite());
  EXPECT_TRUE(nav.result(0).target.allFinite());
}

TEST(Navigator, PassesATargetAtAVelocity) {
  WorldState w = division_a();
  w.ours = {robot(2, true, Vec2(-2.0, -1.0))};
  Navigator nav;
  nav.begin_tick(w);
  MoveRequest request;
  request.target = Vec2(0.0, -1.0);
  request.arrival_velocity = Vec2(1.0, 0.0);
  nav.move(2, request);
  const NavigationResult& r = nav.result(2);
  // It plans to stop 1 / (2 * 4.8) m beyond the target, and passes the target at 1 m/s.
  EXPECT_TRUE(r.path.final_position().isApprox(Vec2(1.0 / 9.6, -1.0), 1e-9));
  double at_target = 0.0;
  for (double t = 0.0; t < r.path.duration(); t += 1e-4) {
    if (r.path.position(t).x() >= 0.0) {
      at_target = r.path.velocity(t).x();
      break;
    }
  }
  EXPECT_NEAR(at_target, 1.0, 1e-3);
}

TEST(Navigator, StopBrakesWhereOthersCanSeeIt) {
  WorldState w = division_a();
  w.ours = {robot(3, true, Vec2(0.0, 0.0), Vec2(2.0, 0.0)), robot(4, true, Vec2(-2.0, 0.0))};
  Navigator nav;
  nav.begin_tick(w);
  const MotionCommand c = nav.stop(3);
  EXPECT_EQ(c.velocity, Vec2::Zero());
  EXPECT_EQ(c.angular, 0.0);
  // At 6 m/s^2 from 2 m/s: 1/3 m.
  EXPECT_TRUE(nav.result(3).path.final_position().isApprox(Vec2(1.0 / 3.0, 0.0)));
  MoveRequest request;
  request.target = Vec2(2.0, 0.0);
  nav.move(4, request);
  const Obstacle* braking = find(nav, ObstacleSource::kOurRobot);
  ASSERT_NE(braking, nullptr);
  EXPECT_EQ(braking->shape, ObstacleShape::kSampledCircle);
  EXPECT_TRUE(braking->samples[braking->sample_count - 1].isApprox(Vec2(1.0 / 3.0, 0.0)));
}

TEST(Navigator, RobotsThatAreNotThere) {
  WorldState w = division_a();
  w.ours = {robot(0, true, Vec2(0.0, 0.0))};
  Navigator nav;
  nav.begin_tick(w);
  MoveRequest request;
  request.target = Vec2(1.0, 0.0);
  EXPECT_EQ(nav.move(9, request).velocity, Vec2::Zero());
  EXPECT_FALSE(nav.result(9).valid);
  EXPECT_EQ(nav.move(99, request).velocity, Vec2::Zero());
  EXPECT_FALSE(nav.result(99).valid);
  EXPECT_EQ(nav.stop(12).velocity, Vec2::Zero());
  nav.move(0, request);
  EXPECT_TRUE(nav.result(0).valid);
  // A new tick: last tick's results no longer count.
  nav.begin_tick(w);
  EXPECT_FALSE(nav.result(0).valid);
}

TEST(Navigator, ATickOfElevenRobotsAllocatesNothing) {
  WorldState w = division_a();
  for (std::uint32_t i = 0; i < 11; ++i) {
    w.ours.push_back(robot(i, true, Vec2(-3.5, -4.0 + 0.8 * i)));
    w.theirs.push_back(robot(i, false, Vec2(-1.5 + 1.5 * (i % 3), -3.0 + 0.6 * i)));
  }
  Navigator nav;
  MoveRequest request;
  const auto tick = [&] {
    nav.begin_tick(w);
    for (std::uint32_t i = 0; i < 11; ++i) {
      request.target = Vec2(3.5, 4.0 - 0.8 * i);
      request.constraints = rule_constraints(GameSituation::kStop, i == 0, w);
      const MotionCommand c = nav.move(i, request);
      w.ours[i].velocity = c.velocity;
      w.ours[i].position += c.velocity * 0.015;
    }
    w.time += 0.015;
  };
  tick();  // warm up
  const test::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) tick();
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(nav.result(10).valid);
}

}  // namespace
}  // namespace susano::ai
