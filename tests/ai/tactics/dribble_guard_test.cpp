// The dribble guard: a robot that has kept the ball in contact for nearly the rules' 1 m lets
// go of it; a kick, a placement and a ball held in place are left alone.
#include "ai/tactics/dribble_guard.h"

#include <gtest/gtest.h>

#include "evaluation/test_world.h"

namespace susano::ai {
namespace {

constexpr std::uint32_t kCarrier = 2;

/// Our robot `kCarrier` at x with the ball on its front, the situation `s`.
WorldState carrying(double x, GameSituation s = GameSituation::kRunning) {
  const RobotSpecs specs;
  WorldState w = fixture::world(Division::kB, Vec2(x + specs.center_to_dribbler + 0.0215, 0.0));
  w.ours.push_back(fixture::robot(kCarrier, true, Vec2(x, 0.0), Vec2(1.0, 0.0)));
  w.situation = s;
  return w;
}

/// A plan that drives the carrier on with the dribbler on.
TeamPlan driving_on(double x) {
  TeamPlan plan;
  plan.count = 1;
  RobotPlan& p = plan.robots[0];
  p.id = kCarrier;
  p.command.play = "Trap";
  p.command.move.target = Vec2(x + 2.0, 0.0);
  p.command.dribbler_speed = 10000.0;
  return plan;
}

/// Carries the ball from x = 0 to `to` in 1 cm steps, applying the guard at each; returns the
/// plan of the last step.
TeamPlan carry(DribbleGuard& guard, double to, GameSituation s = GameSituation::kRunning,
               double kick_speed = 0.0) {
  const RobotSpecs specs;
  TeamPlan plan;
  for (double x = 0.0; x <= to + 1e-9; x += 0.01) {
    const WorldState w = carrying(x, s);
    guard.update(w, specs);
    plan = driving_on(x);
    plan.robots[0].command.kick_speed = kick_speed;
    guard.apply(w, plan);
  }
  return plan;
}

TEST(DribbleGuard, LetsGoBeforeTheRulesMetre) {
  DribbleGuard guard;
  const DribbleGuardParams params;
  // Short of the release distance: the play goes on.
  TeamPlan plan = carry(guard, params.release_distance - 0.05);
  EXPECT_EQ(plan.robots[0].command.play, "Trap");
  EXPECT_NEAR(guard.carried(kCarrier), params.release_distance - 0.05, 1e-6);
  // Beyond it: dribbler off, a step back from the ball, well within the rules' 1 m.
  DribbleGuard fresh;
  plan = carry(fresh, params.release_distance + 0.05);
  const PlayCommand& c = plan.robots[0].command;
  EXPECT_EQ(c.play, "Release");
  EXPECT_EQ(c.dribbler_speed, 0.0);
  EXPECT_TRUE(c.move.constraints.avoid_ball);
  EXPECT_LT(c.move.target.x(), params.release_distance + 0.05);  // behind the robot
  EXPECT_LT(params.release_distance, 1.0);
}

TEST(DribbleGuard, LeavesKicksPlacementsAndABallThatLetGo) {
  const DribbleGuardParams params;
  DribbleGuard kicking;
  EXPECT_EQ(carry(kicking, params.release_distance + 0.05, GameSituation::kRunning, 3.0)
                .robots[0]
                .command.play,
            "Trap");
  DribbleGuard placing;
  EXPECT_EQ(carry(placing, 2.0, GameSituation::kOurPlacement).robots[0].command.play, "Trap");
  EXPECT_EQ(placing.carried(kCarrier), 0.0);
  // Contact ends (the ball rolled off): the count starts again at the next contact.
  DribbleGuard guard;
  carry(guard, params.release_distance + 0.05);
  WorldState apart = carrying(0.0);
  apart.ball.position = Vec2(1.0, 0.0);
  guard.update(apart, RobotSpecs{});
  EXPECT_EQ(guard.carried(kCarrier), 0.0);
  TeamPlan plan = driving_on(0.0);
  guard.apply(apart, plan);
  EXPECT_EQ(plan.robots[0].command.play, "Trap");
}

}  // namespace
}  // namespace susano::ai
