// Gated greedy assignment of each frame's ball detections to tracks, new tracks for the rest,
// and the choice of the ball by continuity (TIGERs and ER-Force keep several ball filters too).
#include "ai/tracking/ball_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/geometry.h"

namespace susano::ai {

namespace {
constexpr double kMetresPerMillimetre = 0.001;
}  // namespace

void BallTracker::reset() {
  for (Slot& slot : slots_) slot.active = false;
  main_.reset();
  occlusion_.reset();
}

std::size_t BallTracker::track_count() const {
  return static_cast<std::size_t>(
      std::count_if(slots_.begin(), slots_.end(), [](const Slot& s) { return s.active; }));
}

std::size_t BallTracker::new_track_slot() const {
  std::size_t best = kMaxTracks;
  double oldest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < kMaxTracks; ++i) {
    if (!slots_[i].active) return i;
    if (main_ && *main_ == i) continue;
    if (slots_[i].track.last_update() < oldest) {
      oldest = slots_[i].track.last_update();
      best = i;
    }
  }
  return best;
}

std::optional<KickOrigin> BallTracker::kick_origin(const BallContext& context,
                                                   const Eigen::Vector2d& seen, double t) const {
  if (!main_) return std::nullopt;
  const BallTrack& ball = slots_[*main_].track;
  // The ball was last seen at its track's last detection, reference_ is where it was at the
  // last select (reference_time_): the kick came after the detection.
  const double since = std::max(t - std::min(ball.last_update(), reference_time_), 0.0);
  const double reach = context.ball.kick_origin_distance + context.ball.max_speed * since;
  if ((seen - reference_).norm() > reach) return std::nullopt;
  KickOrigin origin;
  origin.time = std::min(ball.last_update(), t);
  const BallTrackEstimate then = ball.estimate_at(context, origin.time);
  origin.position = occlusion_ ? reference_ : then.position;
  origin.velocity = occlusion_ ? reference_velocity_ : then.velocity;
  return origin;
}

void BallTracker::observe(const BallContext& context, const SSL_DetectionFrame& frame, double t,
                          const TrackingCamera* camera) {
  const int n = std::min(frame.balls_size(), kMaxBallsPerFrame);
  std::array<Eigen::Vector2d, kMaxBallsPerFrame> seen;
  for (int j = 0; j < n; ++j) {
    const SSL_DetectionBall& ball = frame.balls(j);
    seen[j] = Eigen::Vector2d(ball.x(), ball.y()) * kMetresPerMillimetre;
    assigned_[j] = !seen[j].allFinite();  // a broken detection is never used
  }
  // Distances before any update, so that the order of tracks does not matter. The nearest track
  // whose gate admits a detection takes it (a distance in units of each gate would hand the
  // detections to the vaguest track).
  std::array<std::array<double, kMaxBallsPerFrame>, kMaxTracks> cost;
  for (std::size_t i = 0; i < kMaxTracks; ++i) {
    track_taken_[i] = !slots_[i].active;
    if (!slots_[i].active) continue;
    const BallTrack& track = slots_[i].track;
    const Eigen::Vector2d expected = track.expected_detection(context, camera, t);
    const double gate = track.gate(context, t);
    for (int j = 0; j < n; ++j) {
      const double d = (seen[j] - expected).norm();
      cost[i][j] = d <= gate ? d : std::numeric_limits<double>::infinity();
    }
  }
  // Greedy: the best remaining pair first; each track takes one detection per frame.
  while (true) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_track = 0;
    int best_ball = -1;
    for (std::size_t i = 0; i < kMaxTracks; ++i) {
      if (track_taken_[i]) continue;
      for (int j = 0; j < n; ++j) {
        if (!assigned_[j] && cost[i][j] < best) {
          best = cost[i][j];
          best_track = i;
          best_ball = j;
        }
      }
    }
    if (best_ball < 0) break;
    track_taken_[best_track] = true;
    assigned_[best_ball] = true;
    slots_[best_track].track.update(context, t, camera, seen[best_ball]);
  }
  for (int j = 0; j < n; ++j) {
    if (assigned_[j]) continue;
    const std::size_t slot = new_track_slot();
    if (slot >= kMaxTracks) break;
    slots_[slot].active = true;
    slots_[slot].track.start(context, t, camera, seen[j], kick_origin(context, seen[j], t));
  }
}

