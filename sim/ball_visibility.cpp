// Sampling the ball's disc that faces the camera on a square grid (as ER-Force does), and
// clipping each sample's ray to the camera against the robots near the ball.
#include "sim/ball_visibility.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <Eigen/Geometry>

#include "common/geometry.h"
#include "common/ids.h"

namespace susano::sim {

namespace {

// Samples lie on a square grid of this many steps per ball radius, inside the disc: 69 points
// resolve the visible fraction to about 1.5%.
constexpr int kGridSteps = 5;
constexpr std::size_t kMaxSamples = (2 * kGridSteps + 1) * (2 * kGridSteps + 1);
// A robot whose hull the ray from the ball's centre misses by more than the ball's radius hides
// no part of it; this much [m] is added to that bound for rounding.
constexpr double kHullMargin = 1e-6;
// Below this [m] the direction to the camera counts as vertical.
constexpr double kVerticalTolerance = 1e-9;

struct Samples {
  std::array<double, kMaxSamples> u{};  // [radius] in-disc coordinates
  std::array<double, kMaxSamples> v{};
  std::size_t count = 0;
};

constexpr Samples make_samples() {
  Samples s;
  for (int i = -kGridSteps; i <= kGridSteps; ++i) {
    for (int j = -kGridSteps; j <= kGridSteps; ++j) {
      if (i * i + j * j >= kGridSteps * kGridSteps) continue;
      s.u[s.count] = static_cast<double>(i) / kGridSteps;
      s.v[s.count] = static_cast<double>(j) / kGridSteps;
      ++s.count;
    }
  }
  return s;
}

constexpr Samples kSamples = make_samples();

/// One robot's hull as the ray test needs it.
struct Hull {
  Vec2 centre;    // [m]
  Vec2 forward;   // unit heading
  double radius;  // [m] (inflated by the ball's radius in the pre-test)
  double front;   // [m] centre to the flat front (inflated likewise)
  double height;  // [m]
};

/// True when the segment from `from` to `to` (`to` above the hull) passes through `hull`.
bool segment_hits(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Hull& hull) {
  if (from.z() >= hull.height) return false;
  // Below the top for t in [0, t_top].
  double t_max = (hull.height - from.z()) / (to.z() - from.z());
  double t_min = 0.0;
  const Vec2 d = (to - from).head<2>();
  const Vec2 e = from.head<2>() - hull.centre;
  // Inside the circle: |e + t d|^2 <= r^2.
  const double a = d.squaredNorm();
  const double b = e.dot(d);
  const double c = e.squaredNorm() - hull.radius * hull.radius;
  if (a <= 0.0) {
    if (c > 0.0) return false;
  } else {
    const double discriminant = b * b - a * c;
    if (discriminant < 0.0) return false;
    const double root = std::sqrt(discriminant);
    t_min = std::max(t_min, (-b - root) / a);
    t_max = std::min(t_max, (-b + root) / a);
  }
  // Behind the flat front: (e + t d) . forward <= front.
  const double along = e.dot(hull.forward);
  const double rate = d.dot(hull.forward);
  if (rate > 0.0) {
    t_max = std::min(t_max, (hull.front - along) / rate);
  } else if (rate < 0.0) {
    t_min = std::max(t_min, (hull.front - along) / rate);
  } else if (along > hull.front) {
    return false;
  }
  return t_min <= t_max;
}

}  // namespace

BallVisibility ball_visibility(const Eigen::Vector3d& camera, const Eigen::Vector3d& centre,
                               double radius, std::span<const RobotState> robots,
                               const std::array<RobotSpecs, 2>& specs) {
  BallVisibility result;
  result.centre = centre;
  // The robots that could hide part of the ball: the ray from the centre meets their hull grown
  // by the ball's radius. Few robots are ever that close, so this loop is the usual cost.
  std::array<Hull, 2 * (kMaxRobotId + 1)> near{};
  std::size_t near_count = 0;
  // The ray climbs above every grown hull within this horizontal distance [m] of the ball.
  const double tallest = std::max(specs[0].height, specs[1].height) + radius + kHullMargin;
  const double widest = std::max(specs[0].radius, specs[1].radius) + radius + kHullMargin;
  const double climb = std::clamp((tallest - centre.z()) / (camera.z() - centre.z()), 0.0, 1.0);
  const double reach = widest + climb * (camera - centre).head<2>().norm();
  for (const RobotState& robot : robots) {
    if ((robot.position - centre.head<2>()).squaredNorm() > reach * reach) continue;
    const RobotSpecs& s = specs[static_cast<int>(robot.id.team)];
    const Hull grown{robot.position,
                     {std::cos(robot.orientation), std::sin(robot.orientation)},
                     s.radius + radius + kHullMargin,
                     s.center_to_dribbler + radius + kHullMargin,
                     s.height + radius + kHullMargin};
    if (!segment_hits(centre, camera, grown) || near_count == near.size()) continue;
    near[near_count++] = {grown.centre, grown.forward, s.radius, s.center_to_dribbler, s.height};
  }
  if (near_count == 0) return result;

  // The disc through the centre facing the camera, spanned by two unit vectors across the view.
  const Eigen::Vector3d view = (camera - centre).normalized();
  Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(view);
  if (across.norm() < kVerticalTolerance) across = Eigen::Vector3d::UnitX();
  across.normalize();
  const Eigen::Vector3d up = view.cross(across);
  std::size_t visible = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < kSamples.count; ++i) {
    const Eigen::Vector3d point = centre + radius * (kSamples.u[i] * across + kSamples.v[i] * up);
    bool hidden = false;
    for (std::size_t k = 0; k < near_count && !hidden; ++k) {
      hidden = segment_hits(point, camera, near[k]);
    }
    if (hidden) continue;
    ++visible;
    sum += point;
  }
  result.fraction = static_cast<double>(visible) / static_cast<double>(kSamples.count);
  if (visible > 0) {
    result.centre = sum / static_cast<double>(visible);
    result.centre.z() = centre.z();  // the camera reports the visible part's centre on its plane
  }
  return result;
}

}  // namespace susano::sim
