// The ball possession finder, TDP eq. (1)-(8): each equation with hand-computed numbers, then
// the finder over ticks (holding, facing, ties, kicks, the ball leaving the field).
#include <gtest/gtest.h>

#include <cmath>

#include "ai/possession.h"
#include "allocation_counter.h"
#include "common/field_geometry.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-12;

TrackedRobot robot(std::uint32_t id, bool ours, Vec2 position, double heading) {
  TrackedRobot r;
  r.id = id;
  r.ours = ours;
  r.position = position;
  r.orientation = heading;
  return r;
}

/// Division B, ball at `ball` [m] moving at `velocity` [m/s], no robots.
WorldState world_with_ball(Vec2 ball, Vec2 velocity = Vec2::Zero()) {
  WorldState w;
  w.field = FieldGeometry::division_b();
  w.ball.position = ball;
  w.ball.velocity = velocity;
  w.ball.visible = true;
  return w;
}

// ---- the equations ---------------------------------------------------------------------------

TEST(PossessionEquations, Eq1PolarVelocityIsSpeedAndDirection) {
  // The origin at our goal centre does not change a velocity: |v| and its team-frame angle.
  const PolarVelocity down = polar_velocity(Vec2(0.0, -2.0));
  EXPECT_NEAR(down.speed, 2.0, kEps);
  EXPECT_NEAR(down.angle, -kPi / 2.0, kEps);
  const PolarVelocity towards_our_goal = polar_velocity(Vec2(-3.0, 0.0));
  EXPECT_NEAR(towards_our_goal.speed, 3.0, kEps);
  EXPECT_NEAR(towards_our_goal.angle, kPi, kEps);
  const PolarVelocity diagonal = polar_velocity(Vec2(0.3, 0.4));
  EXPECT_NEAR(diagonal.speed, 0.5, kEps);
  EXPECT_NEAR(diagonal.angle, std::atan2(0.4, 0.3), kEps);
}

TEST(PossessionEquations, Eq2FiltersTheSpeed) {
  // 0.005 * 1.2 + 0.995 * 0.2 = 0.006 + 0.199 = 0.205.
  EXPECT_NEAR(filter_speed(0.2, 1.2, 0.005), 0.205, kEps);
  // alpha = 1 follows the sample, alpha = 0 never moves.
  EXPECT_NEAR(filter_speed(0.2, 1.2, 1.0), 1.2, kEps);
  EXPECT_NEAR(filter_speed(0.2, 1.2, 0.0), 0.2, kEps);
}

TEST(PossessionEquations, Eq3DistanceEvaluation) {
  EXPECT_NEAR(distance_evaluation(0.0, 0.5), 1.0, kEps);
  EXPECT_NEAR(distance_evaluation(0.1, 0.5), 0.8, kEps);   // 1 - 100 / 500
  EXPECT_NEAR(distance_evaluation(0.45, 0.5), 0.1, kEps);  // 1 - 450 / 500
  EXPECT_EQ(distance_evaluation(0.5, 0.5), 0.0);           // r_ball >= L_limit
  EXPECT_EQ(distance_evaluation(0.7, 0.5), 0.0);
}

TEST(PossessionEquations, Eq4AngleEvaluation) {
  const double limit = to_radians(90.0);
  EXPECT_NEAR(angle_evaluation(0.0, limit), 1.0, kEps);
  EXPECT_NEAR(angle_evaluation(to_radians(30.0), limit), 1.0 - 30.0 / 90.0, kEps);
  EXPECT_NEAR(angle_evaluation(to_radians(-30.0), limit), 1.0 - 30.0 / 90.0, kEps);  // |theta|
  EXPECT_NEAR(angle_evaluation(to_radians(90.0), limit), 0.0, kEps);  // |theta| <= limit: 0
  EXPECT_EQ(angle_evaluation(to_radians(100.0), limit), 0.0);
  EXPECT_EQ(angle_evaluation(kPi, limit), 0.0);
}

