// One run of a scenario with one seed: the match set up as the file says (field, realism, ball
// and robots, referee, controllers or scripts), played until its expectations are decided or the
// time limit, and the verdict with the reasons.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/analysis/play_analyzer.h"
#include "scenarios/controller_registry.h"
#include "scenarios/expectations/expectation.h"
#include "scenarios/file/scenario_file.h"
#include "sim/match.h"

namespace susano::scenarios {

struct RunOptions {
  std::uint64_t seed = 1;  // the k-th seed of the scenario (1: its first)
  /// Replaces the file's realism preset (its single settings still apply), as --realism does.
  std::optional<std::string> realism_preset;
  /// Watch the run too (trace, renderer); they must outlive the run.
  std::vector<sim::MatchObserver*> observers;
  /// End the run as soon as every expectation has its verdict (off: play to the time limit).
  bool stop_when_decided = true;
};

enum class Verdict { kPass, kFail, kError };
std::string_view to_string(Verdict verdict);

struct RunResult {
  std::string name;  // the scenario's
  std::string path;  // its file
  std::uint64_t seed = 0;
  bool expected_to_fail = false;
  Verdict verdict = Verdict::kError;
  std::vector<ExpectationFailure> failures;
  std::string error;      // kError: what went wrong (a bad --realism, a controller that threw)
  double sim_time = 0.0;  // [s] simulated
  std::uint32_t blue_score = 0;
  std::uint32_t yellow_score = 0;
  std::uint64_t trace_hash = 0;  // the match's ground-truth hash (determinism checks)
  PlayStatistics play;
  double wall_seconds = 0.0;  // for reports only; never affects a verdict

  /// The first failure in one line: "expectation 2 "..." (line 41): false at 3.215 s: ...", or
  /// the error.
  std::string reason() const;
};

/// The scenario's first seed (its `seed`, default 1); RunOptions::seed k plays first_seed + k - 1.
std::uint64_t first_seed(const Scenario& scenario);

/// The match configuration a scenario asks for, with `options`' seed and realism. Throws
/// std::invalid_argument for an unknown realism preset.
sim::MatchConfig match_config(const Scenario& scenario, const RunOptions& options);

/// Plays the scenario once. Never throws for a problem of the run itself: that is a kError.
RunResult run_scenario(const Scenario& scenario, const ControllerRegistry& registry,
                       const RunOptions& options);

}  // namespace susano::scenarios
