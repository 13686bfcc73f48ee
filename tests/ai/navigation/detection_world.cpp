// TEST-ONLY detection adapter (see the header): merge cameras by capture time, fit a line per
// robot, extrapolate to the tick.
#include "detection_world.h"

#include <algorithm>
#include <cmath>

#include "common/geometry.h"

namespace susano::ai::testing {

namespace {
constexpr double kMillimetre = 1e-3;
// Two detections within this of each other [s] belong to one capture (cameras of one frame).
constexpr double kSameCapture = 1e-6;
}  // namespace

DetectionWorld::DetectionWorld(const FieldGeometry& field, TeamColor own_color,
                               bool own_goal_on_positive_x, DetectionWorldParams params)
    : params_(params), frame_(own_goal_on_positive_x) {
  params_.window = std::clamp(params_.window, 1, kMaxWindow);
  world_.field = field;
  world_.own_color = own_color;
  world_.ours.reserve(16);
  world_.theirs.reserve(16);
}

void DetectionWorld::add(Track& track, double time, const Vec2& position, double orientation) {
  if (track.count > 0) {
    Sample& last = track.samples[(track.next + kMaxWindow - 1) % kMaxWindow];
    if (std::abs(last.time - time) < kSameCapture) {
      // Another camera's view of the same capture: average.
      last.position = (last.position * last.merged + position) / (last.merged + 1);
      ++last.merged;
      return;
    }
    if (time < last.time) return;
  }
  track.samples[track.next] = Sample{time, position, orientation, 1};
  track.next = (track.next + 1) % kMaxWindow;
  track.count = std::min(track.count + 1, kMaxWindow);
}

bool DetectionWorld::estimate(const Track& track, double time, Vec2& position, Vec2& velocity,
                              double& orientation, double& omega) const {
  if (track.count == 0) return false;
  const int n = std::min(track.count, params_.window);
  const Sample& newest = track.samples[(track.next + kMaxWindow - 1) % kMaxWindow];
  if (n == 1) {
    position = newest.position;
    velocity = Vec2::Zero();
    orientation = newest.orientation;
    omega = 0.0;
    return true;
  }
  // Least squares p = p0 + v (t - t_newest) over the window.
  double st = 0, stt = 0;
  Vec2 sp = Vec2::Zero(), stp = Vec2::Zero();
  double sa = 0, sta = 0;
  double unwrapped = newest.orientation;
  for (int i = 0; i < n; ++i) {
    const Sample& s = track.samples[(track.next + kMaxWindow - 1 - i) % kMaxWindow];
    const double t = s.time - newest.time;
    st += t;
    stt += t * t;
    sp += s.position;
    stp += t * s.position;
    // Orientation unwrapped backwards from the newest.
    if (i > 0) {
      const Sample& later = track.samples[(track.next + kMaxWindow - i) % kMaxWindow];
      unwrapped -= angle_difference(later.orientation, s.orientation);
    }
    sa += unwrapped;
    sta += t * unwrapped;
  }
  const double det = n * stt - st * st;
  if (std::abs(det) < 1e-12) return false;
  velocity = (n * stp - st * sp) / det;
  const Vec2 p0 = (sp - velocity * st) / n;
  omega = (n * sta - st * sa) / det;
  const double a0 = (sa - omega * st) / n;
  const double ahead = time - newest.time;
  position = p0 + velocity * ahead;
  orientation = normalize_angle(a0 + omega * ahead);
  return true;
}

void DetectionWorld::update(std::span<const SSL_WrapperPacket> packets, double time) {
  for (const SSL_WrapperPacket& packet : packets) {
    if (!packet.has_detection()) continue;
    const SSL_DetectionFrame& f = packet.detection();
    const double t = f.t_capture();
    for (int team = 0; team < 2; ++team) {
      const auto& list =
          team == static_cast<int>(TeamColor::kBlue) ? f.robots_blue() : f.robots_yellow();
      for (const SSL_DetectionRobot& r : list) {
        if (r.robot_id() >= 16) continue;
        add(robots_[team][r.robot_id()], t, Vec2(r.x(), r.y()) * kMillimetre, r.orientation());
      }
    }
    if (f.balls_size() > 0) {
      add(ball_, t, Vec2(f.balls(0).x(), f.balls(0).y()) * kMillimetre, 0.0);
    }
  }
  world_.time = time;
  world_.ours.clear();
  world_.theirs.clear();
  for (int team = 0; team < 2; ++team) {
    const bool ours = team == static_cast<int>(world_.own_color);
    for (std::uint32_t id = 0; id < 16; ++id) {
      TrackedRobot r;
      Vec2 p, v;
      double a, w;
      if (!estimate(robots_[team][id], time, p, v, a, w)) continue;
      r.id = id;
      r.ours = ours;
      r.position = frame_.to_team(p);
      r.velocity = frame_.to_team(v);
      r.orientation = frame_.to_team(a);
      r.angular_velocity = w;
      r.last_seen = time;
      (ours ? world_.ours : world_.theirs).push_back(r);
    }
  }
  Vec2 p, v;
  double a, w;
  if (estimate(ball_, time, p, v, a, w)) {
    world_.ball.position = frame_.to_team(p);
    world_.ball.velocity = frame_.to_team(v);
    world_.ball.visible = true;
    world_.ball.last_seen = time;
  }
}

}  // namespace susano::ai::testing
