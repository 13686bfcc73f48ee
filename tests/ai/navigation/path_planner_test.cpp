// The sub-destination search: straight when free, a collision-free detour around a robot in the
// way, the previous choice kept, targets moved out of forbidden places, the rules'
// constraints per referee situation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "ai/navigation/motion_constraints.h"
#include "ai/navigation/motion_control.h"
#include "ai/navigation/path_planner.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-9;

BangBangLimits limits() {
  return planning_limits(RobotLimits{}, MotionControlParams{},
                         std::numeric_limits<double>::infinity());
}

double brake() {
  return emergency_brake(RobotLimits{}, MotionControlParams{});
}

/// Robot clearance: two radii and the default margin.
constexpr double kClearance = 0.24;

TEST(PathPlanner, GridOfTheDefaults) {
  const PathPlanner planner;
  EXPECT_EQ(planner.grid().fine_count, 21);
  EXPECT_EQ(planner.grid().count, 51);
  EXPECT_NEAR(planner.grid().horizon(), 4.0, kEps);
}

TEST(PathPlanner, StraightWhenFree) {
  PathPlanner planner;
  ObstacleSet set(planner.grid());
  PlannerMemory memory;
  const PathPlan plan =
      planner.plan(Vec2::Zero(), Vec2::Zero(), Vec2(3.0, 4.0), limits(), brake(), set, memory);
  EXPECT_FALSE(plan.path.is_detour());
  EXPECT_FALSE(plan.collision.collides());
  EXPECT_EQ(plan.candidates, 1);
  EXPECT_NEAR(plan.cost, plan.path.duration(), kEps);
  EXPECT_TRUE(plan.path.final_position().isApprox(Vec2(3.0, 4.0)));
  EXPECT_TRUE(memory.had_plan);
  EXPECT_FALSE(memory.sub_destination.has_value());
  // The samples are the path on the grid.
  const auto s = planner.samples();
  ASSERT_EQ(static_cast<int>(s.size()), planner.grid().count);
  EXPECT_TRUE(s[10].isApprox(plan.path.position(0.5)));
}

TEST(PathPlanner, AroundARobotInTheWay) {
  PathPlanner planner;
  ObstacleSet set(planner.grid());
  set.add(make_moving_circle(ObstacleSource::kTheirRobot, 0, Vec2(2.0, 0.0), Vec2::Zero(),
                             kClearance, 0.5, 0.1, planner.grid()));
  PlannerMemory memory;
  const PathPlan plan =
      planner.plan(Vec2::Zero(), Vec2::Zero(), Vec2(4.0, 0.0), limits(), brake(), set, memory);
  EXPECT_TRUE(plan.direct.collides());
  EXPECT_TRUE(plan.path.is_detour());
  EXPECT_FALSE(plan.collision.collides());
  EXPECT_TRUE(plan.path.final_position().isApprox(Vec2(4.0, 0.0)));
  // It passes the robot, and not much slower than the straight way (2.0 s at these limits).
  const double straight =
      Trajectory2D::plan(Vec2::Zero(), Vec2::Zero(), Vec2(4.0, 0.0), limits()).duration();
  EXPECT_LT(plan.path.duration(), straight + 0.5);
  for (double t = 0.0; t < plan.path.duration(); t += 0.01) {
    EXPECT_GE((plan.path.position(t) - Vec2(2.0, 0.0)).norm(), kClearance + 0.1 * t - 1e-6) << t;
  }
  ASSERT_TRUE(memory.sub_destination.has_value());
  EXPECT_TRUE(memory.sub_destination->isApprox(plan.path.sub_destination()));
}

TEST(PathPlanner, KeepsItsChoice) {
  // A robot exactly in the way: left and right are equally good; whichever was chosen is kept
  // while the robot in the way jitters by a centimetre either side.
  PathPlanner planner;
  PlannerMemory memory;
  std::optional<double> side;
  for (int tick = 0; tick < 40; ++tick) {
    ObstacleSet set(planner.grid());
    const double jitter = tick % 2 == 0 ? 0.01 : -0.01;
    set.add(make_moving_circle(ObstacleSource::kTheirRobot, 0, Vec2(2.0, jitter), Vec2::Zero(),
                               kClearance, 0.5, 0.1, planner.grid()));
    const PathPlan plan =
        planner.plan(Vec2::Zero(), Vec2::Zero(), Vec2(4.0, 0.0), limits(), brake(), set, memory);
    ASSERT_TRUE(plan.path.is_detour());
    const double y = plan.path.position(1.0).y();
    if (!side) side = y;
    EXPECT_GT(y * *side, 0.0) << "tick " << tick;
    if (tick > 0) {
      EXPECT_TRUE(plan.kept) << "tick " << tick;
    }
  }
}

