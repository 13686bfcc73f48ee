#include "scenarios/bench/bench_result.h"

#include <algorithm>

namespace susano::scenarios {

namespace {

void add_tally(TeamTally& sum, const TeamTally& t) {
  sum.goals += t.goals;
  sum.passes_attempted += t.passes_attempted;
  sum.passes_completed += t.passes_completed;
  sum.interceptions += t.interceptions;
  sum.shots += t.shots;
  sum.shots_on_target += t.shots_on_target;
  sum.yellow_cards += t.yellow_cards;
  sum.red_cards += t.red_cards;
  sum.possession_touch += t.possession_touch;
  sum.possession_finder_ticks += t.possession_finder_ticks;
  for (const auto& [type, count] : t.fouls) sum.fouls[type] += count;
}

std::size_t job_number(const BenchSettings& settings, const MatchRecord& r) {
  return r.job.opponent * static_cast<std::size_t>(settings.matches) +
         static_cast<std::size_t>(r.job.index);
}

/// The first setting in which `a` and `b` differ, e.g. "matches (20 and 10)", or "".
std::string settings_difference(const BenchSettings& a, const BenchSettings& b) {
  auto list = [](const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ",") + x;
    return "'" + s + "'";
  };
  if (a.division != b.division) {
    return "division (" + std::string(to_string(a.division)) + " and " +
           std::string(to_string(b.division)) + ")";
  }
  if (a.ai != b.ai) return "ai ('" + a.ai + "' and '" + b.ai + "')";
  if (a.ai_settings != b.ai_settings) {
    return "ai_settings (" + list(a.ai_settings) + " and " + list(b.ai_settings) + ")";
  }
  if (a.opponents != b.opponents) {
    return "opponents (" + list(a.opponents) + " and " + list(b.opponents) + ")";
  }
  if (a.matches != b.matches) {
    return "matches (" + std::to_string(a.matches) + " and " + std::to_string(b.matches) + ")";
  }
  if (a.duration != b.duration) {
    return "duration (" + std::to_string(a.duration) + " and " + std::to_string(b.duration) + ")";
  }
  if (a.seed != b.seed) {
    return "seed (" + std::to_string(a.seed) + " and " + std::to_string(b.seed) + ")";
  }
  if (a.realism != b.realism) return "realism ('" + a.realism + "' and '" + b.realism + "')";
  return "";
}

}  // namespace

int match_outcome(const MatchRecord& record) {
  const int d = record.goal_difference();
  return d > 0 ? 1 : (d < 0 ? -1 : 0);
}

BenchResult make_bench_result(const BenchSettings& settings, std::optional<Shard> shard,
                              std::vector<MatchRecord> records, BenchTimings timings) {
  BenchResult result;
  result.settings = settings;
  result.shard = shard;
  std::sort(records.begin(), records.end(), [&](const MatchRecord& a, const MatchRecord& b) {
    return job_number(settings, a) < job_number(settings, b);
  });
  result.heat_maps.assign(settings.opponents.size(), HeatMap{});
  for (const MatchRecord& r : records) {
    if (r.job.opponent < result.heat_maps.size()) result.heat_maps[r.job.opponent].add(r.heat_map);
  }
  result.matches = std::move(records);
  result.timings = timings;
  return result;
}

