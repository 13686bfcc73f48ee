#include "scenarios/bench/bench_run.h"

#include <chrono>
#include <filesystem>
#include <system_error>

#include "scenarios/bench/bench_match.h"
#include "scenarios/runner/ordered_jobs.h"

namespace susano::scenarios {

std::string bench_trace_name(const BenchSettings& settings, const BenchJob& job) {
  return settings.opponents.at(job.opponent) + "_match" + std::to_string(job.index) + "_seed" +
         std::to_string(job.seed) + ".trace.jsonl.gz";
}

BenchResult run_bench(
    const BenchSettings& settings, const ControllerRegistry& registry,
    const BenchRunOptions& options,
    const std::function<void(std::size_t, std::size_t, const MatchRecord&)>& on_record) {
  const Shard shard = options.shard.value_or(Shard{1, 1});
  const std::vector<std::size_t> jobs = shard_jobs(settings, shard);
  if (!options.traces_directory.empty()) {
    std::error_code error;
    std::filesystem::create_directories(options.traces_directory, error);
    if (error) {
      throw std::runtime_error("cannot create the traces directory " + options.traces_directory +
                               ": " + error.message());
    }
  }
  const std::function<MatchRecord(std::size_t)> work = [&](std::size_t i) {
    const BenchJob job = bench_job(settings, jobs[i]);
    std::optional<std::string> trace;
    if (!options.traces_directory.empty()) {
      trace = (std::filesystem::path(options.traces_directory) / bench_trace_name(settings, job))
                  .string();
    }
    MatchRecord record = play_bench_match(settings, job, registry, trace);
    if (trace && options.traces_of == TracesOf::kLosses && match_outcome(record) >= 0) {
      std::error_code ignored;  // a trace that cannot be removed is only clutter
      std::filesystem::remove(*trace, ignored);
    }
    return record;
  };
  std::function<void(std::size_t, const MatchRecord&)> hand_out;
  if (on_record) {
    hand_out = [&](std::size_t i, const MatchRecord& r) { on_record(i + 1, jobs.size(), r); };
  }
  const auto start = std::chrono::steady_clock::now();  // wall time for the report only
  std::vector<MatchRecord> records =
      run_in_order<MatchRecord>(jobs.size(), options.jobs, work, hand_out);
  BenchTimings timings;
  timings.jobs = options.jobs;
  timings.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::optional<Shard> kept;
  if (options.shard && options.shard->count > 1) kept = options.shard;
  return make_bench_result(settings, kept, std::move(records), timings);
}

}  // namespace susano::scenarios
