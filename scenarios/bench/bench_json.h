// A benchmark result as JSON (the schema, version 1, is documented in scenarios/README.md and
// scenarios/bench/bench_result.schema.json): written by `susano bench --json`, read back by
// `bench merge` and `bench compare`. Timings sit apart, in "timings", so that two runs of one
// benchmark can be compared without them.
#pragma once

#include <string>

#include "scenarios/bench/bench_result.h"

namespace susano::scenarios {

/// The schema version written and the only one read.
inline constexpr int kBenchJsonVersion = 1;

/// The result as JSON text (indented by `indent` spaces, or on one line when negative).
std::string bench_json(const BenchResult& result, int indent = 2);

/// Reads a result written by bench_json. Throws BenchInputError naming `source` and the field
/// when the text is not JSON, not a benchmark result, of another version, or inconsistent.
BenchResult parse_bench_json(const std::string& text, const std::string& source);

/// parse_bench_json of a file's contents; BenchInputError naming the file when it cannot be read.
BenchResult read_bench_json(const std::string& path);

}  // namespace susano::scenarios
