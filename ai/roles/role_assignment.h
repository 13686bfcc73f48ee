// Roles to robots by minimum total cost (the Hungarian algorithm): the goalkeeper first, fixed to
// the referee's keeper id, then tiers of roles in priority order, with a hysteresis against
// flicker.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "ai/roles/hungarian.h"

namespace susano::ai {

/// One role a strategy wants filled this tick.
struct Role {
  std::uint32_t key = 0;  // names the role across ticks for the hysteresis; unique within a tick
  int tier = 0;           // lower tiers are filled first, each from the robots still free
};

/// How stable the assignment is.
struct RoleAssignmentParams {
  /// [s] A tier keeps last tick's robots on their roles unless the optimum saves more than this
  /// in total (about ten times the noise of a time to reach; Susano's choice).
  double switch_margin = 0.2;
};

/// Who does what. Indices refer to the spans given to RoleAssigner::assign.
struct RoleAssignment {
  std::array<int, kMaxAssignmentCols> robot_of_role{};  // robot index per role, -1: unfilled
  std::array<int, kMaxAssignmentRows> role_of_robot{};  // role index per robot, -1: none
  int keeper = -1;          // index of the robot with the keeper id, -1: not on the field
  double total_cost = 0.0;  // [s] sum of the filled roles' costs (as the solver counts them)
};

/// Assigns roles tick after tick and remembers the last assignment for the hysteresis.
/// Allocation-free.
class RoleAssigner {
 public:
  explicit RoleAssigner(RoleAssignmentParams params = {}) : params_(params) {}

  /// Our `robot_ids` (id order: ties go to the lower id), the referee's `keeper_id`, `roles`, and
  /// `costs` robots x roles row-major [s]. Bad sizes give an empty assignment.
  RoleAssignment assign(std::span<const std::uint32_t> robot_ids,
                        std::optional<std::uint32_t> keeper_id, std::span<const Role> roles,
                        std::span<const double> costs);
  /// Forget the last assignment (no hysteresis on the next call).
  void reset() { previous_count_ = 0; }
  const RoleAssignmentParams& params() const { return params_; }

 private:
  struct Held {
    std::uint32_t key = 0;
    std::uint32_t robot_id = 0;
  };
  RoleAssignmentParams params_;
  std::array<Held, kMaxAssignmentCols> previous_{};
  int previous_count_ = 0;
};

}  // namespace susano::ai
