#include "scenarios/bench/bench_compare.h"

#include <algorithm>

namespace susano::scenarios {

namespace {

const OpponentStatistics* find_stats(const std::vector<OpponentStatistics>& stats,
                                     const std::string& name) {
  for (const OpponentStatistics& s : stats) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

/// The candidate's match played with the same seed, colour, side and kickoff as `m`.
const MatchRecord* paired(const BenchResult& candidate, const MatchRecord& m) {
  for (const MatchRecord& c : candidate.matches) {
    if (c.opponent == m.opponent && c.job.seed == m.job.seed && c.job.ai_color == m.job.ai_color &&
        c.job.ai_on_positive_half == m.job.ai_on_positive_half &&
        c.job.ai_kicks_off == m.job.ai_kicks_off) {
      return &c;
    }
  }
  return nullptr;
}

}  // namespace

BenchComparison compare_bench_results(const BenchResult& base, const BenchResult& candidate,
                                      double alpha) {
  BenchComparison out;
  out.alpha = alpha;
  const std::vector<OpponentStatistics> a = opponent_statistics(base);
  const std::vector<OpponentStatistics> b = opponent_statistics(candidate);
  for (const OpponentStatistics& s : a) {
    const OpponentStatistics* t = find_stats(b, s.name);
    if (t == nullptr) {
      out.only_in_one.push_back(s.name + " (only in BASE)");
      continue;
    }
    OpponentComparison c;
    c.name = s.name;
    c.base_matches = s.matches;
    c.new_matches = t->matches;
    c.base_win_rate = s.win_rate;
    c.new_win_rate = t->win_rate;
    c.win_rate_test = two_proportion_z_test(s.wins, s.matches, t->wins, t->matches);
    c.base_goal_difference = s.goal_difference_mean;
    c.new_goal_difference = t->goal_difference_mean;
    std::vector<double> differences;
    for (const MatchRecord& m : base.matches) {
      if (m.opponent != s.name) continue;
      if (const MatchRecord* p = paired(candidate, m)) {
        differences.push_back(static_cast<double>(p->goal_difference() - m.goal_difference()));
      }
    }
    c.paired_matches = static_cast<int>(differences.size());
    c.goal_difference_test = paired_t_test(differences);
    c.win_rate_significant = c.win_rate_test.valid && c.win_rate_test.p_value < alpha;
    // Zero variance of the differences with a non-zero mean: every pair moved the same way.
    c.goal_difference_significant = c.paired_matches >= 2 && c.goal_difference_test.p_value < alpha;
    out.opponents.push_back(c);
  }
  for (const OpponentStatistics& t : b) {
    if (find_stats(a, t.name) == nullptr) out.only_in_one.push_back(t.name + " (only in NEW)");
  }
  return out;
}

}  // namespace susano::scenarios
