// The tick: geometry and referee first, then every frame in capture order (robots before the
// ball, since a ball hidden by a robot needs the robot), then the world predicted to now.
#include "ai/tracking/tracker.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/field_geometry_proto.h"

namespace susano::ai {

namespace {
/// Robot tracks reserved per team in the world state: every pattern id.
constexpr std::size_t kRobotsPerTeam = kMaxRobotId + 1;
/// Detection frames per tick the frame list is sized for at first (four cameras, a few
/// frames each); more only make it grow once.
constexpr std::size_t kExpectedFramesPerTick = 16;
}  // namespace

Tracker::Tracker(TrackerParams params)
    : params_(params), ball_model_(world_.ball_model), referee_(TeamColor::kBlue) {
  world_.field = FieldGeometry::division_b();
  world_.ours.reserve(kRobotsPerTeam);
  world_.theirs.reserve(kRobotsPerTeam);
  frames_.reserve(kExpectedFramesPerTick);
}

void Tracker::reset() {
  const TrackerParams params = params_;
  *this = Tracker(params);
}

BallContext Tracker::ball_context() const {
  return BallContext{params_.ball, params_.chip, ball_model_, world_.field.ball_radius};
}

void Tracker::read_geometry(const Observation& observation) {
  if (!observation.geometry || (world_.geometry_received && !observation.geometry_is_new)) return;
  const SSL_GeometryData& packet = *observation.geometry;
  incoming_bytes_.resize(packet.ByteSizeLong());
  packet.SerializeWithCachedSizesToArray(incoming_bytes_.data());
  if (world_.geometry_received && incoming_bytes_ == geometry_bytes_) return;
  geometry_bytes_.swap(incoming_bytes_);
  try {
    const ReceivedGeometry received = from_geometry_data(*observation.geometry);
    world_.field = received.field;
    const BallModelParams model = received.ball_model.value_or(ball_presets::erforce_field());
    if (!(model == ball_model_.params())) ball_model_ = BallModel(model);
    world_.ball_model = ball_model_.params();
    cameras_.update(*observation.geometry);
    world_.geometry_received = true;
  } catch (const std::exception& error) {
    // A bad packet leaves the last good geometry in place.
    ++stats_.geometry_errors;
    stats_.last_geometry_error = error.what();
  }
}

void Tracker::read_referee(const Observation& observation) {
  if (observation.own_color != world_.own_color) {
    // The situation tracker follows one team: start again for the other colour.
    referee_ = RefereeSituationTracker(observation.own_color);
    world_.own_color = observation.own_color;
  }
  if (!observation.referee) return;
  const Referee& referee = *observation.referee;
  referee_.update(referee);
  world_.situation = referee_.situation();
  const bool blue = observation.own_color == TeamColor::kBlue;
  world_.our_keeper = (blue ? referee.blue() : referee.yellow()).goalkeeper();
  world_.their_keeper = (blue ? referee.yellow() : referee.blue()).goalkeeper();
  world_.our_free_kick_next = referee.has_next_command() &&
                              referee.next_command() == (blue ? Referee_Command_DIRECT_FREE_BLUE
                                                              : Referee_Command_DIRECT_FREE_YELLOW);
  if (const std::optional<Eigen::Vector2d> target = referee_.designated_position()) {
    world_.designated_position = frame_.to_team(*target);
  } else {
    world_.designated_position.reset();
  }
}

void Tracker::process_frames(const Observation& observation) {
  frames_.clear();
  for (const SSL_DetectionFrame& frame : observation.detections) {
    if (!std::isfinite(frame.t_capture())) {
      ++stats_.bad_frames;
      continue;
    }
    clock_.observe(params_.clock, frame, observation.time);
    frames_.push_back(&frame);
  }
  // Capture order, then camera order; frames are in arrival order otherwise (the sort keeps
  // equal frames in place). Insertion sort: a handful of frames, and std::stable_sort would
  // allocate.
  auto before = [](const SSL_DetectionFrame* a, const SSL_DetectionFrame* b) {
    if (a->t_capture() != b->t_capture()) return a->t_capture() < b->t_capture();
    return a->camera_id() < b->camera_id();
  };
  for (std::size_t i = 1; i < frames_.size(); ++i) {
    for (std::size_t j = i; j > 0 && before(frames_[j], frames_[j - 1]); --j) {
      std::swap(frames_[j], frames_[j - 1]);
    }
  }
  const BallContext context = ball_context();
  for (const SSL_DetectionFrame* frame : frames_) {
    const double t = clock_.capture_time(*frame);
    if (latest_capture_ && t < *latest_capture_) {
      ++stats_.late_frames;
      continue;
    }
    latest_capture_ = t;
    ++stats_.frames;
    robots_.observe(params_.robot, *frame, t, &commands_, world_.own_color, params_.commands);
    balls_.observe(context, *frame, t, cameras_.find(frame->camera_id()));
  }
  if (!latest_capture_) return;
  robots_.finish_tick(params_.robot, *latest_capture_);
  robots_.estimate(params_.robot, *latest_capture_, at_capture_, &commands_, world_.own_color,
                   params_.commands);
  mark_ball_contact(at_capture_);
  balls_.select(context, *latest_capture_, at_capture_, world_.field.max_robot_radius);
}

void Tracker::write_objects(double t, std::span<RobotSlot> robots, WorldState& out) const {
  out.time = t;
  robots_.estimate(params_.robot, t, robots, &commands_, out.own_color, params_.commands);
  mark_ball_contact(robots);
  out.ours.clear();
  out.theirs.clear();
  for (TeamColor team : kTeamColors) {
    const bool ours = team == out.own_color;
    std::vector<TrackedRobot>& list = ours ? out.ours : out.theirs;
    for (std::uint32_t id = 0; id <= kMaxRobotId; ++id) {
      const std::size_t slot = RobotTracker::slot(team, id);
      const RobotSlot& r = robots[slot];
      if (!r.present) continue;
      TrackedRobot robot;
      robot.id = id;
      robot.ours = ours;
      robot.position = frame_.to_team(r.estimate.position);
      robot.velocity = frame_.to_team(r.estimate.velocity);
      robot.acceleration = frame_.to_team(r.estimate.acceleration);
      robot.orientation = frame_.to_team(r.estimate.orientation);
      robot.angular_velocity = r.estimate.angular_velocity;
      robot.last_seen = robots_.last_seen(slot);
      list.push_back(robot);
    }
  }

  const BallReport report = balls_.report(ball_context(), t, robots);
  TrackedBall& ball = out.ball;
  ball = TrackedBall{};
  if (!report.known) return;
  const BallTrackEstimate& e = report.estimate;
  ball.position = frame_.to_team(e.position);
  ball.velocity = frame_.to_team(e.velocity);
  ball.z = e.z;
  ball.vz = e.vz;
  ball.flying = e.flying;
  ball.landing_point = frame_.to_team(e.landing_point);
  ball.landing_time = e.landing_time;
  ball.occluded = report.occluded;
  ball.visible = report.visible;
  ball.last_seen = report.last_seen;
}

void Tracker::predict(double t, WorldState& out) const {
  out = world_;
  std::array<RobotSlot, RobotTracker::kSlots> robots{};
  write_objects(t, robots, out);
}

void Tracker::mark_ball_contact(std::span<RobotSlot> robots) const {
  for (std::uint32_t id = 0; id <= kMaxRobotId; ++id) {
    robots[RobotTracker::slot(world_.own_color, id)].ball_contact = ball_contact_[id];
  }
}

const WorldState& Tracker::update(const Observation& observation) {
  frame_ = TeamFrame(observation.own_goal_on_positive_x);
  if (observation.own_color != world_.own_color) ball_contact_.fill(false);
  for (const RobotFeedback& report : observation.feedback) {
    if (report.id <= kMaxRobotId) ball_contact_[report.id] = report.dribbler_ball_contact;
  }
  read_geometry(observation);
  read_referee(observation);
  process_frames(observation);
  write_objects(observation.time, at_now_, world_);
  return world_;
}

}  // namespace susano::ai
