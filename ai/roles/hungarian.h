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

/// Assigns min(rows, cols) pairs with the smallest total of `costs` (row-major, rows x cols).
/// Totals equal after rounding go to the lower row indices (when rows > cols), then pair lower
/// rows with lower columns. Writes each row's column (-1: none) into `column_of_row` (at least
/// `rows` long) and returns the total of the assigned (clamped) costs; returns 0 and assigns
/// nothing when a size is out of range or a span is too short. Allocation-free.
double min_cost_assignment(std::span<const double> costs, int rows, int cols,
                           std::span<int> column_of_row);

}  // namespace susano::ai