TEST(PossessionEquations, Eq5RobotEvaluationIsTheProduct) {
  const PossessionParams params;
  // Robot at the origin facing +x, ball at (0.2, 0.2): r = 0.28284, E_L = 1 - 0.28284 / 0.5 =
  // 0.43431; theta = 45 degrees, E_theta = 0.5; E_robot = 0.21716.
  const RobotPossessionEvaluation e =
      evaluate_robot(robot(3, true, Vec2(0.0, 0.0), 0.0), Vec2(0.2, 0.2), params);
  EXPECT_EQ(e.id, 3u);
  EXPECT_TRUE(e.ours);
  EXPECT_NEAR(e.distance, std::sqrt(0.08), kEps);
  EXPECT_NEAR(e.angle, kPi / 4.0, kEps);
  EXPECT_NEAR(e.e_distance, 1.0 - std::sqrt(0.08) / 0.5, kEps);
  EXPECT_NEAR(e.e_angle, 0.5, kEps);
  EXPECT_NEAR(e.e_robot, (1.0 - std::sqrt(0.08) / 0.5) * 0.5, kEps);
  EXPECT_NEAR(e.e_robot, 0.217157, 1e-6);

  // theta_ball is measured from the heading: facing +y, the ball at 45 degrees is 45 degrees
  // to the right (-45).
  const RobotPossessionEvaluation right =
      evaluate_robot(robot(1, false, Vec2(1.0, 1.0), kPi / 2.0), Vec2(1.1, 1.1), params);
  EXPECT_NEAR(right.angle, -kPi / 4.0, kEps);
  EXPECT_NEAR(right.e_angle, 0.5, kEps);

  // Behind the robot: E_theta = 0, so E_robot = 0 however close.
  const RobotPossessionEvaluation behind =
      evaluate_robot(robot(2, true, Vec2(0.0, 0.0), 0.0), Vec2(-0.1, 0.0), params);
  EXPECT_NEAR(behind.e_distance, 0.8, kEps);
  EXPECT_EQ(behind.e_robot, 0.0);
}

TEST(PossessionEquations, Eq7ComparesWithTheThreshold) {
  EXPECT_EQ(compare_teams(0.5, 0.4, 0.005), Possession::kFriend);
  EXPECT_EQ(compare_teams(0.4, 0.5, 0.005), Possession::kOpponent);
  EXPECT_EQ(compare_teams(0.5, 0.503, 0.005), Possession::kAmbiguous);
  EXPECT_EQ(compare_teams(0.0, 0.0, 0.005), Possession::kAmbiguous);
  // Exactly E_th apart is ambiguous (|E_f - E_o| <= E_th); binary fractions keep it exact.
  EXPECT_EQ(compare_teams(0.5, 0.5078125, 0.0078125), Possession::kAmbiguous);
  EXPECT_EQ(compare_teams(0.5078125, 0.5, 0.0078125), Possession::kAmbiguous);
  EXPECT_EQ(compare_teams(0.515625, 0.5, 0.0078125), Possession::kFriend);
}

TEST(PossessionEquations, Eq8KickIsTheCrossingOfVStop) {
  EXPECT_TRUE(kick_detected(0.31, 0.3, 0.3));  // V_n > V_stop, V_{n-1} <= V_stop
  EXPECT_TRUE(kick_detected(0.31, 0.2, 0.3));
  EXPECT_FALSE(kick_detected(0.31, 0.31, 0.3));  // already above
  EXPECT_FALSE(kick_detected(0.3, 0.29, 0.3));   // not above
}

TEST(PossessionEquations, Names) {
  EXPECT_EQ(to_string(Possession::kFriend), "friend");
  EXPECT_EQ(to_string(Possession::kOpponent), "opponent");
  EXPECT_EQ(to_string(Possession::kAmbiguous), "ambiguous");
}

// ---- the finder --------------------------------------------------------------------------------

