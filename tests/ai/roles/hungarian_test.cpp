// The Hungarian assignment: known optima (square, wide, tall), infeasible and negative costs,
// the rounding and tie rules, a brute-force check over many small matrices, no allocation.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "ai/roles/hungarian.h"
#include "allocation_counter.h"

namespace susano::ai {
namespace {

constexpr double kEps = 1e-9;

std::vector<int> solve(const std::vector<double>& costs, int rows, int cols, double* total) {
  std::vector<int> columns(static_cast<std::size_t>(rows), -2);
  *total = min_cost_assignment(costs, rows, cols, columns);
  return columns;
}

TEST(Hungarian, SquareKnownOptimum) {
  // Rows pick columns 1, 0, 2: 1 + 2 + 2 = 5; the diagonal costs 4 + 0 + 2 = 6, every other
  // permutation more.
  double total = 0.0;
  const auto c = solve({4, 1, 3,  //
                        2, 0, 5,  //
                        3, 2, 2},
                       3, 3, &total);
  EXPECT_EQ(c, (std::vector<int>{1, 0, 2}));
  EXPECT_NEAR(total, 5.0, kEps);
}

TEST(Hungarian, MoreRolesThanRobots) {
  // Two rows, three columns. Pairs: (0,1) + (1,0) = 2 + 2 = 4 is the unique minimum; the
  // greedy choice (row 0 takes its cheapest, column 0) costs 1 + 4 = 5.
  double total = 0.0;
  const auto c = solve({1, 2, 3,  //
                        2, 4, 6},
                       2, 3, &total);
  EXPECT_EQ(c, (std::vector<int>{1, 0}));
  EXPECT_NEAR(total, 4.0, kEps);
}

TEST(Hungarian, MoreRobotsThanRoles) {
  // Three rows, two columns: rows 1 and 2 take them (1 + 2 = 3); row 0 stays free.
  double total = 0.0;
  const auto c = solve({5, 9,  //
                        1, 8,  //
                        7, 2},
                       3, 2, &total);
  EXPECT_EQ(c, (std::vector<int>{-1, 0, 1}));
  EXPECT_NEAR(total, 3.0, kEps);
}

TEST(Hungarian, InfeasibleCostsAreUsedOnlyWhenNeeded) {
  // Infinity and NaN count as kInfeasibleCost, and so does anything above it: (0,1) + (1,0)
  // = 1 + 1000 beats (0,0) + (1,1) = 1000 + 1000.
  double total = 0.0;
  const double inf = std::numeric_limits<double>::infinity();
  const auto c = solve({inf, 1.0, std::nan(""), 1e6}, 2, 2, &total);
  EXPECT_EQ(c, (std::vector<int>{1, 0}));
  EXPECT_NEAR(total, 1.0 + kInfeasibleCost, kEps);
}

TEST(Hungarian, NegativeCosts) {
  double total = 0.0;
  const auto c = solve({-1, 0,  //
                        0, -1},
                       2, 2, &total);
  EXPECT_EQ(c, (std::vector<int>{0, 1}));
  EXPECT_NEAR(total, -2.0, kEps);
}

TEST(Hungarian, TiesGoToLowerRowsAndPairLowWithLow) {
  double total = 0.0;
  EXPECT_EQ(solve(std::vector<double>(9, 0.0), 3, 3, &total), (std::vector<int>{0, 1, 2}));
  // Rows 0 and 1 get the two columns; rows 2 and 3 nothing.
  EXPECT_EQ(solve(std::vector<double>(8, 1.0), 4, 2, &total), (std::vector<int>{0, 1, -1, -1}));
  // Two rows, four columns: the first two columns.
  EXPECT_EQ(solve(std::vector<double>(8, 1.0), 2, 4, &total), (std::vector<int>{0, 1}));
  EXPECT_NEAR(total, 2.0, kEps);
}

TEST(Hungarian, DifferencesBelowTheResolutionAreTies) {
  // The swap is cheaper by 2e-7 s, which rounds to nothing: the tie rule keeps the diagonal.
  double total = 0.0;
  EXPECT_EQ(solve({1e-7, 0, 0, 1e-7}, 2, 2, &total), (std::vector<int>{0, 1}));
  // By 2e-6 s it is not a tie.
  EXPECT_EQ(solve({1e-6, 0, 0, 1e-6}, 2, 2, &total), (std::vector<int>{1, 0}));
}

TEST(Hungarian, EmptyAndOutOfRange) {
  double total = 1.0;
  EXPECT_TRUE(solve({}, 0, 3, &total).empty());
  EXPECT_EQ(total, 0.0);
  EXPECT_EQ(solve({}, 2, 0, &total), (std::vector<int>{-1, -1}));
  // Too many rows, a short cost span: nothing assigned, the output untouched.
  std::vector<int> columns(17, -2);
  EXPECT_EQ(min_cost_assignment(std::vector<double>(17, 0.0), 17, 1, columns), 0.0);
  EXPECT_EQ(columns[0], -2);
  EXPECT_EQ(min_cost_assignment(std::vector<double>(3, 0.0), 2, 2, columns), 0.0);
  EXPECT_EQ(columns[0], -2);
}

/// The smallest total over all assignments of min(rows, cols) pairs, by enumeration.
double brute_force(const std::vector<double>& costs, int rows, int cols) {
  const bool wide = rows <= cols;
  const int n = wide ? rows : cols;  // the side that is fully assigned
  const int m = wide ? cols : rows;
  std::vector<int> perm(static_cast<std::size_t>(m));
  std::iota(perm.begin(), perm.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const int r = wide ? i : perm[i];
      const int c = wide ? perm[i] : i;
      sum += costs[static_cast<std::size_t>(r) * cols + c];
    }
    best = std::min(best, sum);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST(Hungarian, MatchesBruteForceOnSmallMatrices) {
  std::mt19937 rng(12345);
  for (int rows = 1; rows <= 6; ++rows) {
    for (int cols = 1; cols <= 7; ++cols) {
      for (int trial = 0; trial < 20; ++trial) {
        std::vector<double> costs(static_cast<std::size_t>(rows) * cols);
        // Coarse values (tenths) so that ties happen too.
        for (double& c : costs) c = static_cast<double>(rng() % 50) / 10.0;
        double total = 0.0;
        const auto columns = solve(costs, rows, cols, &total);
        EXPECT_NEAR(total, brute_force(costs, rows, cols), 1e-9) << rows << "x" << cols;
        // A valid assignment: min(rows, cols) distinct columns.
        std::vector<int> used;
        for (int c : columns) {
          if (c >= 0) used.push_back(c);
        }
        std::sort(used.begin(), used.end());
        EXPECT_EQ(std::adjacent_find(used.begin(), used.end()), used.end());
        EXPECT_EQ(static_cast<int>(used.size()), std::min(rows, cols));
      }
    }
  }
}

TEST(Hungarian, LargestProblemWithoutAllocation) {
  std::array<double, kMaxAssignmentRows * kMaxAssignmentCols> costs;
  for (std::size_t i = 0; i < costs.size(); ++i) costs[i] = static_cast<double>((i * 37) % 101);
  std::array<int, kMaxAssignmentRows> columns;
  const test::AllocationCounter counter;
  const double total = min_cost_assignment(costs, kMaxAssignmentRows, kMaxAssignmentCols, columns);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_GE(total, 0.0);
  for (int c : columns) EXPECT_GE(c, 0);
}

}  // namespace
}  // namespace susano::ai
