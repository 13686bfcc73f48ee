#include "scenarios/runner/batch_run.h"

#include <algorithm>

#include "scenarios/runner/ordered_jobs.h"

namespace susano::scenarios {

std::vector<RunResult> run_batch(const std::vector<Scenario>& scenarios,
                                 const ControllerRegistry& registry, const BatchOptions& options,
                                 const std::function<void(const RunResult&)>& on_result) {
  const std::size_t seeds = static_cast<std::size_t>(std::max(1, options.seeds));
  const std::size_t total = scenarios.size() * seeds;
  const std::function<RunResult(std::size_t)> work = [&](std::size_t job) {
    RunOptions run;
    run.seed = job % seeds + 1;
    run.realism_preset = options.realism_preset;
    return run_scenario(scenarios[job / seeds], registry, run);
  };
  std::function<void(std::size_t, const RunResult&)> hand_out;
  if (on_result) hand_out = [&](std::size_t, const RunResult& r) { on_result(r); };
  return run_in_order<RunResult>(total, options.jobs, work, hand_out);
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
