// The roles one strategy wants filled this tick, each with a target, and their assignment to our
// robots by minimum total time (RoleAssigner: the keeper apart, tiers in order, hysteresis).
#pragma once

#include <array>
#include <cstdint>

#include "ai/roles/role_assignment.h"
#include "ai/strategies/strategy_context.h"

namespace susano::ai {

class RoleTable {
 public:
  static constexpr int kMaxRoles = kMaxAssignmentCols;
  static constexpr int kMaxRobots = kMaxAssignmentRows;

  /// Starts a new table.
  void clear() { count_ = 0; }
  /// Adds a role (`key` unique within the strategy and stable across ticks, `tier` 0 first)
  /// whose cost is each robot's time to `target` [m]; returns its index (-1 when full).
  int add(std::uint32_t key, int tier, const Vec2& target);
  /// Replaces the cost [s] of role `role` for robot `robot_index` (world.ours order).
  void set_cost(int role, int robot_index, double cost);
  /// Assigns our robots (the keeper apart, and robots `excluded` says no to) to the roles.
  const RoleAssignment& solve(StrategyContext& context);
  /// Role `role`'s target [m].
  const Vec2& target(int role) const { return targets_[static_cast<std::size_t>(role)]; }
  int count() const { return count_; }
  /// The robot index (world.ours order) on role `role`, -1 when unfilled.
  int robot_of(int role) const {
    return role >= 0 && role < count_ ? assignment_.robot_of_role[static_cast<std::size_t>(role)]
                                      : -1;
  }
  /// The role of robot index `robot`, -1 when none.
  int role_of(int robot) const {
    return robot >= 0 && robot < kMaxRobots
               ? assignment_.role_of_robot[static_cast<std::size_t>(robot)]
               : -1;
  }
  /// Robot index `robot_index` must not take role `role` this tick (e.g. banned from the ball):
  /// a cost above any time to reach.
  void exclude(int role, int robot_index);

 private:
  std::array<Role, kMaxRoles> roles_{};
  std::array<Vec2, kMaxRoles> targets_{};
  std::array<std::array<double, kMaxRobots>, kMaxRoles> custom_{};  // [role][robot] [s], <0 none
  std::array<std::uint32_t, kMaxRobots> ids_{};
  std::array<double, kMaxRobots * kMaxRoles> costs_{};
  RoleAssignment assignment_;
  int count_ = 0;
};

}  // namespace susano::ai
