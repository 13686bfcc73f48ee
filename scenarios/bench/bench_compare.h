// A/B comparison of two benchmark results, opponent by opponent: the change in win rate (a
// two-proportion z-test) and in goal difference (a paired t-test over the seeds both played).
#pragma once

#include <string>
#include <vector>

#include "scenarios/bench/bench_result.h"

namespace susano::scenarios {

/// The significance level the comparison judges with by default: 5%.
inline constexpr double kDefaultAlpha = 0.05;

struct OpponentComparison {
  std::string name;
  int base_matches = 0;
  int new_matches = 0;
  double base_win_rate = 0.0;
  double new_win_rate = 0.0;
  TestResult win_rate_test;           // two-proportion z-test, new minus base
  double base_goal_difference = 0.0;  // mean per match
  double new_goal_difference = 0.0;
  int paired_matches = 0;           // matches with the same seed, colour and kickoff in both
  TestResult goal_difference_test;  // paired t-test on new minus base, over the paired matches
  bool win_rate_significant = false;
  bool goal_difference_significant = false;

  /// Significantly worse in win rate or goal difference.
  bool regression() const {
    return (win_rate_significant && new_win_rate < base_win_rate) ||
           (goal_difference_significant && new_goal_difference < base_goal_difference);
  }
};

/// One comparison per opponent that both results played, in the order of `base`; opponents of
/// only one result are left out (see `only_in_one`).
struct BenchComparison {
  std::vector<OpponentComparison> opponents;
  std::vector<std::string> only_in_one;  // "wall (only in NEW)"
  double alpha = kDefaultAlpha;
};

BenchComparison compare_bench_results(const BenchResult& base, const BenchResult& candidate,
                                      double alpha = kDefaultAlpha);

}  // namespace susano::scenarios
