// Microseconds per vision tick (capture of every camera's frame, then delivery of what has
// arrived), for 11 v 11 in Division A (four cameras) and 6 v 6 in Division B (two cameras),
// with the `none` and `realistic` presets.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "sim/realism.h"
#include "sim/vision.h"

namespace susano::sim {
namespace {

constexpr double kTick = 0.015;  // [s] every third 5 ms physics step

void run_vision(benchmark::State& state, Division division, int robots_per_team,
                const VisionRealism& realism) {
  const FieldGeometry field = FieldGeometry::for_division(division);
  Vision vision(default_cameras(field, division), realism, field, ball_presets::erforce_field(), 1);
  std::vector<RobotState> robots;
  for (TeamColor team : kTeamColors) {
    const double side = team == TeamColor::kBlue ? -1.0 : 1.0;
    for (int i = 0; i < robots_per_team; ++i) {
      RobotState r;
      r.id = {team, static_cast<std::uint32_t>(i)};
      r.position = {side * (0.3 + 0.35 * i), -3.0 + 6.0 / robots_per_team * i};
      robots.push_back(r);
    }
  }
  BallState ball;
  std::vector<SSL_WrapperPacket> packets;
  packets.reserve(64);
  double t = 0.0;
  for (auto _ : state) {
    // Everything moves a little, as in a match.
    for (RobotState& r : robots) {
      r.position.x() += 0.01 * std::sin(t + r.id.id);
      r.orientation = normalize_angle(r.orientation + 0.05);
    }
    ball.position = {2.0 * std::sin(0.5 * t), 1.5 * std::cos(0.3 * t)};
    vision.capture(t, ball, robots);
    packets.clear();
    vision.deliver(t, packets);
    benchmark::DoNotOptimize(packets.data());
    t += kTick;
  }
  state.counters["us_per_tick"] = benchmark::Counter(
      static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::OneK::kIs1000);
}

void BM_Vision_DivisionA_11v11_None(benchmark::State& state) {
  run_vision(state, Division::kA, 11, realism_presets::none().vision);
}
BENCHMARK(BM_Vision_DivisionA_11v11_None)->Unit(benchmark::kMicrosecond);

void BM_Vision_DivisionA_11v11_Realistic(benchmark::State& state) {
  run_vision(state, Division::kA, 11, realism_presets::realistic().vision);
}
BENCHMARK(BM_Vision_DivisionA_11v11_Realistic)->Unit(benchmark::kMicrosecond);

void BM_Vision_DivisionB_6v6_Realistic(benchmark::State& state) {
  run_vision(state, Division::kB, 6, realism_presets::realistic().vision);
}
BENCHMARK(BM_Vision_DivisionB_6v6_Realistic)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace susano::sim
