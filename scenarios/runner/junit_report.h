// JUnit XML for CI tools (GitLab, Jenkins, GitHub test reporters): one testsuite per scenario
// file, one testcase per seed; a failure carries the reason; an expected failure is "skipped".
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "scenarios/runner/scenario_run.h"

namespace susano::scenarios {

/// Writes the report of `results` (in the order of run_batch) to `out`.
void write_junit(std::ostream& out, const std::vector<RunResult>& results);

/// `text` with &, <, >, " and ' escaped, and control characters XML 1.0 forbids dropped.
std::string xml_escape(const std::string& text);

}  // namespace susano::scenarios