void BallTracker::select(const BallContext& context, double latest,
                         std::span<const RobotSlot> robots, double robot_radius) {
  latest_ = latest;
  const BallFilterParams& p = context.ball;
  for (std::size_t i = 0; i < kMaxTracks; ++i) {
    if (!slots_[i].active || (main_ && *main_ == i)) continue;
    if (latest - slots_[i].track.last_update() > p.track_timeout) slots_[i].active = false;
  }

  const double stale = main_ ? latest - slots_[*main_].track.last_update() : 0.0;
  if (!main_ || stale > p.switch_after) {
    // A fresh, confirmed track: one that continues the ball first, any other only once the
    // ball is lost.
    std::optional<std::size_t> continuing, other;
    for (std::size_t i = 0; i < kMaxTracks; ++i) {
      if (!slots_[i].active || (main_ && *main_ == i)) continue;
      const BallTrack& track = slots_[i].track;
      if (track.distinct_updates() < p.confirm_detections ||
          latest - track.last_update() > p.switch_after) {
        continue;
      }
      std::optional<std::size_t>& best = track.from_kick() ? continuing : other;
      if (!best || track.distinct_updates() > slots_[*best].track.distinct_updates()) best = i;
    }
    std::optional<std::size_t> pick = continuing;
    if (!pick && (!main_ || stale > p.lost_after)) pick = other;
    if (pick) {
      if (main_) {
        slots_[*pick].track.take_over(context, slots_[*main_].track, latest);
        slots_[*main_].active = false;
      }
      main_ = pick;
      occlusion_.reset();
    }
  }
  if (!main_) return;

  const BallTrack& ball = slots_[*main_].track;
  if (occlusion_ &&
      (ball.last_update() > occlusion_->since || !robots[occlusion_->robot].present)) {
    occlusion_.reset();
  }
  if (!occlusion_ && !ball.flying() && ball.last_update() < latest) {
    // Not seen in the latest frames: is it next to a robot that may hide it?
    const Eigen::Vector2d position = ball.estimate_at(context, latest).position;
    double nearest = robot_radius + context.ball_radius + p.occlusion_distance;
    for (std::size_t r = 0; r < robots.size(); ++r) {
      if (!robots[r].present) continue;
      const RobotEstimate& robot = robots[r].estimate;
      const double d = (position - robot.position).norm();
      if (d <= nearest) {
        nearest = d;
        occlusion_ =
            Occlusion{r, rotate(position - robot.position, -robot.orientation), ball.last_update()};
      }
    }
  }
  const BallReport now = report(context, latest, robots);
  reference_ = now.estimate.position;
  reference_velocity_ = now.estimate.velocity;
  reference_time_ = latest;
}

BallReport BallTracker::report(const BallContext& context, double t,
                               std::span<const RobotSlot> robots) const {
  BallReport out;
  if (!main_) return out;
  const BallFilterParams& p = context.ball;
  const BallTrack& ball = slots_[*main_].track;
  out.known = true;
  out.last_seen = ball.last_update();
  const double unseen = latest_ - ball.last_update();
  if (occlusion_ && unseen > p.occlusion_after && robots[occlusion_->robot].present) {
    const RobotEstimate& robot = robots[occlusion_->robot].estimate;
    out.occluded = true;
    // A robot of ours that reports the ball on its dribbler holds it however long the cameras
    // miss it (a ball at the dribbler is often hidden by the robot's body).
    out.visible = unseen <= p.max_occlusion || robots[occlusion_->robot].ball_contact;
    out.estimate.position = robot.position + rotate(occlusion_->offset, robot.orientation);
    out.estimate.velocity = robot.velocity;
    return out;
  }
  out.visible = unseen <= p.visible_timeout;
  out.estimate = ball.estimate_at(context, std::min(t, ball.last_update() + p.max_extrapolation));
  return out;
}

}  // namespace susano::ai
