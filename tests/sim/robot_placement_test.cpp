// Robots are put only where they fit: a ball teleported "safely" among robots pushes them to
// free spots (never into each other), and a robot coming back after a card enters at a free
// spot beside the halfway line.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/controller.h"
#include "sim/match.h"
#include "sim/referee/game_events.h"
#include "sim/simulator.h"
#include "sim_test_util.h"

namespace susano::sim {
namespace {

using testing::division_b_config;
using testing::place_robot;

/// The closest two robots on the field come to each other [m] (centre to centre).
double closest_pair(std::span<const RobotState> robots) {
  double closest = 1e9;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    for (std::size_t j = i + 1; j < robots.size(); ++j) {
      closest = std::min(closest, (robots[i].position - robots[j].position).norm());
    }
  }
  return closest;
}

TEST(SafeBallTeleport, PushesRobotsToFreeSpotsNotIntoEachOther) {
  Simulator sim(division_b_config());
  const double r = sim.config().specs(TeamColor::kBlue).radius;
  const double rb = sim.config().ball_radius;
  // A ring of robots round the target, touching each other, and two on top of it.
  const Vec2 target(1.0, 0.5);
  std::uint32_t id = 0;
  for (int k = 0; k < 6; ++k) {
    const double a = k * 3.14159265358979 / 3.0;
    place_robot(sim, {TeamColor::kBlue, id++}, target.x() + 0.19 * std::cos(a),
                target.y() + 0.19 * std::sin(a), 0.0);
  }
  place_robot(sim, {TeamColor::kYellow, 0}, target.x() + 0.03, target.y(), 0.0);
  place_robot(sim, {TeamColor::kYellow, 1}, target.x() - 0.05, target.y() + 0.04, 0.0);
  BallTeleport t;
  t.x = target.x();
  t.y = target.y();
  t.vx = t.vy = 0.0;
  t.teleport_safely = true;
  ASSERT_FALSE(sim.teleport_ball(t).has_value());
  for (const RobotState& robot : sim.robots()) {
    EXPECT_GE((robot.position - target).norm(), r + rb) << robot.id.id;
  }
  EXPECT_GE(closest_pair(sim.robots()), 2.0 * r);
  // Box2D has nothing to pop apart: one step later nobody has moved.
  const std::vector<RobotState> before(sim.robots().begin(), sim.robots().end());
  sim.step();
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_LT((sim.robots()[i].position - before[i].position).norm(), 1e-4);
  }
}

/// A controller that sends nothing (robots stand still).
class StandStill : public Controller {
 public:
  std::string name() const override { return "stand-still"; }
  void tick(const Observation&, TeamCommand&) override {}
};

TEST(CardReentry, TheRobotEntersAtAFreeSpotBesideTheHalfwayLine) {
  MatchConfig config = MatchConfig::for_division(Division::kB);
  config.referee.rules.yellow_card_duration = 1.0;  // [s] of playing time
  config.duration = 60.0;
  StandStill blue, yellow;
  Match match(config, blue, yellow);
  const FieldGeometry& g = match.geometry();
  // Blue (on the negative half) enters at (-0.5, -(half width - 0.15)): block that spot and the
  // next one along the touch line.
  const double y = -(g.half_width() - 0.15);
  place_robot(match.simulator(), {TeamColor::kYellow, 4}, -0.5, y, 0.0);
  place_robot(match.simulator(), {TeamColor::kYellow, 5}, -0.75, y, 0.0);
  match.tick();
  match.referee().add_game_event(
      game_events::unsporting_behavior_minor(TeamColor::kBlue, "test: a yellow card"));
  match.tick();
  const auto blue_on_field = [&] {
    int n = 0;
    for (const RobotState& r : match.simulator().robots()) n += r.id.team == TeamColor::kBlue;
    return n;
  };
  ASSERT_EQ(blue_on_field(), g.max_robots_per_team - 1);  // sent off
  // Play until the card expired and the robot is back in the next stoppage.
  ASSERT_TRUE(match.referee().set_command(Referee_Command_FORCE_START));
  for (int i = 0; i < 200; ++i) match.tick();
  ASSERT_TRUE(match.referee().set_command(Referee_Command_STOP));
  match.tick();
  ASSERT_EQ(blue_on_field(), g.max_robots_per_team);
  const double r = config.sim.specs(TeamColor::kBlue).radius;
  EXPECT_GE(closest_pair(match.simulator().robots()), 2.0 * r);
}

}  // namespace
}  // namespace susano::sim
