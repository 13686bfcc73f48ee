// A fixed scene of 22 robots with scripted commands and kicks for 60 simulated seconds: the final
// state hash must be the same on every run, and equal to the hash stored for this platform.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <box2d/b2_timer.h>
#include <box2d/b2_world.h>

#include "sim/simulator.h"
#include "sim_test_util.h"

namespace susano::sim {
namespace {

constexpr double kSceneSeconds = 60.0;
constexpr int kRobotsPerTeam = 11;
// Hash of the final state on x86-64 Debian 12 (gcc 12, libbox2d 2.4.1). If a deliberate change
// to the physics alters it, update it here and say why in the commit message.
constexpr std::uint64_t kStoredHash = 0xb141ef4731a3e768ull;

// The scripted scene: every robot drives a pattern of its own, kicks when it can, and dribbles
// now and then; the ball starts in the centre.
std::uint64_t run_scene() {
  Simulator sim(SimConfig::for_division(Division::kA));
  for (TeamColor team : kTeamColors) {
    const double side = team == TeamColor::kBlue ? -1.0 : 1.0;
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      testing::place_robot(sim, {team, static_cast<std::uint32_t>(i)}, side * (0.5 + 0.5 * i),
                           -4.0 + 0.8 * i, side > 0 ? 3.14159 : 0.0);
    }
  }
  testing::place_ball(sim, 0.0, 0.0, 0.0, 0.0);
  const int steps = static_cast<int>(std::lround(kSceneSeconds / sim.config().dt));
  for (int step = 0; step < steps; ++step) {
    const double t = sim.time();
    // Commands at the vision rate, as a controller would send them.
    if (step % 3 == 0) {
      for (TeamColor team : kTeamColors) {
        for (int i = 0; i < kRobotsPerTeam; ++i) {
          RobotCommand c;
          c.id = static_cast<std::uint32_t>(i);
          const double phase = 0.37 * i + (team == TeamColor::kBlue ? 0.0 : 1.1);
          c.move = LocalVelocity{2.5 * std::sin(0.9 * t + phase), 1.5 * std::cos(1.3 * t + phase),
                                 4.0 * std::sin(0.5 * t + 2.0 * phase)};
          c.kick_speed = (i % 3 == 0) ? 5.0 : 0.0;
          c.kick_angle = (i % 6 == 3) ? 45.0 : 0.0;
          c.dribbler_speed = (i % 3 == 1) ? 3000.0 : 0.0;
          EXPECT_FALSE(sim.command(team, c).has_value());
        }
      }
    }
    sim.step();
    sim.clear_events();
  }
  return sim.state_hash();
}

TEST(Determinism, SameSceneSameHash) {
  const std::uint64_t first = run_scene();
  const std::uint64_t second = run_scene();
  EXPECT_EQ(first, second);
  std::printf("final state hash: 0x%016llx\n", static_cast<unsigned long long>(first));
  EXPECT_EQ(first, kStoredHash) << "the physics changed on this platform (see kStoredHash)";
}

// sim/box2d_timer.cpp replaces Box2D's profiling timer with a no-op; the stored hash above is the
// same as with the library's timer, so the physics does not depend on it. Box2D's profile reads
// zero only when the replacement is linked in and called instead of the library's.
TEST(Determinism, Box2dProfilingTimerIsReplaced) {
  Simulator sim(testing::division_b_config());
  testing::place_ball(sim, 0.0, 0.0, 1.0, 0.0);
  for (int i = 0; i < 10; ++i) sim.step();
  const b2Profile& profile = sim.world().GetProfile();
  EXPECT_EQ(profile.step, 0.0f);
  EXPECT_EQ(profile.solve, 0.0f);
  b2Timer timer;
  EXPECT_EQ(timer.GetMilliseconds(), 0.0f);
}

TEST(Determinism, HashSeesEveryStep) {
  Simulator sim(testing::division_b_config());
  testing::place_ball(sim, 0.0, 0.0, 1.0, 0.0);
  const std::uint64_t before = sim.state_hash();
  sim.step();
  EXPECT_NE(sim.state_hash(), before);
}

}  // namespace
}  // namespace susano::sim
