// Interception risk: for each robot near enough to matter, the largest ball-minus-robot time over
// sampled points of each touchable stretch from the robot's nearest point on.
#include "ai/evaluation/pass_risk.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace susano::ai {

namespace {

/// Guards the division by time_scale [s].
constexpr double kMinTimeScale = 1e-9;

}  // namespace

PassRisk pass_risk(const PassPath& path, std::span<const TrackedRobot> robots, double within,
                   const PassRiskParams& params, std::optional<std::uint32_t> ignore) {
  PassRisk out;
  const double end_time = path.time_at(path.length());  // the latest the ball is on the path
  const double reaction = std::max(0.0, params.reach.reaction_time);
  const double scale = std::max(params.time_scale, kMinTimeScale);
  const Segment segment{path.from(), path.to()};
  const int samples = std::max(1, params.samples);
  const BangBangLimits limits = bang_bang_limits(params.reach.limits);

  // A bound for each robot: none reaches the segment sooner than flat out from its present
  // speed in the best direction, so none is there more than end_time - earliest before the
  // ball. Robots are tried by that bound, worst first, until the bound cannot beat the worst
  // margin found (or is below -scale: no risk).
  struct Candidate {
    double bound;
    int index;
  };
  std::array<Candidate, kMaxRiskRobots> order;
  int n = 0;
  const std::size_t count = std::min(robots.size(), order.size());
  for (std::size_t k = 0; k < count; ++k) {
    const TrackedRobot& robot = robots[k];
    if (ignore && robot.id == *ignore) continue;
    const double speed = robot.velocity.norm();
    const BangBangLimits fastest{limits.acc_speedup, limits.acc_brake,
                                 std::max(limits.max_speed, speed)};
    const double earliest =
        reach_time(segment.distance_to(robot.position) - within, speed, fastest);
    const double bound = end_time - earliest;  // +infinity when the ball stops short
    if (!(bound > -scale)) continue;
    int i = n++;
    for (; i > 0 && order[i - 1].bound < bound; --i) order[i] = order[i - 1];
    order[i] = {bound, static_cast<int>(k)};
  }

  for (int c = 0; c < n && order[c].bound > out.margin; ++c) {
    const TrackedRobot& robot = robots[order[c].index];
    const Vec2 coasted = robot.position + robot.velocity * reaction;
    const double nearest = (coasted - path.from()).dot(path.direction());
    double best = -std::numeric_limits<double>::infinity();
    Vec2 best_point = path.from();
    const auto try_at = [&](double s) {
      const Vec2 p = path.point_at(s);
      const double margin = path.time_at(s) - robot_reach_time(robot, p, within, params.reach);
      if (margin > best) {
        best = margin;
        best_point = p;
      }
    };
    for (const DistanceInterval& stretch : path.touchable()) {
      if (stretch.to <= nearest) {
        try_at(stretch.to);  // the ball only gets later as the robot gets nearer: its end
        continue;
      }
      const double start = std::max(stretch.from, nearest);
      if (samples == 1) {
        try_at(start);
        continue;
      }
      const double step = (stretch.to - start) / (samples - 1);
      for (int i = 0; i < samples; ++i) try_at(start + i * step);
    }
    if (best > out.margin) {
      out.margin = best;
      out.robot = order[c].index;
      out.point = best_point;
      if (best >= 0.0) break;  // risk 1: no robot can make it worse
    }
  }
  if (out.robot >= 0) out.risk = std::clamp(1.0 + out.margin / scale, 0.0, 1.0);
  return out;
}

}  // namespace susano::ai
