// Bang-bang trajectories: one axis against hand-computed phases, two axes synchronised, the
// two-part path. Times agree with ai/bang_bang.h, which has its own hand-computed tests.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "ai/bang_bang.h"
#include "ai/navigation/path.h"
#include "ai/navigation/trajectory_1d.h"
#include "ai/navigation/trajectory_2d.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-9;

/// 3 m/s^2 both ways, 3 m/s.
BangBangLimits symmetric() {
  return {3.0, 3.0, 3.0};
}

TEST(Trajectory1D, RestToRestTriangle) {
  // 1 m at 3 m/s^2: 0.5 m speeding up for sqrt(1/3) s to sqrt(3) m/s, 0.5 m braking.
  const Trajectory1D t = Trajectory1D::plan(0.0, 0.0, 1.0, symmetric());
  const double half = std::sqrt(1.0 / 3.0);
  EXPECT_NEAR(t.duration(), 2.0 * half, kEps);
  EXPECT_EQ(t.phase_count(), 2);
  EXPECT_NEAR(t.position(half), 0.5, kEps);
  EXPECT_NEAR(t.velocity(half), std::sqrt(3.0), kEps);
  EXPECT_NEAR(t.acceleration(0.1), 3.0, kEps);
  EXPECT_NEAR(t.acceleration(half + 0.1), -3.0, kEps);
  EXPECT_EQ(t.position(t.duration()), 1.0);
  EXPECT_EQ(t.velocity(t.duration() + 1.0), 0.0);
  EXPECT_EQ(t.position(-1.0), 0.0);
}

TEST(Trajectory1D, SpeedUpSlowerThanBraking) {
  // 0.1 m at 3 up, 6 down: v_p^2 = 2 * 3 * 6 * 0.1 / 9 = 0.4; up for v_p / 3, down for v_p / 6;
  // the peak is v_p^2 / (2 * 3) = 1/15 m along.
  const Trajectory1D t = Trajectory1D::plan(2.0, 0.0, 2.1, BangBangLimits{3.0, 6.0, 3.0});
  const double vp = std::sqrt(0.4);
  EXPECT_NEAR(t.duration(), vp / 3.0 + vp / 6.0, kEps);
  EXPECT_NEAR(t.position(vp / 3.0), 2.0 + 1.0 / 15.0, kEps);
  EXPECT_NEAR(t.velocity(vp / 3.0), vp, kEps);
}

TEST(Trajectory1D, TrapezoidCruisesAtMaxSpeed) {
  // 5 m: 1 s up (1.5 m), 2/3 s at 3 m/s (2 m), 1 s down (1.5 m).
  const Trajectory1D t = Trajectory1D::plan(0.0, 0.0, 5.0, symmetric());
  EXPECT_EQ(t.phase_count(), 3);
  EXPECT_NEAR(t.duration(), 2.0 + 2.0 / 3.0, kEps);
  EXPECT_NEAR(t.velocity(1.5), 3.0, kEps);
  EXPECT_NEAR(t.position(1.5), 1.5 + 0.5 * 3.0, kEps);
  EXPECT_NEAR(t.acceleration(1.5), 0.0, kEps);
}

TEST(Trajectory1D, NegativeDirectionMirrors) {
  const Trajectory1D t = Trajectory1D::plan(0.0, 0.0, -5.0, symmetric());
  EXPECT_NEAR(t.duration(), 2.0 + 2.0 / 3.0, kEps);
  EXPECT_NEAR(t.velocity(1.5), -3.0, kEps);
  EXPECT_NEAR(t.position(1.5), -3.0, kEps);
}

TEST(Trajectory1D, MovingAwayBrakesFirst) {
  // 1 m ahead, moving away at 1 m/s: 1/3 s braking to -1/6 m, then 7/6 m from rest.
  const Trajectory1D t = Trajectory1D::plan(0.0, -1.0, 1.0, symmetric());
  EXPECT_NEAR(t.duration(), 1.0 / 3.0 + 2.0 * std::sqrt((7.0 / 6.0) / 3.0), kEps);
  EXPECT_NEAR(t.position(1.0 / 3.0), -1.0 / 6.0, kEps);
  EXPECT_NEAR(t.velocity(1.0 / 3.0), 0.0, kEps);
}

