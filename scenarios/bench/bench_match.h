// Plays one benchmark match (the AI under test against one opponent, with the referee) and
// collects its MatchRecord; settings are checked once, before any match is played.
#pragma once

#include <optional>
#include <string>

#include "scenarios/bench/bench_settings.h"
#include "scenarios/bench/match_record.h"
#include "scenarios/controller_registry.h"
#include "sim/match.h"

namespace susano::scenarios {

/// [s] half-time break of a benchmark match: short, since robots only wait in it.
inline constexpr double kBenchHalfTimeBreak = 10.0;
/// [s] simulated time a match may run past its two halves and break (stoppages, the stage clock
/// overrunning) before it is cut off; the referee normally ends it at POST_GAME well before.
inline constexpr double kBenchOverrunAllowance = 120.0;

/// What is wrong with `settings` for `registry` (an unknown controller or realism preset, a bad
/// AI parameter, no opponents, ...), naming it; nullopt when the benchmark can run.
std::optional<std::string> check_bench_settings(const BenchSettings& settings,
                                                const ControllerRegistry& registry);

/// The match configuration of one job: division presets, halves of duration / 2, the job's
/// seed, colours, sides and kickoff.
sim::MatchConfig bench_match_config(const BenchSettings& settings, const BenchJob& job);

/// Plays the job's match. With `trace_path`, also writes its trace there (".gz": compressed).
/// Settings must have passed check_bench_settings; throws std::runtime_error otherwise or when
/// the trace cannot be written.
MatchRecord play_bench_match(const BenchSettings& settings, const BenchJob& job,
                             const ControllerRegistry& registry,
                             const std::optional<std::string>& trace_path = std::nullopt);

}  // namespace susano::scenarios
