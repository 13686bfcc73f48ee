// Shot evaluation (Division B, opponent goal at x = 4.5, 1 m wide, aim 0.04 inside each post):
// a free shot, a keeper that splits the goal (hand-computed interval, target and keeper term),
// the TIGERs growth of an opponent, our own robots, shots from behind the line, no allocation.
#include <gtest/gtest.h>

#include <cmath>

#include "ai/evaluation/shot.h"
#include "allocation_counter.h"
#include "test_world.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-6;
constexpr double kBlocker = 0.09 + 0.0215;  // robot radius + ball radius [m]

TEST(Shot, GoalMouth) {
  const Segment m = goal_mouth(FieldGeometry::division_b(), 1, 0.04);
  EXPECT_NEAR(m.a.x(), 4.5, kEps);
  EXPECT_NEAR(m.a.y(), -0.46, kEps);
  EXPECT_NEAR(m.b.y(), 0.46, kEps);
  EXPECT_NEAR(goal_mouth(FieldGeometry::division_b(), -1, 0.0).a.x(), -4.5, kEps);
}

TEST(Shot, FreeShotFromTwoMetres) {
  // From (2.5, 0): the mouth spans 2 atan(0.46 / 2) = 0.452137 rad; target the centre; 2 m at
  // 6 m/s sliding (A_f = 2.79): (6 - sqrt(36 - 2 * 2.79 * 2)) / 2.79 = 0.364167 s.
  const WorldState w = fixture::world(Division::kB);
  const Shot s = evaluate_shot(w, fixture::model(), Vec2(2.5, 0.0), std::nullopt);
  ASSERT_TRUE(s.open);
  EXPECT_NEAR(s.open_angle, 0.452137, kEps);
  EXPECT_NEAR(s.target.x(), 4.5, kEps);
  EXPECT_NEAR(s.target.y(), 0.0, kEps);
  EXPECT_NEAR(s.direction, 0.0, kEps);
  EXPECT_NEAR(s.distance, 2.0, kEps);
  EXPECT_NEAR(s.ball_time, 0.364167, kEps);
  EXPECT_EQ(s.keeper_factor, 1.0);  // no keeper on the field
  EXPECT_EQ(s.rating, 1.0);         // angle over 0.3 rad, within 2 m
}

TEST(Shot, KeeperSplitsTheGoal) {
  // Their keeper at rest at (4.4, 0.2), not grown: from (2.5, 0) it is at 1.910497 m, angle
  // atan(0.2 / 1.9) = 0.104877, half width asin(0.1115 / 1.910497) = 0.058396, so it blocks
  // [0.046482, 0.163272]. Open: [-0.226068, 0.046482] (0.272550) and [0.163272, 0.226068].
  // Target: the middle, -0.089793 rad, y = 2 tan(-0.089793) = -0.180071.
  WorldState w = fixture::world(Division::kB);
  w.theirs.push_back(fixture::robot(0, false, Vec2(4.4, 0.2)));
  w.their_keeper = 0;
  ShotParams params;
  params.inflate_by_reach = false;
  const Shot s = evaluate_shot(w, fixture::model(), Vec2(2.5, 0.0), std::nullopt, params);
  EXPECT_NEAR(s.open_angle, 0.272550, kEps);
  EXPECT_NEAR(s.total_open, 0.272550 + 0.062797, kEps);
  EXPECT_NEAR(s.target.y(), -0.180071, kEps);
  EXPECT_NEAR(s.direction, -0.089793, kEps);
  // The keeper: its foot on the shot line is 1.874411 m out, 0.369572 m from it; it needs
  // 0.1 + sqrt(2 (0.369572 - 0.1115) / 3) = 0.514787 s, the ball 0.339144 s: 0.175643 s late,
  // keeper term 0.5 + 0.175643 / 0.4 = 0.939108.
  EXPECT_NEAR(s.keeper_slack, 0.175643, kEps);
  EXPECT_NEAR(s.keeper_factor, 0.939108, kEps);
  EXPECT_NEAR(s.angle_factor, 0.908501, kEps);  // 0.272550 / 0.3
  EXPECT_NEAR(s.distance_factor, 1.0 - (2.008090 - 2.0) / 6.0, kEps);
  EXPECT_NEAR(s.rating, s.angle_factor * s.distance_factor * s.keeper_factor, 1e-12);
}

