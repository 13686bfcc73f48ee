// Time-to-reach cost matrices for role assignment.
#include "ai/roles/time_cost.h"

#include "ai/bang_bang.h"

namespace susano::ai {

void fill_time_costs(std::span<const TrackedRobot> robots, std::span<const Vec2> targets,
                     const RobotLimits& limits, std::span<double> costs) {
  const std::size_t n = robots.size();
  const std::size_t m = targets.size();
  if (costs.size() < n * m) return;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < m; ++j) {
      costs[i * m + j] =
          bang_bang_time_2d(robots[i].position, targets[j], robots[i].velocity, limits);
    }
  }
}

}  // namespace susano::ai