TEST(Trajectory1D, TooFastOvershootsAndComesBack) {
  // 0.1 m from 2 m/s at 3: braking takes 2/3 s and 2/3 m, then 0.5667 m back.
  const Trajectory1D t = Trajectory1D::plan(0.0, 2.0, 0.1, symmetric());
  const double back = 2.0 / 3.0 - 0.1;
  EXPECT_NEAR(t.duration(), 2.0 / 3.0 + 2.0 * std::sqrt(back / 3.0), kEps);
  EXPECT_NEAR(t.position(2.0 / 3.0), 2.0 / 3.0, kEps);
  EXPECT_NEAR(t.final_position(), 0.1, kEps);
}

TEST(Trajectory1D, EmergencyBrakeStopsOnThePointInstead) {
  // 0.3 m from 2 m/s: 3 m/s^2 would need 2/3 m; 4 / 0.6 = 6.667 m/s^2 stops on the point, within
  // an emergency brake of 10, in 2 * 0.3 / 2 = 0.3 s.
  const Trajectory1D t = Trajectory1D::plan(0.0, 2.0, 0.3, symmetric(), 10.0);
  EXPECT_EQ(t.phase_count(), 1);
  EXPECT_NEAR(t.duration(), 0.3, kEps);
  EXPECT_NEAR(t.acceleration(0.1), -4.0 / 0.6, kEps);
  for (double s = 0.0; s <= 0.3; s += 0.01) EXPECT_LE(t.position(s), 0.3 + kEps);
  EXPECT_NEAR(Trajectory1D::time(0.0, 2.0, 0.3, symmetric(), 10.0), 0.3, kEps);
  // 0.1 m would need 20 m/s^2: it overshoots as without an emergency brake.
  const Trajectory1D over = Trajectory1D::plan(0.0, 2.0, 0.1, symmetric(), 10.0);
  EXPECT_NEAR(over.position(2.0 / 3.0), 2.0 / 3.0, kEps);
  // Stopping at the nominal brake fits: the emergency brake is not used.
  const Trajectory1D fits = Trajectory1D::plan(0.0, 1.0, 1.0, symmetric(), 10.0);
  EXPECT_NEAR(fits.duration(), bang_bang_time(1.0, 1.0, symmetric()), kEps);
}

TEST(Trajectory1D, AboveMaxSpeedSlowsDownFirst) {
  // 10 m from 4 m/s with a 3 m/s cap, braking at 6 (as the bang_bang test): 3.5556 s.
  const Trajectory1D t = Trajectory1D::plan(0.0, 4.0, 10.0, BangBangLimits{3.0, 6.0, 3.0});
  EXPECT_NEAR(t.duration(), 1.0 / 6.0 + (10.0 - 7.0 / 12.0 - 0.75) / 3.0 + 0.5, kEps);
  EXPECT_NEAR(t.velocity(1.0 / 6.0), 3.0, kEps);
}

TEST(Trajectory1D, AgreesWithBangBangTimeAndIsContinuous) {
  // A deterministic sweep over distances, speeds and limits.
  const BangBangLimits limits[] = {{3.0, 6.0, 3.0}, {2.0, 2.0, 1.5}, {0.5, 4.0, 2.0}};
  for (const BangBangLimits& l : limits) {
    for (double s = -4.0; s <= 4.0; s += 0.37) {
      for (double v = -3.5; v <= 3.5; v += 0.45) {
        const Trajectory1D t = Trajectory1D::plan(0.5, v, 0.5 + s, l);
        EXPECT_NEAR(t.duration(), bang_bang_time(s, v, l), 1e-9) << s << " " << v;
        EXPECT_NEAR(Trajectory1D::time(0.5, v, 0.5 + s, l), t.duration(), 1e-12);
        EXPECT_NEAR(t.velocity(0.0), v, 1e-12);
        // Continuous in position and velocity, ending on the target at rest.
        const double dt = 1e-3;
        double last_p = t.position(0.0), last_v = t.velocity(0.0);
        for (double tau = dt; tau <= t.duration() + 2 * dt; tau += dt) {
          const double p = t.position(tau), vel = t.velocity(tau);
          EXPECT_LT(std::abs(p - last_p), 4.0 * dt + 1e-9);
          EXPECT_LT(std::abs(vel - last_v), 6.0 * dt + 1e-9);
          last_p = p;
          last_v = vel;
        }
        EXPECT_NEAR(last_p, 0.5 + s, 1e-6);
      }
    }
  }
}

