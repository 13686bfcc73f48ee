// Tier by tier: the optimal assignment of the tier's roles to the free robots, compared with the
// one that keeps last tick's holders on their roles (the rest filled optimally around them).
#include "ai/roles/role_assignment.h"

#include <algorithm>
#include <limits>

namespace susano::ai {

namespace {

constexpr std::size_t kCostCapacity =
    static_cast<std::size_t>(kMaxAssignmentRows) * kMaxAssignmentCols;

/// One tier's problem: which robots (rows) and roles (columns), as indices into the call's spans.
struct TierProblem {
  std::array<int, kMaxAssignmentRows> robots{};
  std::array<int, kMaxAssignmentCols> roles{};
  int rows = 0;
  int cols = 0;
};

/// Solves `tier` restricted to the rows and columns not marked in `skip_row` / `skip_col`;
/// writes the chosen tier column per tier row into `column_of_row` (untouched for skipped rows)
/// and returns the total.
double solve_part(const TierProblem& tier, std::span<const double> costs, int n_roles,
                  const std::array<bool, kMaxAssignmentRows>& skip_row,
                  const std::array<bool, kMaxAssignmentCols>& skip_col,
                  std::array<int, kMaxAssignmentRows>& column_of_row) {
  std::array<int, kMaxAssignmentRows> rows{};
  std::array<int, kMaxAssignmentCols> cols{};
  int n = 0;
  int m = 0;
  for (int i = 0; i < tier.rows; ++i) {
    if (!skip_row[i]) rows[n++] = i;
  }
  for (int j = 0; j < tier.cols; ++j) {
    if (!skip_col[j]) cols[m++] = j;
  }
  std::array<double, kCostCapacity> sub;
  for (int i = 0; i < n; ++i) {
    const std::size_t robot = static_cast<std::size_t>(tier.robots[rows[i]]);
    for (int j = 0; j < m; ++j) {
      sub[static_cast<std::size_t>(i) * m + j] = costs[robot * n_roles + tier.roles[cols[j]]];
    }
  }
  std::array<int, kMaxAssignmentRows> picked{};
  const double total =
      min_cost_assignment(std::span(sub).first(static_cast<std::size_t>(n) * m), n, m, picked);
  for (int i = 0; i < n; ++i) column_of_row[rows[i]] = picked[i] < 0 ? -1 : cols[picked[i]];
  return total;
}

}  // namespace

RoleAssignment RoleAssigner::assign(std::span<const std::uint32_t> robot_ids,
                                    std::optional<std::uint32_t> keeper_id,
                                    std::span<const Role> roles, std::span<const double> costs) {
  RoleAssignment out;
  out.robot_of_role.fill(-1);
  out.role_of_robot.fill(-1);
  const int n_robots = static_cast<int>(robot_ids.size());
  const int n_roles = static_cast<int>(roles.size());
  if (n_robots > kMaxAssignmentRows || n_roles > kMaxAssignmentCols ||
      costs.size() < static_cast<std::size_t>(n_robots) * n_roles) {
    reset();
    return out;
  }

  std::array<bool, kMaxAssignmentRows> taken{};
  for (int r = 0; r < n_robots; ++r) {
    if (keeper_id && robot_ids[r] == *keeper_id) {
      out.keeper = r;
      taken[r] = true;
      break;
    }
  }

  // Tiers in ascending order: the smallest tier value above the last one, until none is left.
  std::optional<int> last_tier;
  while (true) {
    std::optional<int> tier_value;
    for (const Role& role : roles) {
      if (last_tier && role.tier <= *last_tier) continue;
      if (!tier_value || role.tier < *tier_value) tier_value = role.tier;
    }
    if (!tier_value) break;
    last_tier = tier_value;

    TierProblem tier;
    for (int j = 0; j < n_roles; ++j) {
      if (roles[j].tier == *tier_value) tier.roles[tier.cols++] = j;
    }
    for (int r = 0; r < n_robots; ++r) {
      if (!taken[r]) tier.robots[tier.rows++] = r;
    }
    if (tier.rows == 0) continue;

    // The optimum of the whole tier.
    const std::array<bool, kMaxAssignmentRows> no_rows{};
    const std::array<bool, kMaxAssignmentCols> no_cols{};
    std::array<int, kMaxAssignmentRows> best{};
    const double best_total = solve_part(tier, costs, n_roles, no_rows, no_cols, best);

    // Last tick's holders that are free and whose roles are still asked for keep them; the rest
    // is filled optimally around them.
    std::array<bool, kMaxAssignmentRows> kept_row{};
    std::array<bool, kMaxAssignmentCols> kept_col{};
    std::array<int, kMaxAssignmentRows> keep{};
    keep.fill(-1);
    double kept_total = 0.0;
    bool any_kept = false;
    for (int j = 0; j < tier.cols; ++j) {
      const std::uint32_t key = roles[tier.roles[j]].key;
      for (int h = 0; h < previous_count_; ++h) {
        if (previous_[h].key != key) continue;
        for (int i = 0; i < tier.rows; ++i) {
          if (robot_ids[tier.robots[i]] != previous_[h].robot_id || kept_row[i]) continue;
          kept_row[i] = true;
          kept_col[j] = true;
          keep[i] = j;
          kept_total += assignment_cost(
              costs[static_cast<std::size_t>(tier.robots[i]) * n_roles + tier.roles[j]]);
          any_kept = true;
        }
        break;
      }
    }
    const std::array<int, kMaxAssignmentRows>* chosen = &best;
    if (any_kept) {
      kept_total += solve_part(tier, costs, n_roles, kept_row, kept_col, keep);
      if (kept_total <= best_total + params_.switch_margin) chosen = &keep;
    }

    for (int i = 0; i < tier.rows; ++i) {
      const int j = (*chosen)[i];
      if (j < 0) continue;
      const int robot = tier.robots[i];
      const int role = tier.roles[j];
      out.robot_of_role[role] = robot;
      out.role_of_robot[robot] = role;
      out.total_cost += assignment_cost(costs[static_cast<std::size_t>(robot) * n_roles + role]);
      taken[robot] = true;
    }
  }

  previous_count_ = 0;
  for (int j = 0; j < n_roles; ++j) {
    if (out.robot_of_role[j] < 0) continue;
    previous_[previous_count_++] = {roles[j].key, robot_ids[out.robot_of_role[j]]};
  }
  return out;
}

}  // namespace susano::ai
