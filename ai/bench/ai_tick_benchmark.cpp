// Microseconds per tick of the whole Susano AI (SusanoAi::tick: tracker, possession, ball
// prediction, SuperStrategy, tactics, plays, navigation, annotations) for 11 robots against 11 in
// Division A in normal play, on the made-up match of the tracker benchmark; with the 99th
// percentile of the thread's CPU time per tick (target: 0.5 ms).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "ai/bench/made_up_match.h"
#include "ai/susano_ai.h"

namespace susano::ai {
namespace {

constexpr double kPercentile = 0.99;
constexpr double kMicroseconds = 1e6;

/// The made-up match's observations for blue, with the referee in normal play (FORCE_START).
std::vector<Observation> observations_in_play() {
  std::vector<Observation> observations = bench::made_up_match(1);
  Referee referee;
  referee.set_packet_timestamp(0);
  referee.set_stage(Referee_Stage_NORMAL_FIRST_HALF);
  referee.set_command(Referee_Command_FORCE_START);
  referee.set_command_counter(1);
  referee.set_command_timestamp(0);
  for (Referee_TeamInfo* team : {referee.mutable_yellow(), referee.mutable_blue()}) {
    team->set_name("bench");
    team->set_score(0);
    team->set_red_cards(0);
    team->set_yellow_cards(0);
    team->set_timeouts(4);
    team->set_timeout_time(300000000);
    team->set_goalkeeper(0);
  }
  for (Observation& o : observations) {
    o.own_color = TeamColor::kBlue;
    o.referee = referee;
  }
  return observations;
}

void BM_AiTick_DivisionA_11v11(benchmark::State& state) {
  const std::vector<Observation> observations = observations_in_play();
  auto ai = std::make_unique<SusanoAi>();
  TeamCommand command;
  std::size_t next = 0;
  std::vector<double> durations;  // [s] CPU time of each tick
  durations.reserve(1 << 20);
  for (auto _ : state) {
    if (next == observations.size()) {
      state.PauseTiming();
      ai = std::make_unique<SusanoAi>();
      next = 0;
      state.ResumeTiming();
    }
    command.clear();
    const double start = bench::thread_cpu_seconds();
    ai->tick(observations[next++], command);
    benchmark::DoNotOptimize(command.robots.data());
    durations.push_back(bench::thread_cpu_seconds() - start);
  }
  std::sort(durations.begin(), durations.end());
  const double p99 =
      durations.empty() ? 0.0
                        : durations[static_cast<std::size_t>(kPercentile * (durations.size() - 1))];
  state.counters["us_per_tick"] = benchmark::Counter(
      static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::OneK::kIs1000);
  state.counters["us_p99_cpu"] = p99 * kMicroseconds;
}
BENCHMARK(BM_AiTick_DivisionA_11v11)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace susano::ai