TEST(PossessionFinder, FriendHoldingTheBall) {
  WorldState w = world_with_ball(Vec2(1.0, 0.0));
  // The ball at our robot's dribbler (0.075 + 0.0215 from its centre), the opponent 0.58 away.
  w.ours.push_back(robot(0, true, Vec2(1.0 - 0.0965, 0.0), 0.0));
  w.theirs.push_back(robot(4, false, Vec2(1.5, 0.3), kPi));
  PossessionFinder finder;
  EXPECT_EQ(finder.update(w), Possession::kFriend);
  EXPECT_TRUE(finder.report().evaluated);
  EXPECT_NEAR(finder.report().e_friend, 1.0 - 0.0965 / 0.5, 1e-12);  // E_theta = 1
  EXPECT_EQ(finder.report().e_opponent, 0.0);
  ASSERT_EQ(finder.friends().size(), 1u);
  ASSERT_EQ(finder.opponents().size(), 1u);
  EXPECT_EQ(finder.friends()[0].id, 0u);
  EXPECT_NEAR(finder.friends()[0].e_robot, 0.807, 1e-12);
  EXPECT_EQ(finder.opponents()[0].id, 4u);
  EXPECT_EQ(finder.opponents()[0].e_robot, 0.0);
}

TEST(PossessionFinder, OpponentCloserAndFacing) {
  WorldState w = world_with_ball(Vec2(1.0, 0.0));
  // Ours 0.3 away but looking sideways (the ball is 90 degrees off: E_theta = 0); theirs 0.2
  // away, facing it: E = 0.6.
  w.ours.push_back(robot(0, true, Vec2(0.7, 0.0), kPi / 2.0));
  w.theirs.push_back(robot(1, false, Vec2(1.2, 0.0), kPi));
  PossessionFinder finder;
  EXPECT_EQ(finder.update(w), Possession::kOpponent);
  EXPECT_NEAR(finder.report().e_friend, 0.0, 1e-12);
  EXPECT_NEAR(finder.report().e_opponent, 0.6, 1e-12);

  // Eq. (6): the team's best robot counts. A second robot of ours, close and facing, wins.
  w.ours.push_back(robot(2, true, Vec2(0.9, 0.0), 0.0));  // E = 0.8
  EXPECT_EQ(finder.update(w), Possession::kFriend);
  EXPECT_NEAR(finder.report().e_friend, 0.8, 1e-12);
}

TEST(PossessionFinder, EqualRatingsAreAmbiguous) {
  WorldState w = world_with_ball(Vec2(-1.0, 0.5));
  w.ours.push_back(robot(0, true, Vec2(-1.2, 0.5), 0.0));     // 0.2 away, facing: 0.6
  w.theirs.push_back(robot(0, false, Vec2(-0.8, 0.5), kPi));  // 0.2 away, facing: 0.6
  PossessionFinder finder;
  EXPECT_EQ(finder.update(w), Possession::kAmbiguous);
  EXPECT_TRUE(finder.report().evaluated);
  // Nobody near the ball is ambiguous as well.
  WorldState empty = world_with_ball(Vec2(2.0, -1.0));
  empty.ours.push_back(robot(0, true, Vec2(0.0, 0.0), 0.0));
  EXPECT_EQ(finder.update(empty), Possession::kAmbiguous);
}

TEST(PossessionFinder, SeedFilterCrossesVStopOnTheThirteenthTickOfA5MpsKick) {
  // From rest, V_n = 5 (1 - 0.995^n): n = 12 gives 0.291886, n = 13 gives 0.315427 > 0.3.
  PossessionParams per_update;
  per_update.time_constant = 0.0;  // the seed's literal eq. (2)
  PossessionFinder finder(per_update);
  WorldState w = world_with_ball(Vec2(0.0, 0.0));
  finder.update(w);
  EXPECT_EQ(finder.report().filtered_speed, 0.0);
  w.ball.velocity = Vec2(5.0, 0.0);
  for (int n = 1; n <= 12; ++n) {
    finder.update(w);
    EXPECT_NEAR(finder.report().filtered_speed, 5.0 * (1.0 - std::pow(0.995, n)), 1e-12);
    EXPECT_FALSE(finder.report().kick) << n;
    EXPECT_TRUE(finder.report().evaluated) << n;
  }
  EXPECT_NEAR(finder.report().filtered_speed, 0.291886, 1e-6);
  finder.update(w);
  EXPECT_NEAR(finder.report().filtered_speed, 0.315427, 1e-6);
  EXPECT_TRUE(finder.report().kick);
  EXPECT_TRUE(finder.report().holding);
  EXPECT_FALSE(finder.report().evaluated);
}

