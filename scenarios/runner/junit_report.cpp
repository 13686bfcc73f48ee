#include "scenarios/runner/junit_report.h"

#include <cstdio>
#include <ostream>

#include "scenarios/runner/batch_run.h"

namespace susano::scenarios {

namespace {

std::string seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", t);
  return text;
}

/// "scenarios/passing/pass.scenario" -> "scenarios.passing.pass" (the classname CI tools group
/// by).
std::string class_name(const std::string& path) {
  std::string s = path;
  const std::string ext = ".scenario";
  if (s.size() > ext.size() && s.compare(s.size() - ext.size(), ext.size(), ext) == 0) {
    s.resize(s.size() - ext.size());
  }
  while (s.rfind("./", 0) == 0) s.erase(0, 2);
  for (char& c : s) {
    if (c == '/' || c == '\\') c = '.';
  }
  return s;
}

}  // namespace

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t' && c != '\r') break;
        out += c;
    }
  }
  return out;
}

void write_junit(std::ostream& out, const std::vector<RunResult>& results) {
  int failures = 0, errors = 0, skipped = 0;
  double time = 0.0;
  for (const RunResult& r : results) {
    time += r.wall_seconds;
    if (r.expected_to_fail && r.verdict != Verdict::kPass) {
      ++skipped;
    } else if (r.verdict == Verdict::kFail) {
      ++failures;
    } else if (r.verdict == Verdict::kError) {
      ++errors;
    }
  }
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<testsuites name=\"susano scenarios\" tests=\"" << results.size() << "\" failures=\""
      << failures << "\" errors=\"" << errors << "\" skipped=\"" << skipped << "\" time=\""
      << seconds(time) << "\">\n";
  for (const ScenarioTally& suite : tally(results)) {
    int f = 0, e = 0, s = 0;
    double t = 0.0;
    for (const RunResult& r : results) {
      if (r.path != suite.path) continue;
      t += r.wall_seconds;
      if (r.expected_to_fail && r.verdict != Verdict::kPass) {
        ++s;
      } else {
        f += r.verdict == Verdict::kFail;
        e += r.verdict == Verdict::kError;
      }
    }
    out << "  <testsuite name=\"" << xml_escape(suite.name) << "\" tests=\"" << suite.runs
        << "\" failures=\"" << f << "\" errors=\"" << e << "\" skipped=\"" << s << "\" time=\""
        << seconds(t) << "\" file=\"" << xml_escape(suite.path) << "\">\n";
    for (const RunResult& r : results) {
      if (r.path != suite.path) continue;
      out << "    <testcase classname=\"" << xml_escape(class_name(r.path)) << "\" name=\"seed "
          << r.seed << "\" time=\"" << seconds(r.wall_seconds) << "\" file=\"" << xml_escape(r.path)
          << "\"";
      const std::string reason = r.reason();
      if (r.expected_to_fail && r.verdict != Verdict::kPass) {
        out << ">\n      <skipped message=\"" << xml_escape("expected to fail: " + reason)
            << "\"/>\n    </testcase>\n";
      } else if (r.verdict == Verdict::kFail) {
        out << ">\n      <failure type=\"expectation\" message=\"" << xml_escape(reason) << "\">"
            << xml_escape(reason);
        for (std::size_t i = 1; i < r.failures.size(); ++i) {
          out << "\n"
              << xml_escape("expectation " + std::to_string(r.failures[i].index + 1) + " \"" +
                            r.failures[i].name + "\": " + r.failures[i].message);
        }
        out << "</failure>\n    </testcase>\n";
      } else if (r.verdict == Verdict::kError) {
        out << ">\n      <error type=\"run\" message=\"" << xml_escape(reason) << "\"/>\n"
            << "    </testcase>\n";
      } else {
        out << "/>\n";
      }
    }
    out << "  </testsuite>\n";
  }
  out << "</testsuites>\n";
}

}  // namespace susano::scenarios
