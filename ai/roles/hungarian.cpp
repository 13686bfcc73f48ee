// The Hungarian algorithm with potentials (Kuhn-Munkres, O(rows^2 cols)) on integer costs: the
// seconds are rounded to microseconds and scaled, and a small index term added, so that the
// optimum is exact and ties resolve the same way on every machine.
#include "ai/roles/hungarian.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace susano::ai {

namespace {

using Cost = std::int64_t;

/// Larger than any sum of potentials: entries are below 2^52 (1e9 microseconds times 2^21
/// scaled), potentials below 32 times that.
constexpr Cost kInfinity = std::numeric_limits<Cost>::max() / 4;
/// Rounded costs are multiplied by this, which exceeds any total of the tie-break term (at most
/// 16 rows x (15 B + 16 x 31) with B = 16 x 16 x 31 + 1, about 1.9e6 < 2^21).
constexpr Cost kTieScale = Cost{1} << 21;

Cost rounded(double cost) {
  return static_cast<Cost>(std::llround(assignment_cost(cost) / kAssignmentCostResolution));
}

}  // namespace

double min_cost_assignment(std::span<const double> costs, int rows, int cols,
                           std::span<int> column_of_row) {
  if (rows < 0 || cols < 0 || rows > kMaxAssignmentRows || cols > kMaxAssignmentCols) return 0.0;
  if (column_of_row.size() < static_cast<std::size_t>(rows)) return 0.0;
  if (costs.size() < static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols)) return 0.0;
  std::fill_n(column_of_row.begin(), rows, -1);
  if (rows == 0 || cols == 0) return 0.0;

  // The solver needs n <= m: with more rows than columns it works on the transpose.
  const bool transposed = rows > cols;
  const int n = transposed ? cols : rows;
  const int m = transposed ? rows : cols;
  const int k = n;  // pairs in the assignment
  // Tie-break w(i, j) = i B + (R - i) j on the original row i and column j: the first term
  // prefers lower rows to be assigned at all (B exceeds every total of the second), the second
  // pairs lower rows with lower columns (a rearrangement: coefficients fall as i grows).
  const Cost big_b = Cost{k} * rows * (cols - 1) + 1;
  constexpr int kMax = kMaxAssignmentCols;
  std::array<Cost, (kMax + 1) * (kMax + 1)> a;  // 1-indexed n x m, only [1..n][1..m] is read
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const Cost w = Cost{r} * big_b + Cost{rows - r} * c;
      const Cost v = rounded(costs[static_cast<std::size_t>(r) * cols + c]) * kTieScale + w;
      const int i = transposed ? c + 1 : r + 1;
      const int j = transposed ? r + 1 : c + 1;
      a[static_cast<std::size_t>(i) * (kMax + 1) + j] = v;
    }
  }
  const auto at = [&a](int i, int j) { return a[static_cast<std::size_t>(i) * (kMax + 1) + j]; };

  std::array<Cost, kMax + 1> u{};
  std::array<Cost, kMax + 1> v{};
  std::array<int, kMax + 1> p{};  // p[j]: the row matched to column j (0: none)
  std::array<int, kMax + 1> way{};
  std::array<Cost, kMax + 1> minv{};
  std::array<bool, kMax + 1> used{};
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::fill_n(minv.begin(), m + 1, kInfinity);
    std::fill_n(used.begin(), m + 1, false);
    do {
      used[j0] = true;
      const int i0 = p[j0];
      Cost delta = kInfinity;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const Cost cur = at(i0, j) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }

  double total = 0.0;
  for (int j = 1; j <= m; ++j) {
    if (p[j] == 0) continue;
    const int r = transposed ? j - 1 : p[j] - 1;
    const int c = transposed ? p[j] - 1 : j - 1;
    column_of_row[r] = c;
    total += assignment_cost(costs[static_cast<std::size_t>(r) * cols + c]);
  }
  return total;
}

}  // namespace susano::ai