/// A fast filter (alpha = 0.5) so that V_n crosses V_stop on the kick's first tick: what is under
/// test is the retention rule of eq. (8), not the seed's filter lag.
PossessionParams fast_filter() {
  PossessionParams p;
  p.alpha = 0.5;
  p.time_constant = 0.0;
  return p;
}

TEST(PossessionFinder, KickKeepsThePreviousEstimateUntilTheBallSlowsDown) {
  PossessionFinder finder(fast_filter());
  WorldState w = world_with_ball(Vec2(0.0, 0.0));
  w.ours.push_back(robot(0, true, Vec2(-0.0965, 0.0), 0.0));  // holds the ball
  w.theirs.push_back(robot(1, false, Vec2(1.2, 0.0), kPi));   // waits down the line
  EXPECT_EQ(finder.update(w), Possession::kFriend);

  // Kick at 2 m/s: V = 0.5 * 2 = 1 > 0.3 after 0.0 -> eq. (8).
  w.ball.velocity = Vec2(2.0, 0.0);
  w.ball.position = Vec2(0.03, 0.0);
  EXPECT_EQ(finder.update(w), Possession::kFriend);
  EXPECT_TRUE(finder.report().kick);
  EXPECT_TRUE(finder.report().holding);

  // The ball passes right in front of the opponent, fast: still ours.
  w.ball.position = Vec2(1.0, 0.0);
  EXPECT_EQ(finder.update(w), Possession::kFriend);
  EXPECT_FALSE(finder.report().kick);
  EXPECT_TRUE(finder.report().holding);
  EXPECT_NEAR(finder.report().e_opponent, 0.6, 1e-12);  // rated, but not applied

  EXPECT_NEAR(finder.report().filtered_speed, 1.5, 1e-12);  // 0.5 * 2 + 0.5 * 1

  // The opponent stops it: V halves each tick, 1.5 -> 0.75 -> 0.375 -> 0.1875 <= 0.3.
  w.ball.velocity = Vec2::Zero();
  w.ball.position = Vec2(1.1, 0.0);
  EXPECT_EQ(finder.update(w), Possession::kFriend);
  EXPECT_NEAR(finder.report().filtered_speed, 0.75, 1e-12);
  EXPECT_EQ(finder.update(w), Possession::kFriend);
  EXPECT_NEAR(finder.report().filtered_speed, 0.375, 1e-12);
  EXPECT_TRUE(finder.report().holding);
  EXPECT_EQ(finder.update(w), Possession::kOpponent);  // eq. (7) again
  EXPECT_NEAR(finder.report().filtered_speed, 0.1875, 1e-12);
  EXPECT_TRUE(finder.report().evaluated);
}

TEST(PossessionFinder, BallOutOfTheFieldResets) {
  PossessionFinder finder(fast_filter());
  WorldState w = world_with_ball(Vec2(4.0, 2.8));
  w.ours.push_back(robot(0, true, Vec2(4.0 - 0.0965, 2.8), 0.0));
  EXPECT_EQ(finder.update(w), Possession::kFriend);
  w.ball.velocity = Vec2(3.0, 0.0);
  EXPECT_EQ(finder.update(w), Possession::kFriend);  // kicked: kept
  EXPECT_TRUE(finder.report().kick);

  // Over the goal line (x = 4.5; out once the centre is a ball radius past the line's outer
  // edge, 4.5 + 0.005 + 0.0215): still inside at 4.52, out at 4.53.
  w.ball.position = Vec2(4.52, 2.8);
  EXPECT_EQ(finder.update(w), Possession::kFriend);
  EXPECT_FALSE(finder.report().ball_out);
  w.ball.position = Vec2(4.53, 2.8);
  EXPECT_EQ(finder.update(w), Possession::kAmbiguous);
  EXPECT_TRUE(finder.report().ball_out);

  // Back in the field while still fast (no crossing of V_stop): the reset estimate stays.
  w.ball.position = Vec2(4.0, 2.8);
  EXPECT_EQ(finder.update(w), Possession::kAmbiguous);
  EXPECT_TRUE(finder.report().holding);
  // Slow again: V 2.8125 -> 1.41 -> 0.70 -> 0.35 (still held) -> 0.18, where eq. (7) decides.
  EXPECT_NEAR(finder.report().filtered_speed, 2.8125, 1e-12);
  w.ball.velocity = Vec2::Zero();
  for (int i = 0; i < 3; ++i) EXPECT_EQ(finder.update(w), Possession::kAmbiguous);
  EXPECT_EQ(finder.update(w), Possession::kFriend);
  EXPECT_TRUE(finder.report().evaluated);
}