TEST(PathPlanner, TakesTheLatestCollisionWhenNothingIsFree) {
  // Boxed in by four robots close around: every path collides; it picks one whose collision
  // comes latest rather than the straight one that collides first.
  PathPlanner planner;
  ObstacleSet set(planner.grid());
  for (const Vec2& p : {Vec2(0.3, 0.0), Vec2(-0.3, 0.0), Vec2(0.0, 0.3), Vec2(0.0, -0.3)}) {
    set.add(make_moving_circle(ObstacleSource::kTheirRobot, 0, p, Vec2::Zero(), kClearance, 0.5,
                               0.1, planner.grid()));
  }
  PlannerMemory memory;
  const PathPlan plan =
      planner.plan(Vec2::Zero(), Vec2::Zero(), Vec2(3.0, 0.0), limits(), brake(), set, memory);
  EXPECT_TRUE(plan.direct.collides());
  EXPECT_TRUE(plan.collision.collides());
  EXPECT_GE(plan.collision.time, plan.direct.time);
}

TEST(FreeTarget, OutOfAreasAndRobotsThatStayThere) {
  const CollisionGrid grid = PathPlanner().grid();
  ObstacleSet set(grid);
  // The opponent's defense area (Division A) with 0.34 m around it, and a robot standing.
  set.add(make_rectangle(ObstacleSource::kOpponentDefenseArea,
                         {Vec2(4.195, -1.805), Vec2(6.005, 1.805)}, 0.34));
  set.add(make_moving_circle(ObstacleSource::kTheirRobot, 0, Vec2(2.0, 2.0), Vec2::Zero(),
                             kClearance, 0.5, 0.0, grid));
  // Inside the area: out through the nearest side (the front), 0.34 m in front of it.
  const Vec2 a = free_target(Vec2(4.5, 0.5), set, grid, 0.0);
  EXPECT_NEAR(a.x(), 4.195 - 0.34, 1e-9);
  EXPECT_NEAR(a.y(), 0.5, 1e-9);
  // On the standing robot: pushed to its clearance.
  const Vec2 b = free_target(Vec2(2.1, 2.0), set, grid, 0.0);
  EXPECT_NEAR((b - Vec2(2.0, 2.0)).norm(), kClearance, 1e-9);
  // A free target stays.
  EXPECT_EQ(free_target(Vec2(0.0, 0.0), set, grid, 0.0), Vec2(0.0, 0.0));
}

WorldState world_with_ball(const Vec2& ball) {
  WorldState w;
  w.field = FieldGeometry::division_a();
  w.ball.position = ball;
  return w;
}

TEST(RuleConstraints, PerSituation) {
  const WorldState w = world_with_ball(Vec2(1.0, -0.5));
  const MotionConstraints running = rule_constraints(GameSituation::kRunning, false, w);
  EXPECT_TRUE(running.avoid_own_defense_area);
  EXPECT_TRUE(running.avoid_opponent_defense_area);
  EXPECT_FALSE(running.max_speed);
  EXPECT_FALSE(running.ball_distance);
  EXPECT_FALSE(rule_constraints(GameSituation::kRunning, true, w).avoid_own_defense_area);

  const MotionConstraints stop = rule_constraints(GameSituation::kStop, false, w);
  EXPECT_EQ(stop.max_speed, 1.5);
  EXPECT_EQ(stop.ball_distance, 0.5);
  EXPECT_EQ(stop.opponent_defense_area_distance, 0.2);

  const MotionConstraints their_kickoff = rule_constraints(GameSituation::kTheirKickoff, false, w);
  EXPECT_EQ(their_kickoff.max_x, 0.0);
  EXPECT_EQ(their_kickoff.ball_distance, 0.5);
  EXPECT_EQ(rule_constraints(GameSituation::kOurKickoffPrepare, false, w).max_x, 0.0);
  EXPECT_FALSE(rule_constraints(GameSituation::kOurKickoffPrepare, false, w).ball_distance);

  EXPECT_EQ(rule_constraints(GameSituation::kTheirFreeKick, false, w).ball_distance, 0.5);
  EXPECT_EQ(rule_constraints(GameSituation::kOurFreeKick, false, w).opponent_defense_area_distance,
            0.2);

  EXPECT_EQ(rule_constraints(GameSituation::kOurPenaltyPrepare, false, w).max_x, 0.0);
  EXPECT_EQ(rule_constraints(GameSituation::kTheirPenalty, false, w).min_x, 2.0);
  EXPECT_FALSE(rule_constraints(GameSituation::kTheirPenalty, true, w).min_x);

  WorldState placing = w;
  placing.designated_position = Vec2(3.0, 1.0);
  const MotionConstraints corridor =
      rule_constraints(GameSituation::kTheirPlacement, false, placing);
  ASSERT_TRUE(corridor.keep_off);
  EXPECT_EQ(corridor.keep_off->segment.a, Vec2(1.0, -0.5));
  EXPECT_EQ(corridor.keep_off->segment.b, Vec2(3.0, 1.0));
  EXPECT_EQ(corridor.keep_off->distance, 0.5);
  EXPECT_EQ(rule_constraints(GameSituation::kTheirPlacement, false, w).ball_distance, 0.5);
}

}  // namespace
}  // namespace susano::ai
