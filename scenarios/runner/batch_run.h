// Many runs: every scenario with every seed, on J worker threads. Each run depends only on its
// scenario and seed, so the results are the same for any J; they are handed out in the order of
// the jobs (scenario, then seed), whatever order they finish in.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/runner/scenario_run.h"

namespace susano::scenarios {

struct BatchOptions {
  int seeds = 1;  // runs per scenario: seed, seed + 1, ... of each file
  int jobs = 1;   // worker threads
  std::optional<std::string> realism_preset;
};

/// Runs every scenario for every seed. `on_result` (may be empty) is called in job order, from
/// the calling thread, as soon as a result and all before it are in.
std::vector<RunResult> run_batch(const std::vector<Scenario>& scenarios,
                                 const ControllerRegistry& registry, const BatchOptions& options,
                                 const std::function<void(const RunResult&)>& on_result = {});

/// Pass counts of one scenario over its seeds.
struct ScenarioTally {
  std::string name;
  std::string path;
  bool expected_to_fail = false;
  int runs = 0;
  int passed = 0;
  int errors = 0;
};

/// One tally per scenario, in the order the scenarios first appear in `results`.
std::vector<ScenarioTally> tally(const std::vector<RunResult>& results);

}  // namespace susano::scenarios