TEST(Trajectory1D, DegenerateInputsRest) {
  const Trajectory1D none = Trajectory1D::plan(1.0, 0.0, 1.0, symmetric());
  EXPECT_EQ(none.duration(), 0.0);
  EXPECT_EQ(none.position(0.5), 1.0);
  const Trajectory1D unusable = Trajectory1D::plan(1.0, 2.0, 3.0, BangBangLimits{0.0, 3.0, 3.0});
  EXPECT_EQ(unusable.duration(), 0.0);
  EXPECT_EQ(unusable.position(1.0), 1.0);
  EXPECT_EQ(unusable.velocity(0.0), 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Trajectory1D bad = Trajectory1D::plan(nan, nan, 1.0, symmetric());
  EXPECT_NEAR(bad.duration(), 2.0 * std::sqrt(1.0 / 3.0), kEps);
  EXPECT_TRUE(std::isfinite(bad.position(0.3)));
}

TEST(Trajectory2D, FromRestIsTheStraightLine) {
  // (0, 0) to (3, 4): 5 m, the trapezoid of the one-axis test.
  const Trajectory2D t =
      Trajectory2D::plan(Vec2::Zero(), Vec2::Zero(), Vec2(3.0, 4.0), symmetric());
  EXPECT_NEAR(t.duration(), 2.0 + 2.0 / 3.0, 1e-4);
  for (double tau = 0.0; tau <= t.duration(); tau += 0.05) {
    const Vec2 p = t.position(tau);
    EXPECT_NEAR(cross(p, Vec2(3.0, 4.0)), 0.0, 1e-3);
    EXPECT_LE(t.velocity(tau).norm(), 3.0 + 1e-6);
  }
  EXPECT_NEAR(t.velocity(1.5).norm(), 3.0, 1e-3);
  EXPECT_TRUE(t.final_position().isApprox(Vec2(3.0, 4.0)));
}

TEST(Trajectory2D, IdleAxisStaysPut) {
  const Trajectory2D t =
      Trajectory2D::plan(Vec2(1.0, -2.0), Vec2::Zero(), Vec2(3.0, -2.0), symmetric());
  EXPECT_NEAR(t.duration(), 2.0 * std::sqrt(2.0 / 3.0), kEps);
  for (double tau = 0.0; tau <= t.duration(); tau += 0.1) EXPECT_EQ(t.position(tau).y(), -2.0);
}

TEST(Trajectory2D, AgreesWithTheSynchronisedTimeAndStaysWithinLimits) {
  RobotLimits robot;  // 3 up, 6 down, 3 m/s
  const BangBangLimits l = bang_bang_limits(robot);
  const Vec2 velocities[] = {{0.0, 0.0}, {2.0, 0.0}, {0.0, -2.5}, {-1.5, 1.5}, {2.9, 0.5}};
  const Vec2 targets[] = {{1.0, 0.0}, {-2.0, 3.0}, {0.2, 0.1}, {4.0, -4.0}};
  for (const Vec2& v : velocities) {
    for (const Vec2& target : targets) {
      const Trajectory2D t = Trajectory2D::plan(Vec2::Zero(), v, target, l);
      EXPECT_NEAR(t.duration(), bang_bang_time_2d(Vec2::Zero(), target, v, robot), 1e-3);
      // Both axes end together (unless one has nothing to do) and on the target.
      if (v.y() != 0.0 || target.y() != 0.0) {
        EXPECT_NEAR(t.x().duration(), t.y().duration(), 1e-3);
      }
      EXPECT_TRUE(t.final_position().isApprox(target));
      for (double tau = 0.0; tau <= t.duration(); tau += 0.02) {
        // The split keeps the acceleration within the larger limit and the speed within the cap
        // once it is below it.
        EXPECT_LE(t.acceleration(tau).norm(), 6.0 + 1e-9);
        if (v.norm() <= 3.0) {
          EXPECT_LE(t.velocity(tau).norm(), 3.0 + 1e-6);
        }
      }
    }
  }
}

TEST(Trajectory2D, DurationBoundIsBelowTheDurationAndClose) {
  // The planner skips a candidate whose bound cannot beat the best: the bound must never exceed
  // the duration (or a better candidate could be skipped), with and without an emergency brake,
  // from rest, moving away, too fast to stop, above the cap, along one axis.
  RobotLimits robot;
  const BangBangLimits l = bang_bang_limits(robot);
  const Vec2 velocities[] = {{0.0, 0.0}, {2.0, 0.0},  {0.0, -2.5}, {-1.5, 1.5},
                             {2.9, 0.5}, {4.0, -1.0}, {-3.5, -3.0}};
  const Vec2 targets[] = {{1.0, 0.0}, {-2.0, 3.0}, {0.2, 0.1}, {4.0, -4.0}, {0.0, 0.3}, {0.0, 0.0}};
  for (double emergency : {0.0, 9.0}) {
    for (const Vec2& v : velocities) {
      for (const Vec2& target : targets) {
        const Vec2 start(0.5, -0.25);
        const Vec2 goal = start + target;
        const double duration = Trajectory2D::plan(start, v, goal, l, emergency).duration();
        const double bound = Trajectory2D::duration_bound(start, v, goal, l, emergency);
        EXPECT_LE(bound, duration);
        EXPECT_GE(bound, 0.0);
        // From rest the first guess is the split itself.
        if (v == Vec2::Zero()) {
          EXPECT_NEAR(bound, duration, 1e-6);
        }
      }
    }
  }
  EXPECT_EQ(Trajectory2D::duration_bound(Vec2::Zero(), Vec2::Zero(), Vec2(1.0, 1.0),
                                         BangBangLimits{0.0, 0.0, 0.0}),
            0.0);
}

TEST(Path, DetourSwitchesContinuously) {
  const Trajectory2D first =
      Trajectory2D::plan(Vec2::Zero(), Vec2::Zero(), Vec2(1.0, 1.0), symmetric());
  const double ts = 0.4;
  const Trajectory2D second =
      Trajectory2D::plan(first.position(ts), first.velocity(ts), Vec2(3.0, 0.0), symmetric());
  const Path p = Path::detour(first, ts, second);
  EXPECT_TRUE(p.is_detour());
  EXPECT_EQ(p.switch_time(), ts);
  EXPECT_NEAR(p.duration(), ts + second.duration(), kEps);
  EXPECT_TRUE(p.position(ts - 1e-9).isApprox(p.position(ts), 1e-6));
  EXPECT_TRUE(p.velocity(ts - 1e-9).isApprox(p.velocity(ts), 1e-6));
  EXPECT_TRUE(p.final_position().isApprox(Vec2(3.0, 0.0)));
  EXPECT_TRUE(p.sub_destination().isApprox(Vec2(1.0, 1.0)));
  const Path d = Path::direct(first);
  EXPECT_FALSE(d.is_detour());
  EXPECT_TRUE(std::isinf(d.switch_time()));
  EXPECT_EQ(d.duration(), first.duration());
}

TEST(Path, SamplesAsPositionDoes) {
  const Trajectory2D first =
      Trajectory2D::plan(Vec2::Zero(), Vec2(1.0, -0.5), Vec2(1.0, 1.0), symmetric());
  const double ts = 0.45;
  const Trajectory2D second =
      Trajectory2D::plan(first.position(ts), first.velocity(ts), Vec2(-2.0, 0.5), symmetric());
  std::vector<double> times;
  for (double t = -0.1; t < 6.0; t += 0.07) times.push_back(t);
  const int n = static_cast<int>(times.size());
  std::vector<Vec2> out(times.size());
  std::vector<double> scratch(times.size());
  for (const Path& p : {Path::detour(first, ts, second), Path::direct(first)}) {
    p.sample(times.data(), n, out.data(), scratch.data());
    for (int k = 0; k < n; ++k) {
      EXPECT_EQ(out[static_cast<std::size_t>(k)], p.position(times[static_cast<std::size_t>(k)]))
          << k;
    }
  }
}

}  // namespace
}  // namespace susano::ai
