// Passing lanes: point-to-segment distances against the touching distance plus a clearance.
#include "ai/evaluation/passing_lane.h"

#include "common/geometry.h"

namespace susano::ai {

int lane_blockers(const Vec2& from, const Vec2& to, std::span<const TrackedRobot> robots,
                  double robot_radius, double ball_radius, const PassingLaneParams& params,
                  std::optional<std::uint32_t> ignore) {
  const Segment lane{from, to};
  const double reach = robot_radius + ball_radius + params.clearance;
  int count = 0;
  for (const TrackedRobot& r : robots) {
    if (ignore && r.id == *ignore) continue;
    if (lane.distance_to(r.position) < reach) ++count;
  }
  return count;
}

bool passing_lane_free(const WorldState& world, const Vec2& to, const PassingLaneParams& params) {
  return lane_blockers(world.ball.position, to, world.theirs, world.field.max_robot_radius,
                       world.field.ball_radius, params) == 0;
}

}  // namespace susano::ai
