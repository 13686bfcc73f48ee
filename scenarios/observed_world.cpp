#include "scenarios/observed_world.h"

#include <algorithm>
#include <cmath>

#include "common/field_geometry_proto.h"
#include "common/geometry.h"
#include "common/robot_specs.h"
#include "common/robots_on_field.h"

namespace susano::scenarios {

namespace {

constexpr double kMetresPerMillimetre = 0.001;
// Weight of the newest finite-difference velocity in the running average.
constexpr double kVelocitySmoothing = 0.5;
// Ticks closer than this [s] give no velocity (the same frame seen twice).
constexpr double kMinVelocityInterval = 1e-4;
// The ball is in play once it moved this far [m] from where it was at the command (rules).
constexpr double kInPlayDistance = 0.05;

bool becomes_running_when_kicked(GameSituation s) {
  switch (s) {
    case GameSituation::kOurKickoff:
    case GameSituation::kTheirKickoff:
    case GameSituation::kOurFreeKick:
    case GameSituation::kTheirFreeKick:
    case GameSituation::kOurPenalty:
    case GameSituation::kTheirPenalty:
      return true;
    default:
      return false;
  }
}

// The latest frame of each camera among this tick's detections, in order of camera id.
void latest_per_camera(const Observation& observation,
                       std::vector<const SSL_DetectionFrame*>& frames) {
  frames.clear();
  for (const SSL_DetectionFrame& frame : observation.detections) {
    const auto same_camera = std::find_if(frames.begin(), frames.end(), [&](const auto* f) {
      return f->camera_id() == frame.camera_id();
    });
    if (same_camera == frames.end()) {
      frames.push_back(&frame);
    } else if (frame.t_capture() >= (*same_camera)->t_capture()) {
      *same_camera = &frame;
    }
  }
  std::sort(frames.begin(), frames.end(),
            [](const auto* a, const auto* b) { return a->camera_id() < b->camera_id(); });
}

}  // namespace

void ObservedWorld::update(const Observation& observation) {
  const double dt = observation.time - time_;
  time_ = observation.time;
  if (observation.geometry && (observation.geometry_is_new || !field_from_packet_)) {
    try {
      const ReceivedGeometry received = from_geometry_data(*observation.geometry);
      field_ = received.field;
      if (received.ball_model) ball_model_ = BallModel(*received.ball_model);
      field_from_packet_ = true;
    } catch (const std::exception&) {
      // A bad geometry packet leaves the last good field in place.
    }
  }
  if (observation.referee) referee_.update(*observation.referee);
  // Reports arrive in order: the last one of each robot is its latest.
  for (const RobotFeedback& f : observation.feedback) {
    if (f.id < contact_.size()) contact_[f.id] = f.dribbler_ball_contact;
  }

  latest_per_camera(observation, frames_);
  const auto& frames = frames_;
  if (frames.empty()) {  // nothing new this tick: keep the last picture
    update_situation(observation);
    return;
  }

  // Ball: the detection closest to where we last saw it, averaged over cameras.
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (const SSL_DetectionFrame* frame : frames) {
    const SSL_DetectionBall* best = nullptr;
    double best_distance = 0.0;
    for (const SSL_DetectionBall& b : frame->balls()) {
      const Eigen::Vector2d p(b.x() * kMetresPerMillimetre, b.y() * kMetresPerMillimetre);
      const double d = ball_ ? (p - ball_->position).norm() : 0.0;
      if (best == nullptr || d < best_distance) {
        best = &b;
        best_distance = d;
      }
    }
    if (best != nullptr) {
      sum += Eigen::Vector2d(best->x(), best->y()) * kMetresPerMillimetre;
      ++count;
    }
  }
  if (count > 0) {
    const Eigen::Vector2d position = sum / count;
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
    if (ball_ && dt > kMinVelocityInterval) {
      velocity = kVelocitySmoothing * (position - ball_->position) / dt +
                 (1.0 - kVelocitySmoothing) * ball_->velocity;
    }
    ball_ = SeenBall{position, velocity};
  }

  const bool own_blue = own_color_ == TeamColor::kBlue;
  merge_robots(frames, own_blue, own_, dt);
  merge_robots(frames, !own_blue, opponents_, dt);
  keep_allowed_robots(observation);
  if (count == 0) {
    // No camera sees the ball: one held by an own robot is hidden by it, on its front.
    const double arm = RobotSpecs{}.center_to_dribbler + field_.ball_radius;
    for (const SeenRobot& r : own_) {
      if (!dribbler_contact(r.id.id)) continue;
      ball_ = SeenBall{r.position + arm * unit_vector(r.orientation), r.velocity};
      break;
    }
  }
  update_situation(observation);
}

void ObservedWorld::keep_allowed_robots(const Observation& observation) {
  // Vision keeps showing a carded robot for a moment as it is carried off, and a command for it
  // would be rejected: the team gives it up at once.
  if (!observation.referee) return;
  susano::keep_allowed_robots(own_, *observation.referee, own_color_,
                              [](const SeenRobot& r) { return r.id.id; });
}

void ObservedWorld::update_situation(const Observation& observation) {
  situation_ = referee_.situation();
  if (!observation.referee) return;
  if (!command_time_ || observation.referee->command_counter() != command_counter_) {
    command_counter_ = observation.referee->command_counter();
    command_time_ = observation.time;
    ball_at_command_.reset();
  }
  if (!ball_at_command_ && ball_) ball_at_command_ = ball_->position;
  const bool moved =
      ball_ && ball_at_command_ && (ball_->position - *ball_at_command_).norm() > kInPlayDistance;
  // A kick not taken in time puts the ball in play too (rules 5.4: 5 s in A, 10 s in B).
  const bool late = observation.time - *command_time_ > kick_timeout();
  if (becomes_running_when_kicked(situation_) && (moved || late)) {
    situation_ = GameSituation::kRunning;
  }
}

void ObservedWorld::merge_robots(const std::vector<const SSL_DetectionFrame*>& frames, bool blue,
                                 std::vector<SeenRobot>& robots, double dt) {
  // Sums per pattern id, reused: no allocation per tick.
  for (RobotSum& sum : sums_) sum = RobotSum{};
  for (const SSL_DetectionFrame* frame : frames) {
    for (const SSL_DetectionRobot& r : blue ? frame->robots_blue() : frame->robots_yellow()) {
      if (!r.has_robot_id() || r.robot_id() > kMaxRobotId) continue;
      RobotSum& s = sums_[r.robot_id()];
      s.position += Eigen::Vector2d(r.x(), r.y()) * kMetresPerMillimetre;
      s.heading += Eigen::Vector2d(std::cos(r.orientation()), std::sin(r.orientation()));
      ++s.count;
    }
  }
  std::vector<SeenRobot>& merged = merged_;
  merged.clear();
  const TeamColor team = blue ? TeamColor::kBlue : TeamColor::kYellow;
  for (std::uint32_t id = 0; id <= kMaxRobotId; ++id) {
    const RobotSum& s = sums_[id];
    if (s.count == 0) continue;
    SeenRobot robot;
    robot.id = {team, id};
    robot.position = s.position / s.count;
    robot.orientation = std::atan2(s.heading.y(), s.heading.x());
    robot.last_seen = time_;
    const auto previous = std::find_if(robots.begin(), robots.end(),
                                       [&](const SeenRobot& r) { return r.id.id == id; });
    if (previous != robots.end() && dt > kMinVelocityInterval) {
      robot.velocity = kVelocitySmoothing * (robot.position - previous->position) / dt +
                       (1.0 - kVelocitySmoothing) * previous->velocity;
    }
    merged.push_back(robot);
  }
  // Robots missed this tick but seen a moment ago stay, moved on at their velocity.
  const std::size_t seen = merged.size();
  for (const SeenRobot& r : robots) {
    if (time_ - r.last_seen >= kKeepUnseen) continue;
    const bool reported =
        std::any_of(merged.begin(), merged.begin() + static_cast<std::ptrdiff_t>(seen),
                    [&](const SeenRobot& m) { return m.id.id == r.id.id; });
    if (reported) continue;
    SeenRobot kept = r;
    kept.position += r.velocity * std::max(dt, 0.0);
    merged.push_back(kept);
  }
  if (merged.size() > seen) {
    std::sort(merged.begin(), merged.end(),
              [](const SeenRobot& a, const SeenRobot& b) { return a.id.id < b.id.id; });
  }
  robots.swap(merged);
}

}  // namespace susano::scenarios
