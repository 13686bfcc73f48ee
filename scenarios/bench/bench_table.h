// The benchmark's report as text: the table printed at the end of a run, the same as Markdown,
// and the comparison of two results.
#pragma once

#include <string>

#include "scenarios/bench/bench_compare.h"
#include "scenarios/bench/bench_result.h"

namespace susano::scenarios {

/// A fixed-width table, one block of lines per opponent, with the settings in its first line.
std::string bench_text_table(const BenchResult& result);

/// The same as Markdown tables (a main table, then fouls and cards).
std::string bench_markdown(const BenchResult& result);

/// The comparison, one line per opponent, with the tests named and the significance level.
std::string comparison_text(const BenchComparison& comparison);

}  // namespace susano::scenarios
