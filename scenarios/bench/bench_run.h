// Runs a benchmark (or one shard of it) on worker threads: each match depends only on its job,
// so the result is the same for any number of workers, and the shards of a run merge to it.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "scenarios/bench/bench_result.h"
#include "scenarios/controller_registry.h"

namespace susano::scenarios {

/// Which matches keep their trace.
enum class TracesOf { kAll, kLosses };

struct BenchRunOptions {
  int jobs = 1;                  // worker threads
  std::optional<Shard> shard;    // nullopt: the whole run
  std::string traces_directory;  // empty: no traces
  TracesOf traces_of = TracesOf::kAll;
};

/// The trace file name of a match: "<opponent>_match<k>_seed<S>.trace.jsonl.gz".
std::string bench_trace_name(const BenchSettings& settings, const BenchJob& job);

/// Plays the matches. `on_record(done, total, record)` (may be empty) is called from the
/// calling thread in job order as the matches finish. Settings must pass check_bench_settings;
/// throws std::runtime_error when a match cannot be played or a trace cannot be written.
BenchResult run_bench(
    const BenchSettings& settings, const ControllerRegistry& registry,
    const BenchRunOptions& options,
    const std::function<void(std::size_t, std::size_t, const MatchRecord&)>& on_record = {});

}  // namespace susano::scenarios
