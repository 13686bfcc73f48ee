// Time-to-reach cost matrices for role assignment.
#include "ai/roles/time_cost.h"

#include "ai/bang_bang.h"
#include "ai/evaluation/reach.h"

namespace susano::ai {

double time_cost(const Vec2& position, const Vec2& velocity, const Vec2& target,
                 const RobotLimits& limits, TimeCostModel model) {
  if (model == TimeCostModel::kSynchronized) {
    return bang_bang_time_2d(position, target, velocity, limits);
  }
  return arrival_time(position, velocity, target, limits);
}

void fill_time_costs(std::span<const TrackedRobot> robots, std::span<const Vec2> targets,
                     const RobotLimits& limits, std::span<double> costs, TimeCostModel model) {
  const std::size_t n = robots.size();
  const std::size_t m = targets.size();
  if (costs.size() < n * m) return;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < m; ++j) {
      costs[i * m + j] =
          time_cost(robots[i].position, robots[i].velocity, targets[j], limits, model);
    }
  }
}

}  // namespace susano::ai