TEST(Shot, OpponentsGrowByTheirReach) {
  // An opponent at rest 1 m ahead: the ball needs (6 - sqrt(36 - 5.58)) / 2.79 = 0.173680 s,
  // minus the 0.1 s reaction leaves 0.073680 s: it grows by 1.5 * 0.073680^2 = 0.008143 m. The
  // blocked half angle is asin(0.119643) = 0.119930 instead of asin(0.1115) = 0.111732.
  WorldState w = fixture::world(Division::kB);
  w.theirs.push_back(fixture::robot(3, false, Vec2(3.5, 0.0)));
  const Vec2 from(2.5, 0.0);
  const Shot grown = evaluate_shot(w, fixture::model(), from, std::nullopt);
  ShotParams plain;
  plain.inflate_by_reach = false;
  const Shot fixed = evaluate_shot(w, fixture::model(), from, std::nullopt, plain);
  const double half_goal = std::atan(0.46 / 2.0);
  EXPECT_NEAR(grown.open_angle, half_goal - 0.119930, kEps);
  EXPECT_NEAR(fixed.open_angle, half_goal - std::asin(kBlocker), kEps);
  // Growth stops at max_inflation: an opponent 6.4 m down a shot from (-2, 0) has 1.41 s of
  // ball travel to cover 2.4 m; capped at 1 m it still closes the 0.14 rad wide goal.
  w.theirs[0].position = Vec2(4.4, 0.0);
  ShotParams capped;
  capped.max_inflation = 1.0;
  EXPECT_FALSE(evaluate_shot(w, fixture::model(), Vec2(-2.0, 0.0), std::nullopt, capped).open);
}

TEST(Shot, OurRobotsBlockButNotTheShooter) {
  WorldState w = fixture::world(Division::kB);
  w.ours.push_back(fixture::robot(1, true, Vec2(2.4, 0.0)));  // the shooter, behind the ball
  w.ours.push_back(fixture::robot(2, true, Vec2(3.5, 0.0)));  // a team mate in the way
  const Shot s = evaluate_shot(w, fixture::model(), Vec2(2.5, 0.0), 1u);
  EXPECT_NEAR(s.open_angle, std::atan(0.46 / 2.0) - std::asin(kBlocker), kEps);
  ShotParams ignore_ours;
  ignore_ours.our_robots_block = false;
  EXPECT_NEAR(evaluate_shot(w, fixture::model(), Vec2(2.5, 0.0), 1u, ignore_ours).open_angle,
              2.0 * std::atan(0.46 / 2.0), kEps);
  // Without naming the shooter, the robot touching the ball from behind does not block either:
  // its centre is behind the ball.
  EXPECT_NEAR(evaluate_shot(w, fixture::model(), Vec2(2.5, 0.0), std::nullopt).open_angle,
              s.open_angle, kEps);
}

TEST(Shot, FarShotsRateLower) {
  const WorldState w = fixture::world(Division::kB);
  const Shot near = evaluate_shot(w, fixture::model(), Vec2(2.5, 0.0), std::nullopt);
  const Shot far = evaluate_shot(w, fixture::model(), Vec2(-0.5, 0.0), std::nullopt);
  // 5 m: distance term (8 - 5) / 6 = 0.5; open angle 2 atan(0.46 / 5) = 0.183 rad (0.611).
  EXPECT_NEAR(far.distance_factor, 0.5, kEps);
  EXPECT_NEAR(far.angle_factor, 2.0 * std::atan(0.46 / 5.0) / 0.3, kEps);
  EXPECT_LT(far.rating, near.rating);
}

TEST(Shot, NoShotFromBehindTheGoalLine) {
  const WorldState w = fixture::world(Division::kB);
  EXPECT_FALSE(evaluate_shot(w, fixture::model(), Vec2(4.6, 0.0), std::nullopt).open);
  EXPECT_FALSE(evaluate_shot(w, fixture::model(), Vec2(4.5, 0.2), std::nullopt).open);
  EXPECT_EQ(evaluate_shot(w, fixture::model(), Vec2(4.6, 0.0), std::nullopt).rating, 0.0);
}

TEST(Shot, NoAllocationWithElevenAside) {
  WorldState w = fixture::world(Division::kA, Vec2(1.0, 0.5));
  for (std::uint32_t i = 0; i < 11; ++i) {
    w.ours.push_back(fixture::robot(i, true, Vec2(-5.0 + i, -3.0 + 0.5 * i)));
    w.theirs.push_back(fixture::robot(i, false, Vec2(5.5 - 0.8 * i, 3.0 - 0.6 * i)));
  }
  w.their_keeper = 0;
  const test::AllocationCounter counter;
  const Shot s = evaluate_shot(w, fixture::model(), w.ball.position, 3u);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_GE(s.rating, 0.0);
}

}  // namespace
}  // namespace susano::ai