TEST(PossessionFinder, BallOutOverTheCornerAsTheRefereeJudgesIt) {
  // FieldGeometry::ball_out is the referee's rule: 0.8 ball radii beyond both the goal line and
  // the touch line the ball is out (1.13 radii from the lines' corner), 0.6 radii beyond both it
  // is in (0.85 radii).
  PossessionFinder finder;
  const FieldGeometry field = FieldGeometry::division_b();
  const Vec2 corner = field.field_with_lines().max;
  const double r = field.ball_radius;
  finder.update(world_with_ball(corner + Vec2(0.6 * r, 0.6 * r)));
  EXPECT_FALSE(finder.report().ball_out);
  finder.update(world_with_ball(corner + Vec2(0.8 * r, 0.8 * r)));
  EXPECT_TRUE(finder.report().ball_out);
}

TEST(PossessionFinder, InvisibleBallKeepsEverything) {
  PossessionFinder finder;
  WorldState w = world_with_ball(Vec2(0.0, 0.0));
  w.ours.push_back(robot(0, true, Vec2(-0.1, 0.0), 0.0));
  EXPECT_EQ(finder.update(w), Possession::kFriend);
  const double v = finder.report().filtered_speed;
  w.ball.visible = false;
  w.ours.clear();
  w.theirs.push_back(robot(0, false, Vec2(0.1, 0.0), kPi));
  EXPECT_EQ(finder.update(w), Possession::kFriend);
  EXPECT_FALSE(finder.report().ball_visible);
  EXPECT_EQ(finder.report().filtered_speed, v);
}

TEST(PossessionFinder, FilterStartsAtTheFirstSpeedAndResetForgets) {
  PossessionFinder finder;
  WorldState w = world_with_ball(Vec2(0.0, 0.0), Vec2(2.0, 0.0));
  w.ours.push_back(robot(0, true, Vec2(-0.1, 0.0), 0.0));
  // A ball already moving: V_0 = 2 > V_stop, but no crossing, so no kick and no evaluation.
  EXPECT_EQ(finder.update(w), Possession::kAmbiguous);
  EXPECT_NEAR(finder.report().filtered_speed, 2.0, 1e-12);
  EXPECT_FALSE(finder.report().kick);
  EXPECT_TRUE(finder.report().holding);
  finder.reset();
  EXPECT_EQ(finder.estimate(), Possession::kAmbiguous);
  EXPECT_TRUE(finder.friends().empty());
  w.ball.velocity = Vec2::Zero();
  EXPECT_EQ(finder.update(w), Possession::kFriend);
}