std::vector<OpponentStatistics> opponent_statistics(const BenchResult& result) {
  std::vector<OpponentStatistics> out;
  for (std::size_t o = 0; o < result.settings.opponents.size(); ++o) {
    OpponentStatistics s;
    s.name = result.settings.opponents[o];
    double realtime_sum = 0.0;
    for (const MatchRecord& r : result.matches) {
      if (r.job.opponent != o) continue;
      ++s.matches;
      const int outcome = match_outcome(r);
      s.wins += outcome > 0;
      s.draws += outcome == 0;
      s.losses += outcome < 0;
      add_tally(s.ai, r.ai);
      add_tally(s.opponent, r.opponent_team);
      s.ball_in_play_ticks += r.ball_in_play_ticks;
      s.ambiguous_ticks += r.ambiguous_ticks;
      if (r.wall_seconds > 0.0) realtime_sum += r.sim_seconds / r.wall_seconds;
    }
    if (s.matches > 0) {
      const double n = s.matches;
      s.win_rate = s.wins / n;
      s.goals_for_mean = s.ai.goals / n;
      s.goals_against_mean = s.opponent.goals / n;
      s.goal_difference_mean = (s.ai.goals - s.opponent.goals) / n;
      s.mean_realtime_factor = realtime_sum / n;
    }
    s.win_rate_ci = wilson_interval(s.wins, s.matches);
    const double touch = s.ai.possession_touch + s.opponent.possession_touch;
    if (touch > 0.0) s.possession_touch_share = s.ai.possession_touch / touch;
    if (s.ball_in_play_ticks > 0) {
      const double ticks = static_cast<double>(s.ball_in_play_ticks);
      s.possession_finder_ai = static_cast<double>(s.ai.possession_finder_ticks) / ticks;
      s.possession_finder_opponent =
          static_cast<double>(s.opponent.possession_finder_ticks) / ticks;
      s.possession_finder_ambiguous = static_cast<double>(s.ambiguous_ticks) / ticks;
    }
    out.push_back(std::move(s));
  }
  return out;
}

BenchResult merge_bench_results(const std::vector<BenchResult>& results,
                                const std::vector<std::string>& sources) {
  if (results.empty()) throw BenchInputError("nothing to merge");
  auto source = [&](std::size_t i) {
    return i < sources.size() ? sources[i] : "input " + std::to_string(i + 1);
  };
  const BenchSettings& settings = results[0].settings;
  const int count = results[0].shard ? results[0].shard->count : 1;
  std::vector<int> seen(static_cast<std::size_t>(count), -1);
  std::vector<MatchRecord> records;
  BenchTimings timings{0, 0.0};
  for (std::size_t i = 0; i < results.size(); ++i) {
    const BenchResult& r = results[i];
    const std::string difference = settings_difference(settings, r.settings);
    if (!difference.empty()) {
      throw BenchInputError(source(i) + ": not a shard of the same run as " + source(0) +
                            ": its settings differ in " + difference);
    }
    const Shard shard = r.shard.value_or(Shard{1, 1});
    if (shard.count != count) {
      throw BenchInputError(source(i) + ": shard " + std::to_string(shard.index) + "/" +
                            std::to_string(shard.count) + " does not belong with " + source(0) +
                            " (of " + std::to_string(count) + " shards)");
    }
    int& first = seen[static_cast<std::size_t>(shard.index - 1)];
    if (first >= 0) {
      throw BenchInputError(source(i) + ": shard " + std::to_string(shard.index) + "/" +
                            std::to_string(count) + " is given twice (also " +
                            source(static_cast<std::size_t>(first)) + ")");
    }
    first = static_cast<int>(i);
    const std::vector<std::size_t> expected = shard_jobs(settings, shard);
    std::vector<std::size_t> got;
    for (const MatchRecord& m : r.matches) got.push_back(job_number(settings, m));
    std::sort(got.begin(), got.end());
    if (got != expected) {
      throw BenchInputError(source(i) + ": holds " + std::to_string(got.size()) +
                            " matches, not the " + std::to_string(expected.size()) + " of shard " +
                            std::to_string(shard.index) + "/" + std::to_string(count));
    }
    records.insert(records.end(), r.matches.begin(), r.matches.end());
    timings.jobs += r.timings.jobs;
    timings.wall_seconds += r.timings.wall_seconds;
  }
  std::string missing;
  for (int s = 0; s < count; ++s) {
    if (seen[static_cast<std::size_t>(s)] < 0) {
      missing +=
          (missing.empty() ? "" : ", ") + std::to_string(s + 1) + "/" + std::to_string(count);
    }
  }
  if (!missing.empty()) throw BenchInputError("shards missing from the merge: " + missing);
  BenchResult merged = make_bench_result(settings, std::nullopt, std::move(records), timings);
  // Heat maps: the shards' sums (a loaded match carries none of its own).
  merged.heat_maps.assign(settings.opponents.size(), HeatMap{});
  for (const BenchResult& r : results) {
    for (std::size_t o = 0; o < r.heat_maps.size() && o < merged.heat_maps.size(); ++o) {
      merged.heat_maps[o].add(r.heat_maps[o]);
    }
  }
  return merged;
}

}  // namespace susano::scenarios
