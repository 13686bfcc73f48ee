#include "scenarios/runner/batch_run.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace susano::scenarios {

std::vector<RunResult> run_batch(const std::vector<Scenario>& scenarios,
                                 const ControllerRegistry& registry, const BatchOptions& options,
                                 const std::function<void(const RunResult&)>& on_result) {
  const std::size_t seeds = static_cast<std::size_t>(std::max(1, options.seeds));
  const std::size_t total = scenarios.size() * seeds;
  std::vector<RunResult> results(total);
  std::vector<char> done(total, 0);
  std::mutex mutex;
  std::condition_variable ready;
  std::atomic<std::size_t> next{0};

  const auto work = [&] {
    while (true) {
      const std::size_t job = next.fetch_add(1);
      if (job >= total) return;
      RunOptions run;
      run.seed = job % seeds + 1;
      run.realism_preset = options.realism_preset;
      RunResult r = run_scenario(scenarios[job / seeds], registry, run);
      {
        const std::lock_guard<std::mutex> lock(mutex);
        results[job] = std::move(r);
        done[job] = 1;
      }
      ready.notify_one();
    }
  };

  const std::size_t workers =
      std::min<std::size_t>(static_cast<std::size_t>(std::max(1, options.jobs)), total);
  std::vector<std::thread> threads;
  threads.reserve(workers);
  for (std::size_t i = 0; i < workers; ++i) threads.emplace_back(work);

  // Hand the results out in job order.
  for (std::size_t job = 0; job < total; ++job) {
    std::unique_lock<std::mutex> lock(mutex);
    ready.wait(lock, [&] { return done[job] != 0; });
    lock.unlock();
    if (on_result) on_result(results[job]);
  }
  for (std::thread& t : threads) t.join();
  return results;
}

std::vector<ScenarioTally> tally(const std::vector<RunResult>& results) {
  std::vector<ScenarioTally> out;
  for (const RunResult& r : results) {
    auto it = std::find_if(out.begin(), out.end(),
                           [&](const ScenarioTally& t) { return t.path == r.path; });
    if (it == out.end()) {
      out.push_back(ScenarioTally{r.name, r.path, r.expected_to_fail, 0, 0, 0});
      it = out.end() - 1;
    }
    ++it->runs;
    it->passed += r.verdict == Verdict::kPass;
    it->errors += r.verdict == Verdict::kError;
  }
  return out;
}

}  // namespace susano::scenarios
