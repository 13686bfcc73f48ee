// `susano scenario run` and `susano scenario check`: scenario files judged headless, with a line
// per run, pass rates per scenario, JUnit XML and JSON for CI, and the traces and frames of
// failing runs (replayed: a run depends only on its file and seed).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "cli/match_rendering.h"
#include "scenarios/controller_registry.h"
#include "scenarios/file/scenario_file.h"
#include "scenarios/runner/batch_run.h"
#include "scenarios/runner/junit_report.h"
#include "sim/trace_recorder.h"
#include "sim/realism.h"

namespace susano::cli {

namespace {

namespace sc = susano::scenarios;

struct RunCommandOptions {
  std::vector<std::string> paths;
  int seeds = 1;
  int jobs = 1;
  std::string realism;  // empty: the files' own
  std::string junit;
  bool json = false;
  std::string trace;
  std::string render;
  int render_every = 2;
  std::string render_size = "960x720";
  bool keep_all = false;
};

/// Loads every file; the first bad one is reported and ends the command (exit 2).
std::optional<std::vector<sc::Scenario>> load_all(const std::vector<std::string>& paths,
                                                  const char* command) {
  std::vector<sc::Scenario> scenarios;
  try {
    for (const std::string& file : sc::find_scenario_files(paths)) {
      scenarios.push_back(sc::load_scenario(file, sc::default_controllers()));
      for (const std::string& w : scenarios.back().warnings) std::cerr << w << "\n";
    }
  } catch (const sc::ScenarioFileError& e) {
    std::cerr << e.what() << "\n";
    std::cerr << "susano scenario " << command << ": the file format is documented in "
              << "scenarios/README.md\n";
    return std::nullopt;
  }
  return scenarios;
}

/// "scenarios/passing/pass.scenario" -> "scenarios_passing_pass": unique names for outputs.
std::string output_stem(const std::string& path) {
  std::string s = std::filesystem::path(path).replace_extension().string();
  while (s.rfind("./", 0) == 0) s.erase(0, 2);
  for (char& c : s) {
    if (c == '/' || c == '\\' || c == '.') c = '_';
  }
  return s;
}

std::string verdict_word(const sc::RunResult& r) {
  if (r.expected_to_fail) return r.verdict == sc::Verdict::kPass ? "XPASS" : "XFAIL";
  return std::string(sc::to_string(r.verdict));
}

void print_run(const sc::RunResult& r, std::ostream& out) {
  char head[64];
  std::snprintf(head, sizeof head, "%-6s", verdict_word(r).c_str());
  out << head << r.name << " (" << r.path << ", seed " << r.seed << ")";
  if (r.verdict == sc::Verdict::kPass) {
    char tail[64];
    std::snprintf(tail, sizeof tail, ": %.2f s simulated", r.sim_time);
    out << tail;
    if (r.expected_to_fail) out << "; it passes now: remove `expected_to_fail`";
  } else {
    out << ": " << r.reason();
  }
  out << "\n";
}

nlohmann::ordered_json to_json(const std::vector<sc::RunResult>& results, double wall) {
  nlohmann::ordered_json j;
  j["version"] = 1;
  j["runs"] = nlohmann::ordered_json::array();
  int passed = 0, failed = 0, errors = 0, xfail = 0, xpass = 0;
  for (const sc::RunResult& r : results) {
    nlohmann::ordered_json run;
    run["name"] = r.name;
    run["file"] = r.path;
    run["seed"] = r.seed;
    run["verdict"] = std::string(sc::to_string(r.verdict));
    run["expected_to_fail"] = r.expected_to_fail;
    run["sim_time"] = r.sim_time;
    run["score"] = {{"blue", r.blue_score}, {"yellow", r.yellow_score}};
    run["failures"] = nlohmann::ordered_json::array();
    for (const sc::ExpectationFailure& f : r.failures) {
      run["failures"].push_back({{"expectation", f.index + 1},
                                 {"name", f.name},
                                 {"line", f.line},
                                 {"time", f.time},
                                 {"message", f.message}});
    }
    if (!r.error.empty()) run["error"] = r.error;
    char hash[19];
    std::snprintf(hash, sizeof hash, "0x%016llx", static_cast<unsigned long long>(r.trace_hash));
    run["trace_hash"] = hash;
    run["wall_seconds"] = r.wall_seconds;
    j["runs"].push_back(run);
    if (r.expected_to_fail) {
      (r.verdict == sc::Verdict::kPass ? xpass : xfail)++;
    } else {
      passed += r.verdict == sc::Verdict::kPass;
      failed += r.verdict == sc::Verdict::kFail;
      errors += r.verdict == sc::Verdict::kError;
    }
  }
  j["scenarios"] = nlohmann::ordered_json::array();
  for (const sc::ScenarioTally& t : sc::tally(results)) {
    j["scenarios"].push_back({{"name", t.name},
                              {"file", t.path},
                              {"runs", t.runs},
                              {"passed", t.passed},
                              {"pass_rate", t.runs > 0 ? double(t.passed) / t.runs : 0.0},
                              {"expected_to_fail", t.expected_to_fail}});
  }
  j["summary"] = {{"runs", results.size()},     {"passed", passed},
                  {"failed", failed},           {"errors", errors},
                  {"expected_failures", xfail}, {"unexpected_passes", xpass},
                  {"wall_seconds", wall}};
  return j;
}

/// Plays a run again with a trace recorder and a renderer, into the output directories.
void record(const sc::Scenario& scenario, const sc::RunResult& result, const RunCommandOptions& o) {
  const std::string stem = output_stem(scenario.path) + "_seed" + std::to_string(result.seed);
  std::optional<sim::TraceRecorder> trace;
  std::unique_ptr<sim::MatchObserver> renderer;
  sc::RunOptions run;
  run.seed = result.seed - sc::first_seed(scenario) + 1;
  if (!o.realism.empty()) run.realism_preset = o.realism;
  if (!o.trace.empty()) {
    std::filesystem::create_directories(o.trace);
    const std::string path = (std::filesystem::path(o.trace) / (stem + ".jsonl")).string();
    run.observers.push_back(&trace.emplace(path, scenario.field));
  }
  if (!o.render.empty()) {
    const std::string dir = (std::filesystem::path(o.render) / stem).string();
    renderer = make_match_renderer(dir, o.render_every, o.render_size, scenario.field);
    run.observers.push_back(renderer.get());
  }
  const sc::RunResult again = sc::run_scenario(scenario, sc::default_controllers(), run);
  if (again.trace_hash != result.trace_hash || again.verdict != result.verdict) {
    std::cerr << "susano scenario run: warning: the replay of " << scenario.path << " seed "
              << result.seed << " differs from the run (not deterministic?)\n";
  }
}

int run_command(const RunCommandOptions& o) {
  if (!o.realism.empty() && !sim::realism_preset(o.realism)) {
    std::string names;
    for (std::string_view n : sim::realism_preset_names()) {
      names += (names.empty() ? "" : ", ") + std::string(n);
    }
    std::cerr << "susano scenario run: --realism: unknown preset '" << o.realism
              << "' (presets: " << names << ")\n";
    return kExitUsage;
  }
  const auto scenarios = load_all(o.paths, "run");
  if (!scenarios) return kExitUsage;

  sc::BatchOptions batch;
  batch.seeds = o.seeds;
  batch.jobs = o.jobs;
  if (!o.realism.empty()) batch.realism_preset = o.realism;
  std::ostream& lines = o.json ? std::cerr : std::cout;
  const auto start = std::chrono::steady_clock::now();  // wall time for the report only
  const std::vector<sc::RunResult> results =
      sc::run_batch(*scenarios, sc::default_controllers(), batch,
                    [&](const sc::RunResult& r) { print_run(r, lines); });
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  int passed = 0, failed = 0, xfail = 0, xpass = 0;
  for (const sc::RunResult& r : results) {
    if (r.expected_to_fail) {
      (r.verdict == sc::Verdict::kPass ? xpass : xfail)++;
    } else if (r.verdict == sc::Verdict::kPass) {
      ++passed;
    } else {
      ++failed;
    }
  }
  if (o.seeds > 1) {
    lines << "\npass rates over " << o.seeds << " seeds:\n";
    for (const sc::ScenarioTally& t : sc::tally(results)) {
      char line[64];
      std::snprintf(line, sizeof line, "  %3d/%-3d %5.1f%%  ", t.passed, t.runs,
                    t.runs > 0 ? 100.0 * t.passed / t.runs : 0.0);
      lines << line << t.name << (t.expected_to_fail ? "  (expected to fail)" : "") << "\n";
    }
  }
  if (xfail + xpass > 0) {
    lines << "\nexpected to fail (not counted):\n";
    for (const sc::Scenario& s : *scenarios) {
      if (s.expected_to_fail()) {
        lines << "  " << s.file.name() << " (" << s.path << "): " << s.file.expected_to_fail()
              << "\n";
      }
    }
  }
  char summary[200];
  std::snprintf(summary, sizeof summary,
                "\n%zu runs: %d passed, %d failed, %d expected failures, %d unexpected passes "
                "(%.1f s wall, %d jobs)\n",
                results.size(), passed, failed, xfail, xpass, wall, o.jobs);
  lines << summary;

  if (o.json) std::cout << to_json(results, wall).dump(2) << "\n";
  if (!o.junit.empty()) {
    std::ofstream out(o.junit);
    if (out) sc::write_junit(out, results);
    if (!out) {
      std::cerr << "susano scenario run: cannot write the JUnit report " << o.junit << "\n";
      return kExitFailure;
    }
  }
  if (!o.trace.empty() || !o.render.empty()) {
    try {
      const std::size_t seeds = static_cast<std::size_t>(o.seeds);
      for (std::size_t i = 0; i < results.size(); ++i) {
        const bool bad = results[i].verdict != sc::Verdict::kPass;
        if (bad || o.keep_all) record((*scenarios)[i / seeds], results[i], o);
      }
    } catch (const CLI::Error&) {
      throw;
    } catch (const std::exception& e) {
      std::cerr << "susano scenario run: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  return failed > 0 ? kExitFailure : 0;
}

int check_command(const std::vector<std::string>& paths) {
  int bad = 0;
  std::vector<std::string> files;
  try {
    files = sc::find_scenario_files(paths);
  } catch (const sc::ScenarioFileError& e) {
    std::cerr << e.what() << "\n";
    return kExitUsage;
  }
  for (const std::string& file : files) {
    try {
      const sc::Scenario s = sc::load_scenario(file, sc::default_controllers());
      for (const std::string& w : s.warnings) std::cerr << w << "\n";
      std::cout << "ok     " << file << ": " << s.file.name() << "\n";
    } catch (const sc::ScenarioFileError& e) {
      std::cerr << e.what() << "\n";
      ++bad;
    }
  }
  if (bad > 0) {
    std::cerr << "susano scenario check: " << bad << " of " << files.size()
              << " files are bad; the format is documented in scenarios/README.md\n";
    return kExitUsage;
  }
  return 0;
}

}  // namespace

void add_scenario_command(CLI::App& app, int& exit_code) {
  CLI::App* sub = app.add_subcommand("scenario", "Run scenario files and judge their expectations");
  sub->require_subcommand(1);

  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* run = sub->add_subcommand("run",
                                      "Run scenario files (or every *.scenario under a "
                                      "directory) and print a verdict per run");
  run->add_option("paths", o->paths, "Scenario files or directories")->required();
  run->add_option("--seeds", o->seeds, "Runs per scenario: seeds S, S+1, ... (S: the file's seed)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  run->add_option("--jobs", o->jobs, "Runs in parallel (results are the same for any value)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  run->add_option("--realism", o->realism,
                  "Vision realism preset for every run, instead of the files' presets");
  run->add_option("--junit", o->junit, "Write a JUnit XML report to FILE");
  run->add_flag("--json", o->json, "Print the results as JSON (run lines go to stderr)");
  run->add_option("--trace", o->trace, "Keep the traces of failing runs in DIR (JSON Lines)");
  run->add_option("--render", o->render, "Keep PNG frames of failing runs in DIR");
  run->add_option("--render-every", o->render_every, "With --render: every Nth tick")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  run->add_option("--render-size", o->render_size, "With --render: frame size WxH")
      ->capture_default_str();
  run->add_flag("--keep-all", o->keep_all, "With --trace/--render: keep them for every run");
  run->callback([o, &exit_code] { exit_code = run_command(*o); });

  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* check = sub->add_subcommand("check", "Check scenario files without running them");
  check->add_option("paths", *files, "Scenario files or directories")->required();
  check->callback([files, &exit_code] { exit_code = check_command(*files); });
}

}  // namespace susano::cli
