#include "ai/strategies/role_table.h"

#include <algorithm>
#include <span>

#include "ai/roles/time_cost.h"

namespace susano::ai {

namespace {
/// [s] the cost of a role for a robot that must not take it: more than any real time to reach.
constexpr double kForbiddenCost = 1.0e3;
}  // namespace

int RoleTable::add(std::uint32_t key, int tier, const Vec2& target) {
  if (count_ >= kMaxRoles) return -1;
  const auto i = static_cast<std::size_t>(count_);
  roles_[i] = Role{key, tier};
  targets_[i] = target;
  custom_[i].fill(-1.0);
  return count_++;
}

void RoleTable::set_cost(int role, int robot_index, double cost) {
  if (role < 0 || role >= count_ || robot_index < 0 || robot_index >= kMaxRobots) return;
  custom_[static_cast<std::size_t>(role)][static_cast<std::size_t>(robot_index)] =
      std::max(0.0, cost);
}

void RoleTable::exclude(int role, int robot_index) {
  set_cost(role, robot_index, kForbiddenCost);
}

const RoleAssignment& RoleTable::solve(StrategyContext& context) {
  const auto& ours = context.world.ours;
  const int n = std::min<int>(static_cast<int>(ours.size()), kMaxRobots);
  const auto roles = static_cast<std::size_t>(count_);
  for (int r = 0; r < n; ++r) {
    const TrackedRobot& robot = ours[static_cast<std::size_t>(r)];
    ids_[static_cast<std::size_t>(r)] = robot.id;
    for (std::size_t k = 0; k < roles; ++k) {
      const double custom = custom_[k][static_cast<std::size_t>(r)];
      const double cost = custom >= 0.0 ? custom
                                        : time_cost(robot.position, robot.velocity, targets_[k],
                                                    context.params.robot.limits);
      costs_[static_cast<std::size_t>(r) * roles + k] = cost;
    }
  }
  assignment_ = context.roles.assign(
      std::span<const std::uint32_t>(ids_.data(), static_cast<std::size_t>(n)),
      context.world.our_keeper, std::span<const Role>(roles_.data(), roles),
      std::span<const double>(costs_.data(), static_cast<std::size_t>(n) * roles));
  return assignment_;
}

}  // namespace susano::ai
