// The field's boundary walls have a height (0.1 m, rules 2.1.2): a rolling or low ball bounces
// off them, a chip above them leaves the field for good.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/simulator.h"
#include "sim_test_util.h"

namespace susano::sim {
namespace {

using testing::division_b_config;
using testing::place_ball;

constexpr double kG = 9.81;  // [m/s^2]

/// Runs until the ball stops or `seconds` passed; returns the farthest x the ball reached.
double farthest_x(Simulator& sim, double seconds) {
  double x = sim.ball().position.x();
  const int steps = static_cast<int>(std::lround(seconds / sim.config().dt));
  for (int i = 0; i < steps; ++i) {
    sim.step();
    x = std::max(x, sim.ball().position.x());
  }
  return x;
}

TEST(FieldWalls, ARollingBallBouncesOffTheEndWall) {
  Simulator sim(division_b_config());
  const FieldGeometry& g = sim.config().geometry;
  // Beside the goal, towards the end wall at +x.
  place_ball(sim, g.half_length() - 0.2, 1.5, 3.0, 0.0);
  const double reach = farthest_x(sim, 3.0);
  EXPECT_LT(reach, g.carpet_half_length());
  EXPECT_LT(sim.ball().position.x(), g.carpet_half_length() - g.ball_radius);
}

TEST(FieldWalls, AChipAboveTheWallLeavesTheField) {
  // The audit's case: a 7 m/s chip used to bounce off the end wall 0.73 m up.
  Simulator sim(division_b_config());
  const FieldGeometry& g = sim.config().geometry;
  const double v = 7.0 / std::sqrt(2.0);  // 45 degrees
  const double x0 = g.carpet_half_length() - 2.5;
  place_ball(sim, x0, 1.5, v, 0.0, 0.0, v);
  // Where it passes the wall it is far above 0.1 m.
  const double t_wall = (g.carpet_half_length() - x0) / v;
  ASSERT_GT(v * t_wall - 0.5 * kG * t_wall * t_wall, 2.0 * g.wall_height);
  farthest_x(sim, 3.0);
  EXPECT_GT(sim.ball().position.x(), g.carpet_half_length() + g.ball_radius);
}

TEST(FieldWalls, ABallBelowTheWallTopIsStopped) {
  // A low hop (apex 5 cm, below the 0.1 m wall) into the wall bounces back.
  Simulator sim(division_b_config());
  const FieldGeometry& g = sim.config().geometry;
  const double vz = std::sqrt(2.0 * kG * 0.05);
  place_ball(sim, g.carpet_half_length() - 0.15, 1.5, 2.0, 0.0, 0.0, vz);
  farthest_x(sim, 2.0);
  EXPECT_LT(sim.ball().position.x(), g.carpet_half_length() - g.ball_radius + 1e-3);
}

}  // namespace
}  // namespace susano::sim
