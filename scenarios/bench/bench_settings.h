// What a benchmark plays: the AI under test, the opponents, how many seeded matches of which
// length, and which of them one shard of a run spread over many machines plays.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/ids.h"

namespace susano::scenarios {

/// Everything that decides a benchmark's results (shards of one run must agree on all of it).
struct BenchSettings {
  Division division = Division::kB;
  std::string ai = "ai";                 // controller name of the team under test
  std::vector<std::string> ai_settings;  // NAME=VALUE parameters of that controller, in order
  std::vector<std::string> opponents;    // controller names, in the order of the report
  int matches = 20;                      // per opponent
  double duration = 300.0;               // [s] playing time of a match (two halves of half of it)
  std::uint64_t seed = 1;                // match k against every opponent has seed `seed + k`
  /// Realism preset of vision, radio and robots. Only realism makes seeds matter: with `none`
  /// a match depends on its colours, sides and kickoff alone.
  std::string realism = "realistic";

  bool operator==(const BenchSettings&) const = default;
};

/// Which part of a run one invocation plays: jobs j with j % count == index - 1.
struct Shard {
  int index = 1;  // 1..count
  int count = 1;

  bool operator==(const Shard&) const = default;
};

/// Parses "I/N" with 1 <= I <= N; nullopt and `error` set otherwise ("shard 3/2: the index must
/// be between 1 and 2").
std::optional<Shard> parse_shard(const std::string& text, std::string& error);

/// How many different colour, side and kickoff combinations the matches cycle through.
inline constexpr int kBenchConfigurations = 4;

/// One match of a benchmark. Match k against an opponent: seed `seed + k`; the AI plays blue in
/// even matches and yellow in odd ones (and so starts on the other half), and kicks off first
/// in matches 0, 1, 4, 5, ... and second in 2, 3, 6, 7, ...: every four matches cover each
/// colour with each kickoff.
struct BenchJob {
  std::size_t opponent = 0;  // index into BenchSettings::opponents
  int index = 0;             // k: 0..matches-1
  std::uint64_t seed = 1;
  TeamColor ai_color = TeamColor::kBlue;
  bool ai_on_positive_half = false;  // in the first half (sides switch at half-time)
  bool ai_kicks_off = true;          // in the first half
};

/// The job with number `job` (opponent-major: all matches of the first opponent, then the
/// next...).
BenchJob bench_job(const BenchSettings& settings, std::size_t job);
/// How many jobs the whole run has.
std::size_t bench_job_count(const BenchSettings& settings);
/// The job numbers a shard plays, ascending.
std::vector<std::size_t> shard_jobs(const BenchSettings& settings, const Shard& shard);

}  // namespace susano::scenarios
