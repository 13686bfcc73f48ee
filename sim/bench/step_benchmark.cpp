// Microseconds per physics step: one rolling ball; 6 v 6 in Division B; 11 v 11 in Division A
// with moving, colliding robots; and the same 11 v 11 bodies in a bare Box2D world with no game
// logic, so that the cost of Susano's model over Box2D shows as a ratio.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include <box2d/b2_body.h>
#include <box2d/b2_circle_shape.h>
#include <box2d/b2_world.h>

#include "common/geometry.h"
#include "sim/field_bodies.h"
#include "sim/robot_body.h"
#include "sim/simulator.h"
#include "sim/units.h"

namespace susano::sim {
namespace {

// Controllers send commands every third 5 ms step, as in a match.
constexpr int kStepsPerCommand = 3;

// A scripted robot velocity: every robot weaves across the middle of the field so that robots
// meet and push each other [m/s, rad/s].
LocalVelocity scripted_velocity(double t, int index, TeamColor team) {
  const double phase = 0.37 * index + (team == TeamColor::kBlue ? 0.0 : 1.1);
  return {2.5 * std::sin(0.9 * t + phase), 1.5 * std::cos(1.3 * t + phase),
          4.0 * std::sin(0.5 * t + 2.0 * phase)};
}

Vec2 start_position(TeamColor team, int index, int robots_per_team) {
  const double side = team == TeamColor::kBlue ? -1.0 : 1.0;
  const double spacing = 6.0 / robots_per_team;
  return {side * (0.3 + 0.35 * index), -3.0 + spacing * index};
}

void setup_match_scene(Simulator& sim, int robots_per_team) {
  for (TeamColor team : kTeamColors) {
    for (int i = 0; i < robots_per_team; ++i) {
      const Vec2 p = start_position(team, i, robots_per_team);
      RobotTeleport t;
      t.id = {team, static_cast<std::uint32_t>(i)};
      t.x = p.x();
      t.y = p.y();
      t.orientation = team == TeamColor::kBlue ? 0.0 : 3.14159;
      t.present = true;
      (void)sim.teleport_robot(t);
    }
  }
  BallTeleport ball;
  ball.x = 0.0;
  ball.y = 0.0;
  ball.vx = 1.0;
  ball.vy = 0.5;
  (void)sim.teleport_ball(ball);
}

void send_scripted_commands(Simulator& sim, int robots_per_team) {
  for (TeamColor team : kTeamColors) {
    for (int i = 0; i < robots_per_team; ++i) {
      RobotCommand c;
      c.id = static_cast<std::uint32_t>(i);
      c.move = scripted_velocity(sim.time(), i, team);
      c.kick_speed = (i % 3 == 0) ? 4.0 : 0.0;
      c.dribbler_speed = (i % 3 == 1) ? 3000.0 : 0.0;
      (void)sim.command(team, c);
    }
  }
}

void run_match_scene(benchmark::State& state, Division division, int robots_per_team) {
  Simulator sim(SimConfig::for_division(division));
  setup_match_scene(sim, robots_per_team);
  int step = 0;
  for (auto _ : state) {
    if (step++ % kStepsPerCommand == 0) send_scripted_commands(sim, robots_per_team);
    sim.step();
    sim.clear_events();
  }
  state.counters["us_per_step"] = benchmark::Counter(
      static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::OneK::kIs1000);
  state.counters["realtime_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * sim.config().dt, benchmark::Counter::kIsRate);
}

void BM_OneRollingBall(benchmark::State& state) {
  Simulator sim(SimConfig::for_division(Division::kB));
  for (auto _ : state) {
    if (sim.ball().phase == BallPhase::kStopped) {
      BallTeleport kick;
      kick.x = -3.0;
      kick.y = 0.0;
      kick.vx = 2.5;
      kick.vy = 0.3;
      (void)sim.teleport_ball(kick);
    }
    sim.step();
  }
  state.counters["realtime_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * sim.config().dt, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OneRollingBall)->Unit(benchmark::kMicrosecond);

void BM_DivisionB_6v6(benchmark::State& state) {
  run_match_scene(state, Division::kB, 6);
}
BENCHMARK(BM_DivisionB_6v6)->Unit(benchmark::kMicrosecond);

void BM_DivisionA_11v11(benchmark::State& state) {
  run_match_scene(state, Division::kA, 11);
}
BENCHMARK(BM_DivisionA_11v11)->Unit(benchmark::kMicrosecond);

// The same bodies and fixtures as BM_DivisionA_11v11, in a plain b2World: no contact listener,
// no onboard controller (velocities are set directly), no ball model, kicker or dribbler.
void BM_BareBox2d_11v11(benchmark::State& state) {
  const SimConfig config = SimConfig::for_division(Division::kA);
  b2World world(b2Vec2(0.0f, 0.0f));
  world.SetAllowSleeping(false);
  create_field_bodies(world, config.geometry);
  constexpr int kRobots = 11;
  std::vector<std::pair<b2Body*, std::pair<TeamColor, int>>> robots;
  for (TeamColor team : kTeamColors) {
    for (int i = 0; i < kRobots; ++i) {
      const Vec2 p = start_position(team, i, kRobots);
      b2Body* body =
          create_robot_body(world, config.specs(team), static_cast<std::uint32_t>(robots.size()),
                            to_b2(p), team == TeamColor::kBlue ? 0.0f : 3.14159f);
      robots.push_back({body, {team, i}});
    }
  }
  // The ball as the simulator builds it, minus the model: a bullet circle.
  b2BodyDef ball_def;
  ball_def.type = b2_dynamicBody;
  ball_def.bullet = true;
  ball_def.position = b2Vec2(0.0f, 0.0f);
  ball_def.linearVelocity = to_b2(Vec2(1.0, 0.5));
  b2Body* ball = world.CreateBody(&ball_def);
  b2CircleShape circle;
  circle.m_radius = to_b2(config.ball_radius);
  ball->CreateFixture(&circle, 1.0f);

  const float dt = static_cast<float>(config.dt);
  double t = 0.0;
  int step = 0;
  for (auto _ : state) {
    if (step++ % kStepsPerCommand == 0) {
      for (auto& [body, who] : robots) {
        const LocalVelocity v = scripted_velocity(t, who.second, who.first);
        const float a = body->GetAngle();
        const double c = std::cos(a), s = std::sin(a);
        body->SetLinearVelocity(
            to_b2(Vec2(c * v.forward - s * v.left, s * v.forward + c * v.left)));
        body->SetAngularVelocity(static_cast<float>(v.angular));
      }
    }
    world.Step(dt, config.velocity_iterations, config.position_iterations);
    t += config.dt;
  }
}
BENCHMARK(BM_BareBox2d_11v11)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace susano::sim

BENCHMARK_MAIN();
