// Minimum-total-cost assignment of rows (robots) to columns (roles) by the Hungarian algorithm,
// rectangular, exact on costs rounded to a microsecond, with ties broken by index.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>

namespace susano::ai {

/// Most rows (robots: pattern ids 0..15) and columns (roles) one problem may have.
inline constexpr int kMaxAssignmentRows = 16;
inline constexpr int kMaxAssignmentCols = 32;
/// [s] A cost above this, or not finite, counts as this: an infeasible pair that is only used
/// when nothing else fills the row or column.
inline constexpr double kInfeasibleCost = 1e3;
/// [s] Costs are rounded to this before solving, so totals compare exactly.
inline constexpr double kAssignmentCostResolution = 1e-6;

/// `cost` [s] as the solver counts it: clamped to +-kInfeasibleCost, kInfeasibleCost if not finite.
inline double assignment_cost(double cost) {
  return std::isfinite(cost) ? std::clamp(cost, -kInfeasibleCost, kInfeasibleCost)
                             : kInfeasibleCost;
}

/// The min(rows, cols) pairs with the smallest total of `costs` (rows x cols, row-major): each
/// row's column (-1: none) into `column_of_row`; returns the total. Ties go to lower rows, then
/// pair low rows with low columns. Bad sizes: 0, nothing written. Allocation-free.
double min_cost_assignment(std::span<const double> costs, int rows, int cols,
                           std::span<int> column_of_row);

}  // namespace susano::ai
