// Microseconds per tracker update (Tracker::update: every camera's frames to the world state)
// for 11 v 11 robots in Division A seen by four cameras with overlaps, under the noise, misses,
// false balls and 45 ms delay of the `realistic` preset, a ball rolling, bouncing and chipped.
// The frames are made beforehand by a small generator (the benchmark measures the tracker, not
// a simulator), deterministic from a seed.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <random>
#include <vector>

#include "ai/bench/made_up_match.h"
#include "ai/tracking/tracker.h"
#include "common/field_geometry_proto.h"
#include "common/geometry.h"

namespace susano::ai {
namespace {

void BM_Tracker_DivisionA_11v11_FourCameras(benchmark::State& state) {
  const std::vector<Observation> observations = bench::made_up_match(1);
  Tracker tracker;
  std::size_t next = 0;
  std::vector<double> durations;  // [s] CPU time of each update, for the 99th percentile
  durations.reserve(1 << 20);
  for (auto _ : state) {
    if (next == observations.size()) {
      state.PauseTiming();
      tracker = Tracker();
      next = 0;
      state.ResumeTiming();
    }
    // This thread's CPU time (a benchmark may read clocks: it measures, it plays no match), so
    // that other processes on a shared machine do not inflate the percentile.
    const double start = bench::thread_cpu_seconds();
    const WorldState& world = tracker.update(observations[next++]);
    benchmark::DoNotOptimize(&world);
    durations.push_back(bench::thread_cpu_seconds() - start);
  }
  std::sort(durations.begin(), durations.end());
  constexpr double kPercentile = 0.99;
  const double p99 =
      durations.empty() ? 0.0
                        : durations[static_cast<std::size_t>(kPercentile * (durations.size() - 1))];
  state.counters["us_per_tick"] = benchmark::Counter(
      static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::OneK::kIs1000);
  state.counters["us_p99_cpu"] = p99 * 1e6;
}
BENCHMARK(BM_Tracker_DivisionA_11v11_FourCameras)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace susano::ai
