// The approach speed limit (rules 8.4.2): hand-computed limits, the cut of a velocity, and in
// lock-step a robot that an opponent keeps cutting in front of, which must never be the faster
// robot of a crash.
#include "ai/navigation/approach_speed_limit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ai/navigation/navigator.h"
#include "lockstep.h"
#include "realistic_vision.h"

namespace susano::ai {
namespace {

constexpr double kTolerance = 1e-12;

TEST(ApproachSpeedLimit, BrakesToTheContactSpeedOrTheClosingSpeed) {
  ApproachParams p;  // c = 0.6 m/s, s = 1.2 m/s, a = 3 m/s^2
  // Touching a standing robot: a closing speed of 1.2 m/s is no crash at all.
  EXPECT_NEAR(max_approach_speed(0.0, 0.0, p), 1.2, kTolerance);
  // 0.5 m from a standing robot: sqrt(1.2^2 + 2 * 3 * 0.5) = sqrt(4.44).
  EXPECT_NEAR(max_approach_speed(0.5, 0.0, p), std::sqrt(4.44), kTolerance);
  // An opponent coming at 1 m/s, touching: our own 0.6 m/s (it is then the faster by 0.4).
  EXPECT_NEAR(max_approach_speed(0.0, 1.0, p), 0.6, kTolerance);
  // ... 0.5 m away: u^2 + 2u(0.6 + 1) - 3 = 0, u = -1.6 + sqrt(2.56 + 3); the closing bound
  // sqrt(4.44) - 1 is lower.
  EXPECT_NEAR(max_approach_speed(0.5, 1.0, p), 0.6 - 1.6 + std::sqrt(5.56), kTolerance);
  // Behind an opponent moving away at 2 m/s, touching: sqrt(2^2 + 1.2^2) (it may brake as hard
  // as we do; we are then 1.2 m/s faster when it stands).
  EXPECT_NEAR(max_approach_speed(0.0, -2.0, p), std::sqrt(5.44), kTolerance);
  // ... 0.2 m behind it: sqrt(4 + 1.44 + 1.2).
  EXPECT_NEAR(max_approach_speed(0.2, -2.0, p), std::sqrt(6.64), kTolerance);
  // Overlapping hulls count as touching.
  EXPECT_NEAR(max_approach_speed(-0.01, 0.0, p), 1.2, kTolerance);
}

TEST(ApproachSpeedLimit, CutsOnlyThePartTowardsTheOpponent) {
  ApproachLimits limits;
  limits.add({Vec2(1.0, 0.0), 0.5});
  const Vec2 v = limits.apply(Vec2(2.0, 1.5));
  EXPECT_NEAR(v.x(), 0.5, kTolerance);
  EXPECT_NEAR(v.y(), 1.5, kTolerance);
  // Moving away is never cut.
  EXPECT_EQ(limits.apply(Vec2(-2.0, 0.3)), Vec2(-2.0, 0.3));
  // Two opponents at right angles: both parts cut.
  limits.add({Vec2(0.0, 1.0), 0.2});
  const Vec2 w = limits.apply(Vec2(2.0, 1.5));
  EXPECT_NEAR(w.x(), 0.5, kTolerance);
  EXPECT_NEAR(w.y(), 0.2, kTolerance);
}

TEST(ApproachSpeedLimit, OpponentsOutOfRangeOrNotFiniteGiveNoLimit) {
  ApproachParams p;
  std::vector<TrackedRobot> theirs(3);
  theirs[0].position = Vec2(0.18 + p.range + 0.1, 0.0);  // beyond the range
  theirs[1].position = Vec2(0.3, 0.0);                    // 0.12 m of gap, standing
  theirs[2].position = Vec2(std::nan(""), 0.0);
  ApproachLimits out;
  approach_limits(Vec2::Zero(), Vec2::Zero(), theirs, 0.0, 0.18, p, out);
  ASSERT_EQ(out.size(), 1);
  EXPECT_NEAR(out[0].direction.x(), 1.0, kTolerance);
  EXPECT_NEAR(out[0].max_speed, max_approach_speed(0.12, 0.0, p), kTolerance);
  // At 2 m/s towards it, the gap closes by 2 * reaction_time before braking takes hold.
  approach_limits(Vec2::Zero(), Vec2(2.0, 0.0), theirs, 0.0, 0.18, p, out);
  ASSERT_EQ(out.size(), 1);
  EXPECT_NEAR(out[0].max_speed, max_approach_speed(0.12 - 2.0 * p.reaction_time, 0.0, p),
              kTolerance);
}

TEST(ApproachSpeedLimit, KeepsTheTightestLimitsBeyondItsCapacity) {
  ApproachLimits limits;
  for (int i = 0; i < ApproachLimits::kMaxLimits; ++i) limits.add({Vec2(1.0, 0.0), 2.0});
  limits.add({Vec2(0.0, 1.0), 0.1});
  EXPECT_EQ(limits.size(), ApproachLimits::kMaxLimits);
  EXPECT_NEAR(limits.apply(Vec2(0.0, 1.0)).y(), 0.1, kTolerance);
}

/// Crashes in which our robot was the one at fault by the rules' judgement (8.4.2), from the
/// simulator's contacts: the speeds along the line of centres add up to more than 1.5 m/s and
/// ours is the higher by 0.3 m/s or more.
struct CrashCount {
  int contacts = 0;
  int ours_at_fault = 0;
  double worst_our_speed = 0.0;  // [m/s] ours along the line at a crash (sum above 1.5)
};

/// How the opponent gets in our robot's way in a run.
enum class Blocking {
  kCutIn,     // it heads for a point `ahead` metres ahead of our robot (a defender cutting in)
  kStop,      // it stops at `point` on our way (it arrives at its place as ours comes along)
  kContest,   // both robots race for a ball lying at `point` (ours contests it)
};

struct Blocker {
  Blocking blocking = Blocking::kCutIn;
  Vec2 start = Vec2::Zero();  // [m] where it starts
  double ahead = 0.0;         // [m] kCutIn
  Vec2 point = Vec2::Zero();  // [m] kStop, kContest
};

/// Our robot 0 drives from (-3, 0) to (3, 0) (kContest: to the ball) at full speed while
/// `blocker` gets in its way at up to 2 m/s. Division B, `realistic` vision (calibrated).
CrashCount run_blocked(const Blocker& blocker, const ApproachParams& approach) {
  testing::LockstepSetup setup;
  setup.division = Division::kB;
  setup.realism = testing::realistic_vision_calibrated();
  setup.tracking.window = 4;  // detections per robot fit: averages the noise
  testing::Lockstep run(setup);
  const bool contest = blocker.blocking == Blocking::kContest;
  run.place_robot(TeamColor::kBlue, 0, Vec2(-3.0, 0.0), 0.0);
  run.place_robot(TeamColor::kYellow, 0, blocker.start, 0.0);
  run.place_ball(contest ? blocker.point : Vec2(0.0, 2.5));
  NavigationParams params;
  params.approach = approach;
  Navigator nav(run.specs(), params);
  constexpr double kDuration = 4.0;         // [s]
  constexpr double kBlockerGain = 4.0;      // [1/s] its velocity per metre off its point
  constexpr double kBlockerSpeed = 2.0;     // [m/s]
  constexpr double kBlockerBrake = 3.0;     // [m/s^2] when it stops at its point
  constexpr double kCrashSpeed = 1.5;       // [m/s] rules 8.4.2
  constexpr double kDrawnDifference = 0.3;  // [m/s]
  CrashCount count;
  while (run.time() < kDuration) {
    run.tick([&](const WorldState& world, std::vector<RobotCommand>& out) {
      nav.begin_tick(world);
      MoveRequest request;
      request.target = contest ? blocker.point : Vec2(3.0, 0.0);
      request.constraints.contest_ball = contest;
      out.push_back(to_robot_command(0, nav.move(0, request), run.frame()));
    });
    const auto ours = run.sim().robot(RobotId{TeamColor::kBlue, 0});
    const auto theirs = run.sim().robot(RobotId{TeamColor::kYellow, 0});
    Vec2 v = Vec2::Zero();
    if (blocker.blocking == Blocking::kCutIn) {
      const Vec2 heading = ours->velocity.norm() > 0.1 ? Vec2(ours->velocity.normalized())
                                                       : Vec2(1.0, 0.0);
      v = kBlockerGain * (ours->position + blocker.ahead * heading - theirs->position);
    } else {
      const Vec2 to_go = blocker.point - theirs->position;
      const double distance = to_go.norm();
      if (distance > 1e-3) {
        v = to_go / distance *
            std::min(kBlockerGain * distance, std::sqrt(2.0 * kBlockerBrake * distance));
      }
    }
    if (v.norm() > kBlockerSpeed) v *= kBlockerSpeed / v.norm();
    RobotCommand command;
    command.id = 0;
    command.move = GlobalVelocity{v.x(), v.y(), 0.0};
    run.command_theirs(command);
    for (const sim::SimEvent& e : run.events()) {
      if (e.type != sim::SimEventType::kRobotCollision || e.robot.team == e.other.team) continue;
      ++count.contacts;
      const bool robot_is_ours = e.robot.team == TeamColor::kBlue;
      const double our_speed = robot_is_ours ? e.robot_speed : e.other_speed;
      const double their_speed = robot_is_ours ? e.other_speed : e.robot_speed;
      if (our_speed + their_speed <= kCrashSpeed) continue;
      count.worst_our_speed = std::max(count.worst_our_speed, our_speed);
      if (our_speed - their_speed >= kDrawnDifference) ++count.ours_at_fault;
    }
  }
  return count;
}

TEST(ApproachSpeedLimitLockstep, NeverTheFasterRobotWhenAnOpponentGetsInTheWay) {
  std::vector<Blocker> blockers;
  for (const Vec2& start : {Vec2(-1.5, 1.0), Vec2(-1.0, -1.0), Vec2(0.0, 1.5), Vec2(0.5, -0.8),
                            Vec2(1.0, 0.6), Vec2(1.5, -1.5)}) {
    for (double ahead : {0.3, 0.6, 1.0}) {
      blockers.push_back({Blocking::kCutIn, start, ahead, Vec2::Zero()});
    }
  }
  for (double x : {-1.5, -0.5, 0.5, 1.5}) {
    for (double y : {-1.6, -1.0, 1.3}) {
      // It stops on our way, a little to one side or the other.
      blockers.push_back({Blocking::kStop, Vec2(x, y), 0.0, Vec2(x, y > 0.0 ? 0.05 : -0.05)});
      // The ball lies a little off our way, nearer to us or to it.
      for (double share : {0.6, 0.8}) {
        blockers.push_back({Blocking::kContest, Vec2(x + 1.0, y), 0.0, Vec2(x, y * (1.0 - share))});
      }
    }
  }
  constexpr const char* kNames[] = {"cutting in", "stopping", "contesting"};
  ApproachParams off;
  off.range = -1.0;  // no opponent is ever in range: the limit is off
  int with_limit = 0;
  int without_limit = 0;
  double worst = 0.0;
  for (const Blocker& b : blockers) {
    const CrashCount on = run_blocked(b, ApproachParams{});
    const CrashCount unlimited = run_blocked(b, off);
    std::printf("  %s from (%.1f, %.1f): %d contacts, %d at fault (worst %.2f m/s); without "
                "the limit %d contacts, %d at fault\n",
                kNames[static_cast<int>(b.blocking)], b.start.x(), b.start.y(), on.contacts,
                on.ours_at_fault, on.worst_our_speed, unlimited.contacts,
                unlimited.ours_at_fault);
    with_limit += on.ours_at_fault;
    without_limit += unlimited.ours_at_fault;
    worst = std::max(worst, on.worst_our_speed);
  }
  EXPECT_EQ(with_limit, 0);
  // Meeting an opponent at 0.9 m/s or less along the line of centres can never be our foul.
  EXPECT_LE(worst, 0.9);
  // Some of the situations are ones in which navigation alone crashes (2 of the 54).
  EXPECT_GE(without_limit, 2);
}

}  // namespace
}  // namespace susano::ai
