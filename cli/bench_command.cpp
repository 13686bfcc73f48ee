// `susano bench`: the AI under test against opponents over many seeded matches on worker
// threads, with a statistics table, JSON, Markdown and plots; `bench merge` joins the shards of a
// run spread over many machines, `bench compare` tests an A/B change for significance.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/bench_plots.h"
#include "cli/command.h"
#include "cli/parse_util.h"
#include "scenarios/bench/bench_compare.h"
#include "scenarios/bench/bench_json.h"
#include "scenarios/bench/bench_match.h"
#include "scenarios/bench/bench_run.h"
#include "scenarios/bench/bench_table.h"
#include "scenarios/controller_registry.h"
#include "sim/realism.h"

namespace susano::cli {

namespace {

namespace sc = susano::scenarios;

/// The opponents of a benchmark without --opponents: every scripted opponent that plays a whole
/// match, and the AI itself once it is registered.
constexpr const char* kDefaultOpponents[] = {"idle",   "wall",    "chaser", "marker",
                                             "passer", "shooter", "ai"};

/// Where the outputs of a result go.
struct OutputOptions {
  std::string json;  // "-": stdout instead of the table
  std::string markdown;
  std::string plots;
};

struct BenchOptions {
  std::string division = "B";
  std::string ai = "ai";
  std::vector<std::string> ai_settings;  // NAME=VALUE
  std::string blue_config;
  std::string opponents;  // comma-separated; empty: kDefaultOpponents that are registered
  int matches = 20;
  double duration = 300.0;  // [s]
  std::uint64_t seed = 1;
  int jobs = 0;                       // 0: every core
  std::string realism = "realistic";  // `none` has nothing random: every seed plays the same
  std::string shard;
  std::string traces;
  std::string traces_of = "all";
  bool no_progress = false;
  OutputOptions out;
};

struct MergeOptions {
  std::vector<std::string> files;
  OutputOptions out;
};

struct CompareOptions {
  std::string base;
  std::string candidate;
  double alpha = sc::kDefaultAlpha;
  bool fail_on_regression = false;
};

int usage_error(const std::string& command, const std::string& message) {
  std::cerr << "susano " << command << ": " << message << "\n";
  return kExitUsage;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

/// NAME=VALUE lines of a file ('#' starts a comment); nullopt and `error` naming the file and
/// line when it cannot be read or a line is not NAME=VALUE.
std::optional<std::vector<std::string>> read_settings_file(const std::string& path,
                                                           std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot be read";
    return std::nullopt;
  }
  std::vector<std::string> settings;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    line = line.substr(first, line.find_last_not_of(" \t\r") - first + 1);
    if (line.find('=') == std::string::npos) {
      error = path + ":" + std::to_string(number) + ": expected NAME=VALUE, got '" + line + "'";
      return std::nullopt;
    }
    settings.push_back(line);
  }
  return settings;
}

bool write_text(const std::string& command, const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) {
    std::cerr << "susano " << command << ": cannot write " << path << "\n";
    return false;
  }
  return true;
}

