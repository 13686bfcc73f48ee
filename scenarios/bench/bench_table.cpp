#include "scenarios/bench/bench_table.h"

#include <cstdarg>
#include <cstdio>
#include <map>

namespace susano::scenarios {

namespace {

std::string format(const char* pattern, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* pattern, ...) {
  char buffer[512];
  va_list args;
  va_start(args, pattern);
  std::vsnprintf(buffer, sizeof buffer, pattern, args);
  va_end(args);
  return buffer;
}

std::string settings_line(const BenchResult& r) {
  const BenchSettings& s = r.settings;
  std::string ai = s.ai;
  for (const std::string& setting : s.ai_settings) ai += " " + setting;
  std::string line = format(
      "Division %s, %s vs each opponent, %d matches of %g s, seeds %llu..%llu, "
      "realism %s",
      std::string(to_string(s.division)).c_str(), ai.c_str(), s.matches, s.duration,
      static_cast<unsigned long long>(s.seed),
      static_cast<unsigned long long>(s.seed + s.matches - 1), s.realism.c_str());
  if (r.shard) line += format(", shard %d/%d", r.shard->index, r.shard->count);
  return line;
}

/// "BOT_CRASH_UNIQUE 3, ..." or "none".
std::string fouls_text(const TeamTally& t) {
  std::string s;
  for (const auto& [type, count] : t.fouls)
    s += (s.empty() ? "" : ", ") + type + " " + std::to_string(count);
  return s.empty() ? "none" : s;
}

int foul_total(const TeamTally& t) {
  int n = 0;
  for (const auto& [type, count] : t.fouls) n += count;
  return n;
}

}  // namespace

std::string bench_text_table(const BenchResult& result) {
  const std::vector<OpponentStatistics> stats = opponent_statistics(result);
  std::string out = settings_line(result) + "\n";
  out += format("%-10s %3s %3s %3s %3s %6s %15s %9s %9s %11s %11s %11s %9s %9s %5s\n", "opponent",
                "n", "W", "D", "L", "win%", "95% Wilson", "goals +", "goals -", "poss touch",
                "poss finder", "passes", "intercept", "shots", "x RT");
  for (const OpponentStatistics& s : stats) {
    const std::string ci =
        format("[%.1f, %.1f]", 100.0 * s.win_rate_ci.low, 100.0 * s.win_rate_ci.high);
    const std::string gf = format("%d (%.2f)", s.ai.goals, s.goals_for_mean);
    const std::string ga = format("%d (%.2f)", s.opponent.goals, s.goals_against_mean);
    const std::string touch = format("%.0f/%.0f%%", 100.0 * s.possession_touch_share,
                                     100.0 * (1.0 - s.possession_touch_share));
    const std::string finder =
        format("%.0f/%.0f%%", 100.0 * s.possession_finder_ai, 100.0 * s.possession_finder_opponent);
    const std::string passes = format("%d/%d", s.ai.passes_completed, s.ai.passes_attempted);
    const std::string intercept = format("%d/%d", s.ai.interceptions, s.opponent.interceptions);
    const std::string shots = format("%d/%d", s.ai.shots_on_target, s.ai.shots);
    out += format("%-10s %3d %3d %3d %3d %5.1f%% %15s %9s %9s %11s %11s %11s %9s %9s %5.0f\n",
                  s.name.c_str(), s.matches, s.wins, s.draws, s.losses, 100.0 * s.win_rate,
                  ci.c_str(), gf.c_str(), ga.c_str(), touch.c_str(), finder.c_str(), passes.c_str(),
                  intercept.c_str(), shots.c_str(), s.mean_realtime_factor);
    // Foul lists can be long: joined, not formatted into a fixed buffer.
    out += format("%-10s fouls ai %d: ", "", foul_total(s.ai)) + fouls_text(s.ai) +
           format("; opponent %d: ", foul_total(s.opponent)) + fouls_text(s.opponent) + "\n";
    out += format("%-10s cards ai %d yellow %d red; opponent %d yellow %d red\n", "",
                  s.ai.yellow_cards, s.ai.red_cards, s.opponent.yellow_cards, s.opponent.red_cards);
  }
  out +=
      "goals +/-: total (mean per match); poss: AI/opponent share, by last touch and by the "
      "possession finder (the rest ambiguous); passes: AI completed/attempted; intercept: by "
      "the AI/by the opponent; shots: AI on target/all; x RT: mean real-time factor\n";
  out += format("%zu matches in %.1f s of wall time on %d workers\n", result.matches.size(),
                result.timings.wall_seconds, result.timings.jobs);
  return out;
}

std::string bench_markdown(const BenchResult& result) {
  const std::vector<OpponentStatistics> stats = opponent_statistics(result);
  std::string out = "# Benchmark: " + settings_line(result) + "\n\n";
  out +=
      "| opponent | matches | W | D | L | win rate | 95% Wilson | goals for (mean) | goals "
      "against (mean) | possession by last touch | possession by finder (AI/opp/ambiguous) | "
      "passes completed/attempted | interceptions (AI/opp) | shots on target/shots | "
      "real-time factor |\n";
  out += "|---|---:|---:|---:|---:|---:|---|---:|---:|---:|---|---:|---:|---:|---:|\n";
  for (const OpponentStatistics& s : stats) {
    out += format(
        "| %s | %d | %d | %d | %d | %.1f%% | [%.1f%%, %.1f%%] | %d (%.2f) | %d (%.2f) | "
        "%.1f%% | %.1f%% / %.1f%% / %.1f%% | %d/%d | %d/%d | %d/%d | %.0f |\n",
        s.name.c_str(), s.matches, s.wins, s.draws, s.losses, 100.0 * s.win_rate,
        100.0 * s.win_rate_ci.low, 100.0 * s.win_rate_ci.high, s.ai.goals, s.goals_for_mean,
        s.opponent.goals, s.goals_against_mean, 100.0 * s.possession_touch_share,
        100.0 * s.possession_finder_ai, 100.0 * s.possession_finder_opponent,
        100.0 * s.possession_finder_ambiguous, s.ai.passes_completed, s.ai.passes_attempted,
        s.ai.interceptions, s.opponent.interceptions, s.ai.shots_on_target, s.ai.shots,
        s.mean_realtime_factor);
  }
  out +=
      "\n## Fouls and cards\n\n| opponent | team | fouls by type | yellow cards | red cards |\n"
      "|---|---|---|---:|---:|\n";
  for (const OpponentStatistics& s : stats) {
    out += "| " + s.name + " | AI | " + fouls_text(s.ai) +
           format(" | %d | %d |\n", s.ai.yellow_cards, s.ai.red_cards);
    out += "| " + s.name + " | opponent | " + fouls_text(s.opponent) +
           format(" | %d | %d |\n", s.opponent.yellow_cards, s.opponent.red_cards);
  }
  out += format("\n%zu matches in %.1f s of wall time on %d workers.\n", result.matches.size(),
                result.timings.wall_seconds, result.timings.jobs);
  return out;
}

std::string comparison_text(const BenchComparison& c) {
  std::string out = format(
      "win rate: two-proportion z-test; goal difference: paired t-test over matches with the same "
      "seed, colour and kickoff; significant at p < %g\n",
      c.alpha);
  out += format("%-10s %9s %9s %8s %8s  %9s %9s %8s %6s %8s\n", "opponent", "win base", "win new",
                "z", "p", "gd base", "gd new", "t", "pairs", "p");
  for (const OpponentComparison& o : c.opponents) {
    const std::string z = o.win_rate_test.valid ? format("%+.2f", o.win_rate_test.statistic) : "-";
    const std::string pz = o.win_rate_test.valid ? format("%.3f", o.win_rate_test.p_value) : "-";
    const std::string t =
        o.paired_matches >= 2 ? format("%+.2f", o.goal_difference_test.statistic) : "-";
    const std::string pt =
        o.paired_matches >= 2 ? format("%.3f", o.goal_difference_test.p_value) : "-";
    out += format("%-10s %8.1f%% %8.1f%% %8s %8s%s %+9.2f %+9.2f %8s %6d %8s%s%s\n", o.name.c_str(),
                  100.0 * o.base_win_rate, 100.0 * o.new_win_rate, z.c_str(), pz.c_str(),
                  o.win_rate_significant ? "*" : " ", o.base_goal_difference, o.new_goal_difference,
                  t.c_str(), o.paired_matches, pt.c_str(),
                  o.goal_difference_significant ? "*" : " ", o.regression() ? "  REGRESSION" : "");
  }
  for (const std::string& name : c.only_in_one) out += "not compared: " + name + "\n";
  out += "*: significant\n";
  return out;
}

}  // namespace susano::scenarios
