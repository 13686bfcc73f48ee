// A made-up Division A match for the AI's benchmarks (see made_up_match.cpp) and the CPU clock
// they measure with.
#pragma once

#include <cstdint>
#include <vector>

#include "common/observation.h"

namespace susano::ai::bench {

/// Every tick's observation (66.7 Hz, 60 s) of a made-up 11 v 11 Division A match.
std::vector<Observation> made_up_match(std::uint64_t seed);

/// [s] CPU time of the calling thread (a benchmark may read clocks: it measures, it plays no
/// match), so that other processes on a shared machine do not inflate a percentile.
double thread_cpu_seconds();

}  // namespace susano::ai::bench