/// Prints the table (unless the JSON goes to stdout) and writes the requested files.
int write_outputs(const std::string& command, const sc::BenchResult& result,
                  const OutputOptions& out) {
  const auto start = std::chrono::steady_clock::now();  // the report's own cost, for the report
  if (out.json == "-") {
    std::cout << sc::bench_json(result);
  } else {
    std::cout << sc::bench_text_table(result);
    if (!out.json.empty() && !write_text(command, out.json, sc::bench_json(result))) {
      return kExitFailure;
    }
  }
  if (!out.markdown.empty() && !write_text(command, out.markdown, sc::bench_markdown(result))) {
    return kExitFailure;
  }
  if (!out.plots.empty()) {
    try {
      write_bench_plots(result, out.plots);
    } catch (const std::exception& e) {
      std::cerr << "susano " << command << ": --plots: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "susano " << command << ": report written in " << seconds << " s\n";
  return 0;
}

/// Progress on stderr: a bar redrawn in place on a terminal, a line per match otherwise.
class Progress {
 public:
  Progress(bool enabled, std::size_t total)
      : enabled_(enabled),
        terminal_(isatty(STDERR_FILENO) == 1),
        total_(total),
        start_(std::chrono::steady_clock::now()) {}

  void update(std::size_t done, const sc::MatchRecord& r) {
    if (!enabled_) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = elapsed > 0.0 ? done / elapsed : 0.0;       // [matches/s]
    const double left = rate > 0.0 ? (total_ - done) / rate : 0.0;  // [s]
    const int outcome = sc::match_outcome(r);
    const char* word = outcome > 0 ? "win" : (outcome < 0 ? "loss" : "draw");
    if (terminal_) {
      constexpr int kBarWidth = 30;
      const int filled = static_cast<int>(kBarWidth * done / std::max<std::size_t>(1, total_));
      std::fprintf(stderr, "\r[%s%s] %zu/%zu matches  %.2f/s  %d:%02d left ",
                   std::string(static_cast<std::size_t>(filled), '#').c_str(),
                   std::string(static_cast<std::size_t>(kBarWidth - filled), '.').c_str(), done,
                   total_, rate, static_cast<int>(left) / 60, static_cast<int>(left) % 60);
      if (done == total_) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr,
                   "bench: %zu/%zu %s match %d seed %llu: %d-%d %s (%.1f s; %.2f matches/s, "
                   "%.0f s left)\n",
                   done, total_, r.opponent.c_str(), r.job.index,
                   static_cast<unsigned long long>(r.job.seed), r.ai.goals, r.opponent_team.goals,
                   word, r.wall_seconds, rate, left);
    }
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  bool terminal_;
  std::size_t total_;
  std::chrono::steady_clock::time_point start_;
};

int run_bench_command(const BenchOptions& o) {
  const char* command = "bench";
  const sc::ControllerRegistry& registry = sc::default_controllers();
  sc::BenchSettings settings;
  settings.division = *division_from_string(o.division);
  settings.ai = o.ai;
  if (!o.blue_config.empty()) {
    std::string error;
    auto lines = read_settings_file(o.blue_config, error);
    if (!lines) return usage_error(command, "--blue-config: " + error);
    settings.ai_settings = *lines;
  }
  settings.ai_settings.insert(settings.ai_settings.end(), o.ai_settings.begin(),
                              o.ai_settings.end());
  if (o.opponents.empty()) {
    for (const char* name : kDefaultOpponents) {
      if (registry.find(name) != nullptr) settings.opponents.emplace_back(name);
    }
  } else {
    settings.opponents = split_list(o.opponents);
  }
  settings.matches = o.matches;
  settings.duration = o.duration;
  settings.seed = o.seed;
  settings.realism = o.realism;
  if (auto problem = sc::check_bench_settings(settings, registry)) {
    return usage_error(command, *problem);
  }
  if (settings.realism == "none" && settings.matches > sc::kBenchConfigurations) {
    std::cerr << "susano bench: warning: with --realism none nothing in a match is random, so "
                 "matches k and k + "
              << sc::kBenchConfigurations
              << " are the same match: the statistics count each of them more than once\n";
  }
  sc::BenchRunOptions run;
  run.jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (!o.shard.empty()) {
    std::string error;
    run.shard = sc::parse_shard(o.shard, error);
    if (!run.shard) return usage_error(command, "--shard: " + error);
  }
  run.traces_directory = o.traces;
  run.traces_of = o.traces_of == "losses" ? sc::TracesOf::kLosses : sc::TracesOf::kAll;
  if (o.traces_of == "losses" && o.traces.empty()) {
    return usage_error(command, "--traces-of needs --traces DIR");
  }

  const std::size_t total = sc::shard_jobs(settings, run.shard.value_or(sc::Shard{})).size();
  Progress progress(!o.no_progress, total);
  sc::BenchResult result;
  try {
    result = sc::run_bench(
        settings, registry, run,
        [&](std::size_t done, std::size_t, const sc::MatchRecord& r) { progress.update(done, r); });
  } catch (const std::exception& e) {
    std::cerr << "susano bench: " << e.what() << "\n";
    return kExitFailure;
  }
  return write_outputs(command, result, o.out);
}

int run_merge_command(const MergeOptions& o) {
  std::vector<sc::BenchResult> results;
  try {
    for (const std::string& file : o.files) results.push_back(sc::read_bench_json(file));
    const sc::BenchResult merged = sc::merge_bench_results(results, o.files);
    return write_outputs("bench merge", merged, o.out);
  } catch (const sc::BenchInputError& e) {
    return usage_error("bench merge", e.what());
  }
}

int run_compare_command(const CompareOptions& o) {
  try {
    const sc::BenchResult base = sc::read_bench_json(o.base);
    const sc::BenchResult candidate = sc::read_bench_json(o.candidate);
    if (base.settings.division != candidate.settings.division ||
        base.settings.duration != candidate.settings.duration) {
      std::cerr << "susano bench compare: warning: " << o.base << " and " << o.candidate
                << " differ in division or match duration\n";
    }
    const sc::BenchComparison c = sc::compare_bench_results(base, candidate, o.alpha);
    std::cout << "BASE " << o.base << " (" << base.settings.ai << "), NEW " << o.candidate << " ("
              << candidate.settings.ai << ")\n";
    std::cout << sc::comparison_text(c);
    bool regression = false;
    for (const sc::OpponentComparison& op : c.opponents) regression = regression || op.regression();
    return o.fail_on_regression && regression ? kExitFailure : 0;
  } catch (const sc::BenchInputError& e) {
    return usage_error("bench compare", e.what());
  }
}

void add_output_options(CLI::App* sub, OutputOptions& out) {
  sub->add_option("--json", out.json,
                  "Write the result as JSON to FILE ('-': to stdout instead of the table; schema "
                  "in scenarios/README.md)");
  sub->add_option("--markdown", out.markdown, "Write the tables as Markdown to FILE");
  sub->add_option("--plots", out.plots,
                  "Write PNG charts into DIR: win rate with its interval, goals for and against, "
                  "and ball heat maps");
}

}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* sub = app.add_subcommand(
      "bench", "Play many seeded matches of the AI against opponents and report statistics");
  sub->require_subcommand(0, 1);
  sub->add_option("--division", o->division, "Field and team size: A or B")
      ->check(CLI::IsMember({"A", "B"}))
      ->capture_default_str();
  sub->add_option("--ai", o->ai, "Controller under test (see susano match --list-controllers)")
      ->capture_default_str();
  sub->add_option("--ai-set", o->ai_settings,
                  "Set a parameter of the controller under test, NAME=VALUE (repeatable)");
  sub->add_option("--blue-config", o->blue_config,
                  "A file of NAME=VALUE lines ('#' comments): parameters of the controller under "
                  "test, whichever colour it plays (before --ai-set)");
  sub->add_option("--opponents", o->opponents,
                  "Comma-separated controller names (default: idle, wall, chaser, marker, passer, "
                  "shooter, and ai once it is registered)");
  sub->add_option("--matches", o->matches, "Matches per opponent: seeds S, S+1, ...")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub->add_option("--duration", o->duration, "Playing time of a match (two halves) [s]")
      ->check(finite_number())
      ->check(CLI::Range(2.0, 7200.0))
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "Seed S of the first match against each opponent")
      ->check(unsigned_integer())
      ->capture_default_str();
  sub->add_option("--jobs", o->jobs,
                  "Matches played at once (default: all cores; results are the same for any "
                  "value)")
      ->check(CLI::Range(1, 1024));
  std::vector<std::string> realisms;
  for (std::string_view name : sim::realism_preset_names()) realisms.emplace_back(name);
  sub->add_option("--realism", o->realism,
                  "Realism preset of vision, radio and robots (with `none` nothing is random: "
                  "seeds change nothing)")
      ->check(CLI::IsMember(realisms))
      ->capture_default_str();
  sub->add_option("--shard", o->shard,
                  "Play only shard I of N of the run (matches j with j mod N = I - 1); `bench "
                  "merge` joins the shards' JSON files");
  sub->add_option("--traces", o->traces,
                  "Keep the trace of every match in DIR (gzip-compressed JSON Lines)");
  sub->add_option("--traces-of", o->traces_of, "With --traces: all matches, or the lost ones")
      ->check(CLI::IsMember({"all", "losses"}))
      ->capture_default_str();
  sub->add_flag("--no-progress", o->no_progress, "No progress on stderr");
  add_output_options(sub, o->out);

  auto m = std::make_shared<MergeOptions>();
  CLI::App* merge = sub->add_subcommand(
      "merge", "Merge the JSON results of the shards of one run into the run's result");
  merge->add_option("files", m->files, "JSON results written by bench --shard I/N --json")
      ->required();
  add_output_options(merge, m->out);
  merge->callback([m, &exit_code] { exit_code = run_merge_command(*m); });

  auto c = std::make_shared<CompareOptions>();
  CLI::App* compare = sub->add_subcommand(
      "compare", "Compare two JSON results per opponent and say which changes are significant");
  compare->add_option("base", c->base, "The result before the change (JSON)")->required();
  compare->add_option("new", c->candidate, "The result after the change (JSON)")->required();
  compare->add_option("--alpha", c->alpha, "Significance level of the tests")
      ->check(finite_number())
      ->check(CLI::Range(1e-6, 0.5))
      ->capture_default_str();
  compare->add_flag("--fail-on-regression", c->fail_on_regression,
                    "Exit 1 when the new result is significantly worse against any opponent");
  compare->callback([c, &exit_code] { exit_code = run_compare_command(*c); });

  sub->callback([o, merge, compare, &exit_code] {
    if (merge->parsed() || compare->parsed()) return;
    exit_code = run_bench_command(*o);
  });
}

}  // namespace susano::cli