/// A pass at the default settings, ticked at the AI's 66.7 Hz: the ball rests at the kicker's
/// dribbler for 0.5 s, is kicked at 4 m/s (the tracked speed rising over two ticks) and rolls
/// (0.5 m/s^2) to a robot facing it at `receiver_x` [m], which stops it within 0.1 s. The
/// tracked speed carries +-0.03 m/s of noise. Calls `check(time since the kick, estimate,
/// received: the time since the reception began, or a negative number before)`.
template <class Check>
void play_pass(bool receiver_ours, double receiver_x, Check check) {
  constexpr double kDt = 0.015, kKickSpeed = 4.0, kDeceleration = 0.5, kNoise = 0.03;
  constexpr double kStopTime = 0.1;
  PossessionFinder finder;
  WorldState w = world_with_ball(Vec2(-0.9, 0.0));
  w.ours.push_back(robot(0, true, Vec2(-1.0, 0.0), 0.0));
  w.theirs.push_back(robot(7, false, Vec2(0.0, 2.0), -kPi / 2.0));
  if (receiver_ours) {
    w.ours.push_back(robot(1, true, Vec2(receiver_x, 0.0), kPi));
  } else {
    w.theirs.push_back(robot(5, false, Vec2(receiver_x, 0.0), kPi));
  }
  const double stop_x = receiver_x - 0.1;  // at the receiver's dribbler
  double speed = 0.0, x = -0.9, kick = 0.5, received = -1.0;
  for (int n = 0; n < 200; ++n) {
    w.time = n * kDt;
    if (w.time >= kick) {
      const double k = w.time - kick;
      if (received < 0.0) {
        speed = k < 2 * kDt ? kKickSpeed * (k / kDt + 1) / 3.0 : speed - kDeceleration * kDt;
        if (x >= stop_x) received = w.time;
      } else {
        speed = std::max(0.0, speed - kDt * 4.0 / kStopTime);
      }
      x = std::min(stop_x, x + speed * kDt);
    }
    w.ball.position = Vec2(x, 0.0);
    w.ball.velocity = Vec2(speed + (n % 2 == 0 ? kNoise : -kNoise), 0.0);
    const Possession p = finder.update(w);
    if (w.time >= kick) check(w.time - kick, p, received < 0.0 ? -1.0 : w.time - received);
  }
}

TEST(PossessionFinder, AFriendlyPassStaysFriendFromKickToReception) {
  int checked = 0;
  play_pass(true, 1.0, [&](double since_kick, Possession p, double received) {
    EXPECT_EQ(p, Possession::kFriend) << since_kick << " s after the kick, " << received;
    ++checked;
  });
  EXPECT_GT(checked, 100);
}

TEST(PossessionFinder, AnInterceptionTurnsOpponentWithinAThirdOfASecond) {
  double turned = -1.0;
  play_pass(false, 0.3, [&](double, Possession p, double received) {
    if (received < 0.0) {
      EXPECT_NE(p, Possession::kOpponent);
    } else if (p == Possession::kOpponent && turned < 0.0) {
      turned = received;
    }
  });
  ASSERT_GE(turned, 0.0);
  EXPECT_LE(turned, 0.3);
}

TEST(PossessionFinder, TheSeedsPerTickFilterLosesThePass) {
  // Why the default is per time: alpha = 0.005 per 15 ms tick sees the kick 0.27 s late, when
  // the kicker is out of reach of the ball, and the pass turns ambiguous.
  PossessionParams seed;
  seed.time_constant = 0.0;
  PossessionFinder finder(seed);
  WorldState w = world_with_ball(Vec2(-0.9, 0.0));
  w.ours.push_back(robot(0, true, Vec2(-1.0, 0.0), 0.0));
  EXPECT_EQ(finder.update(w), Possession::kFriend);
  bool lost = false;
  for (int n = 1; n < 40; ++n) {
    w.ball.position.x() += 4.0 * 0.015;
    w.ball.velocity = Vec2(4.0, 0.0);
    lost = lost || finder.update(w) != Possession::kFriend;
  }
  EXPECT_TRUE(lost);
}

TEST(PossessionFinder, UpdateDoesNotAllocate) {
  PossessionFinder finder;
  WorldState w = world_with_ball(Vec2(0.0, 0.0), Vec2(0.1, 0.0));
  for (std::uint32_t id = 0; id <= kMaxRobotId; ++id) {
    w.ours.push_back(robot(id, true, Vec2(-0.1 * id, 0.5), 0.0));
    w.theirs.push_back(robot(id, false, Vec2(0.1 * id, -0.5), kPi));
  }
  finder.update(w);
  const test::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) {
    w.ball.position.x() += 0.001;
    finder.update(w);
  }
  EXPECT_EQ(counter.allocations(), 0u);
}

}  // namespace
}  // namespace susano::ai
