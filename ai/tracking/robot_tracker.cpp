// Per-id association with a distance gate, restart after repeated outliers, windowed
// acceleration, clamped extrapolation.
#include "ai/tracking/robot_tracker.h"

#include <algorithm>
#include <cmath>

#include "ai/tracking/onboard_model.h"
#include "common/geometry.h"

namespace susano::ai {

namespace {
constexpr double kMetresPerMillimetre = 0.001;
/// Times closer than this [s] count as equal: a command sent at a tick governs the motion from
/// that tick on, and sums of integration steps land a rounding error beside the next tick.
constexpr double kTimeTolerance = 1e-6;
}  // namespace

void RobotTracker::reset() {
  for (Track& track : tracks_) track = Track{};
}

RobotEstimate RobotTracker::extrapolate(const RobotFilterParams& params, const Track& track,
                                        double t) const {
  RobotEstimate e = track.filter.current();
  const double dt = std::clamp(t - track.filter.time(), 0.0, params.max_extrapolation);
  const Eigen::Vector2d a = clamp_acceleration(e.velocity, e.acceleration, params.limits);
  e.position += e.velocity * dt + 0.5 * dt * dt * a;
  e.velocity += a * dt;
  e.orientation = normalize_angle(e.orientation + e.angular_velocity * dt);
  e.acceleration = a;
  return e;
}

std::optional<RobotEstimate> RobotTracker::predict_commanded(
    const RobotFilterParams& params, const Track& track, double t, std::uint32_t id,
    const CommandHistory& commands, const CommandPredictionParams& command_params) const {
  RobotEstimate e = track.filter.current();
  double s = track.filter.time();
  const double end = std::min(t, s + params.max_extrapolation);
  if (!commands.active(id, s + kTimeTolerance - command_params.latency, command_params.timeout)) {
    return std::nullopt;
  }
  while (s < end - kTimeTolerance) {
    const double step = std::min(command_params.step, end - s);
    const std::optional<VelocityCommand> command =
        commands.active(id, s + kTimeTolerance - command_params.latency, command_params.timeout);
    if (!command) break;  // the robot is on its own: keep its velocity
    const Eigen::Vector2d target =
        command->local ? rotate(command->velocity, e.orientation) : command->velocity;
    const Eigen::Vector2d a = onboard_acceleration(e.velocity, target, params.limits, step);
    const double alpha =
        onboard_angular_acceleration(e.angular_velocity, command->angular, params.limits, step);
    // Semi-implicit Euler, as a physics step integrates the onboard controller's force.
    e.velocity += a * step;
    e.position += e.velocity * step;
    e.angular_velocity += alpha * step;
    e.orientation = normalize_angle(e.orientation + e.angular_velocity * step);
    e.acceleration = a;
    s += step;
  }
  if (s < end) {
    e.position += e.velocity * (end - s);
    e.orientation = normalize_angle(e.orientation + e.angular_velocity * (end - s));
  }
  return e;
}

void RobotTracker::observe_team(
    const RobotFilterParams& params,
    const google::protobuf::RepeatedPtrField<SSL_DetectionRobot>& detections, TeamColor team,
    double t, const CommandHistory* commands, const CommandPredictionParams& command_params) {
  for (Candidate& c : candidates_) c = Candidate{};
  for (int k = 0; k < detections.size(); ++k) {
    const SSL_DetectionRobot& d = detections.Get(k);
    if (!d.has_robot_id() || d.robot_id() > kMaxRobotId || !d.has_orientation()) continue;
    const Eigen::Vector2d p = Eigen::Vector2d(d.x(), d.y()) * kMetresPerMillimetre;
    if (!p.allFinite() || !std::isfinite(d.orientation())) continue;
    const Track& track = tracks_[slot(team, d.robot_id())];
    const double distance =
        track.active ? (p - extrapolate(params, track, t).position).norm() : 0.0;
    Candidate& c = candidates_[d.robot_id()];
    if (c.index < 0 || distance < c.distance) c = {k, distance};
  }
  for (std::uint32_t id = 0; id <= kMaxRobotId; ++id) {
    const Candidate& c = candidates_[id];
    if (c.index < 0) continue;
    const SSL_DetectionRobot& d = detections.Get(c.index);
    const Eigen::Vector2d p = Eigen::Vector2d(d.x(), d.y()) * kMetresPerMillimetre;
    Track& track = tracks_[slot(team, id)];
    if (track.active && t < track.filter.time()) continue;  // older than what the filter has
    if (track.active && c.distance > params.gate_distance) {
      if (t > track.last_outlier) {
        ++track.outliers;
        track.last_outlier = t;
      }
      if (track.outliers < params.outliers_to_restart) continue;
      track.active = false;  // really moved: start again there
    }
    if (!track.active) {
      track.active = true;
      track.filter.reset(params, t, p, d.orientation());
      track.acceleration.reset();
    } else {
      std::optional<Eigen::Vector2d> known;
      const double start = track.filter.time();
      if (commands != nullptr && command_params.enabled && t > start) {
        if (const std::optional<VelocityCommand> command = commands->active(
                id, start + kTimeTolerance - command_params.latency, command_params.timeout)) {
          const RobotEstimate& e = track.filter.current();
          const Eigen::Vector2d target =
              command->local ? rotate(command->velocity, e.orientation) : command->velocity;
          known = onboard_acceleration(e.velocity, target, params.limits, t - start);
        }
      }
      track.filter.update(params, t, p, d.orientation(), known);
    }
    track.outliers = 0;
    track.updated = true;
  }
}

void RobotTracker::observe(const RobotFilterParams& params, const SSL_DetectionFrame& frame,
                           double t, const CommandHistory* commands, TeamColor commanded,
                           const CommandPredictionParams& command_params) {
  for (TeamColor team : kTeamColors) {
    observe_team(params, team == TeamColor::kBlue ? frame.robots_blue() : frame.robots_yellow(),
                 team, t, team == commanded ? commands : nullptr, command_params);
  }
}

void RobotTracker::finish_tick(const RobotFilterParams& params, double latest) {
  for (Track& track : tracks_) {
    if (!track.active) continue;
    if (track.updated) {
      const double t = track.filter.time();
      track.acceleration.add(t, track.filter.current().velocity);
      track.updated = false;
    }
    if (latest - track.filter.time() > params.timeout) track.active = false;
  }
}

void RobotTracker::estimate(const RobotFilterParams& params, double t, std::span<RobotSlot> out,
                            const CommandHistory* commands, TeamColor commanded,
                            const CommandPredictionParams& command_params) const {
  for (std::size_t i = 0; i < kSlots && i < out.size(); ++i) {
    const Track& track = tracks_[i];
    out[i].present = track.active;
    if (!track.active) continue;
    const std::uint32_t id = static_cast<std::uint32_t>(i % (kMaxRobotId + 1));
    std::optional<RobotEstimate> predicted;
    if (commands != nullptr && command_params.enabled &&
        i / (kMaxRobotId + 1) == static_cast<std::size_t>(commanded)) {
      predicted = predict_commanded(params, track, t, id, *commands, command_params);
    }
    RobotEstimate e = predicted ? *predicted : extrapolate(params, track, t);
    const std::optional<Eigen::Vector2d> a =
        track.acceleration.estimate(params.acceleration_window);
    e.acceleration =
        a ? clamp_acceleration(e.velocity, *a, params.limits) : Eigen::Vector2d::Zero();
    out[i].estimate = e;
  }
}

}  // namespace susano::ai
