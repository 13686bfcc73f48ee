// Detection frames from the true state: region test per camera, realism draws in a fixed order
// (per camera: ball miss, ball noise; per robot: miss, noise, angle noise, false ball), the
// camera's projection of an airborne ball, millimetres on the wire, a queue for the delay.
#include "sim/vision.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "common/geometry.h"
#include "sim/vision_geometry.h"

namespace susano::sim {

namespace {

constexpr double kMillimetresPerMetre = 1000.0;
/// Every detection is reported with full confidence, as the ER-Force simulator does.
constexpr float kDetectionConfidence = 1.0f;
/// An airborne ball is projected as if at most this fraction of the camera's height above the
/// plane of a ground ball's centre (ER-Force simulator, SimBall SCALING_LIMIT), so the
/// projection stays finite for a ball near or above the camera.
constexpr double kMaxProjectedHeightFraction = 0.9;
/// Times closer than this [s] count as equal, so that a frame due at t + delay arrives at a
/// tick computed as a sum of steps that lands a rounding error before it.
constexpr double kTimeTolerance = 1e-9;
/// Capture period [s] the queue is sized for at first: every 3rd 5 ms physics step (ER-Force's
/// 66.7 Hz). Other rates only make the queue grow once.
constexpr double kExpectedCapturePeriod = 0.015;
/// Queue slots beyond the frames in flight: the geometry packet and rounding.
constexpr std::size_t kSpareQueueSlots = 2;

float mm(double metres) {
  return static_cast<float>(metres * kMillimetresPerMetre);
}

std::size_t initial_queue_capacity(std::size_t cameras, double delay) {
  const auto captures_in_flight =
      static_cast<std::size_t>(std::ceil(delay / kExpectedCapturePeriod)) + 1;
  return cameras * captures_in_flight + kSpareQueueSlots;
}

VisionRealism checked(const VisionRealism& realism) {
  if (auto problem = realism_problem(realism)) throw std::invalid_argument("vision: " + *problem);
  return realism;
}

void check_options(const VisionOptions& options, const std::vector<Camera>& cameras,
                   const FieldGeometry& field) {
  if (!(options.geometry_interval > 0.0)) {
    throw std::invalid_argument(
        "vision: geometry_interval must be positive (infinity: once), got " +
        std::to_string(options.geometry_interval));
  }
  if (!std::isfinite(options.time_epoch)) {
    throw std::invalid_argument("vision: time_epoch must be finite");
  }
  double tallest = 2.0 * field.ball_radius;
  for (TeamColor team : kTeamColors) {
    const RobotSpecs& specs = options.robot_specs[static_cast<int>(team)];
    const std::string name(to_string(team));
    if (!std::isfinite(specs.height) || specs.height <= 0.0) {
      throw std::invalid_argument("vision: robot_specs[" + name +
                                  "].height must be positive and finite");
    }
    if (!std::isfinite(specs.radius) || !std::isfinite(specs.center_to_dribbler) ||
        specs.radius <= 0.0 || specs.center_to_dribbler < 0.0 ||
        specs.center_to_dribbler > specs.radius) {
      throw std::invalid_argument("vision: robot_specs[" + name +
                                  "] needs 0 <= center_to_dribbler <= radius, radius > 0");
    }
    tallest = std::max(tallest, specs.height);
  }
  for (const Camera& camera : cameras) {
    if (camera.position.z() <= tallest) {
      throw std::invalid_argument("vision: camera " + std::to_string(camera.id) +
                                  " must hang above the tallest object (" +
                                  std::to_string(tallest) + " m)");
    }
  }
}

}  // namespace

Vision::Vision(std::vector<Camera> cameras, VisionRealism realism, FieldGeometry field,
               BallModelParams ball_model, std::uint64_t seed, VisionOptions options)
    : cameras_(std::move(cameras)),
      realism_(checked(realism)),
      field_(field),
      options_(options),
      random_(seed),
      queue_(initial_queue_capacity(cameras_.size(), realism_.vision_delay)) {
  if (cameras_.empty()) throw std::invalid_argument("vision: at least one camera is needed");
  for (std::size_t i = 0; i < cameras_.size(); ++i) {
    if (auto problem = camera_problem(cameras_[i]))
      throw std::invalid_argument("vision: " + *problem);
    for (std::size_t j = 0; j < i; ++j) {
      if (cameras_[j].id == cameras_[i].id) {
        throw std::invalid_argument("vision: two cameras have id " +
                                    std::to_string(cameras_[i].id));
      }
    }
  }
  if (!std::isfinite(field_.ball_radius) || field_.ball_radius <= 0.0) {
    throw std::invalid_argument("vision: the field's ball_radius must be positive and finite");
  }
  check_options(options_, cameras_, field_);
  geometry_ = vision_geometry_data(field_, ball_model, cameras_);
  frame_numbers_.assign(cameras_.size(), 0);
}

void Vision::capture(double t, const BallState& ball, std::span<const RobotState> robots) {
  if (!std::isfinite(t)) throw std::invalid_argument("vision: capture time must be finite");
  if (last_capture_ && t < *last_capture_) {
    std::ostringstream message;
    message << "vision: capture at " << t << " s is earlier than the previous one at "
            << *last_capture_ << " s";
    throw std::invalid_argument(message.str());
  }
  // Time since the previous capture scales the false-detection probability (none at the first).
  const double elapsed = last_capture_ ? t - *last_capture_ : 0.0;
  const double arrival = t + realism_.vision_delay;

  if (!last_capture_ || t + kTimeTolerance >= next_geometry_) {
    SSL_WrapperPacket& packet = queue_.push(arrival);
    *packet.mutable_geometry() = geometry_;
    packet.set_source(kVisionSource);
    // Keep the schedule on the grid first capture + n * interval, without drift.
    next_geometry_ = last_capture_ ? next_geometry_ + options_.geometry_interval
                                   : t + options_.geometry_interval;
    while (next_geometry_ <= t + kTimeTolerance) next_geometry_ += options_.geometry_interval;
  }
  last_capture_ = t;

  for (std::size_t i = 0; i < cameras_.size(); ++i) {
    SSL_WrapperPacket& packet = queue_.push(arrival);
    packet.set_source(kVisionSource);
    fill_frame(i, t, elapsed, ball, robots, *packet.mutable_detection());
  }
}

void Vision::deliver(double now, std::vector<SSL_WrapperPacket>& out) {
  while (!queue_.empty() && queue_.front_arrival() <= now + kTimeTolerance) {
    out.push_back(queue_.front());
    queue_.pop();
  }
}

void Vision::deliver(double now, PacketBuffer& out) {
  while (!queue_.empty() && queue_.front_arrival() <= now + kTimeTolerance) {
    out.append().CopyFrom(queue_.front());
    queue_.pop();
  }
}

void Vision::fill_frame(std::size_t camera_index, double t, double elapsed, const BallState& ball,
                        std::span<const RobotState> robots, SSL_DetectionFrame& frame) {
  const Camera& camera = cameras_[camera_index];
  const double t_capture = t + options_.time_epoch;
  frame.set_frame_number(frame_numbers_[camera_index]++);
  frame.set_t_capture(t_capture);
  frame.set_t_sent(t_capture + realism_.processing_time);
  frame.set_t_capture_camera(t_capture);
  frame.set_camera_id(camera.id);

  const double radius = field_.ball_radius;
  if (ball.position.allFinite() && std::isfinite(ball.z) && camera.region.contains(ball.position) &&
      !random_.bernoulli(realism_.missing_ball)) {
    const Eigen::Vector3d centre(ball.position.x(), ball.position.y(),
                                 std::max(ball.z, 0.0) + radius);
    add_ball(camera, centre, realism_.ball_noise, frame);
  }

  const double false_ball_probability = realism_.dribbler_ball_detections * elapsed;
  for (const RobotState& robot : robots) {
    if (!robot.position.allFinite() || !std::isfinite(robot.orientation) ||
        !camera.region.contains(robot.position)) {
      continue;
    }
    if (!random_.bernoulli(realism_.missing_robot)) add_robot(camera, robot, frame);
    if (random_.bernoulli(false_ball_probability)) {
      // At the right corner of the flat front, where the ER-Force simulator puts them.
      const RobotSpecs& specs = options_.robot_specs[static_cast<int>(robot.id.team)];
      const Vec2 corner_local(specs.center_to_dribbler, -specs.dribbler_width() / 2.0);
      const Vec2 corner = robot.position + rotate(corner_local, robot.orientation);
      add_ball(camera, {corner.x(), corner.y(), radius}, realism_.ball_noise, frame);
    }
  }
  if (frame.balls_size() > 1) shuffle_balls(frame);
}

void Vision::add_ball(const Camera& camera, const Eigen::Vector3d& centre, double noise,
                      SSL_DetectionFrame& frame) {
  const double radius = field_.ball_radius;
  // SSL-Vision maps a ball blob to the plane of a ground ball's centre (its ball z-height), so
  // the camera reports where its ray through the ball's centre meets that plane:
  // p' = c + (p - c) h / (h - z), with h the camera's height and z the ball's lift, both
  // measured from that plane. A ground ball is reported where it is.
  const double h = camera.position.z() - radius;
  const double lift = std::clamp(centre.z() - radius, 0.0, kMaxProjectedHeightFraction * h);
  const double scale = h / (h - lift);
  const Vec2 c = camera.position.head<2>();
  Vec2 seen = c + (centre.head<2>() - c) * scale;
  const double noise_x = random_.normal(noise);
  const double noise_y = random_.normal(noise);
  seen += Vec2(noise_x, noise_y);

  SSL_DetectionBall& detection = *frame.add_balls();
  detection.set_confidence(kDetectionConfidence);
  detection.set_x(mm(seen.x()));
  detection.set_y(mm(seen.y()));
  detection.set_z(mm(lift));
  const Vec2 pixel = camera.pixel({seen.x(), seen.y(), radius});
  detection.set_pixel_x(static_cast<float>(pixel.x()));
  detection.set_pixel_y(static_cast<float>(pixel.y()));
  // The image of the ball: a disc of radius f r / depth pixels.
  const double depth = camera.position.z() - (lift + radius);
  const double radius_pixels = camera.focal_length * radius / depth;
  detection.set_area(
      static_cast<std::uint32_t>(std::lround(std::numbers::pi * radius_pixels * radius_pixels)));
}

void Vision::add_robot(const Camera& camera, const RobotState& robot, SSL_DetectionFrame& frame) {
  const RobotSpecs& specs = options_.robot_specs[static_cast<int>(robot.id.team)];
  const double noise_x = random_.normal(realism_.robot_noise);
  const double noise_y = random_.normal(realism_.robot_noise);
  const Vec2 seen = robot.position + Vec2(noise_x, noise_y);
  const double orientation =
      normalize_angle(robot.orientation + random_.normal(realism_.robot_angle_noise));

  SSL_DetectionRobot& detection =
      robot.id.team == TeamColor::kBlue ? *frame.add_robots_blue() : *frame.add_robots_yellow();
  detection.set_confidence(kDetectionConfidence);
  detection.set_robot_id(robot.id.id);
  detection.set_x(mm(seen.x()));
  detection.set_y(mm(seen.y()));
  detection.set_orientation(static_cast<float>(orientation));
  // SSL-Vision maps robot patterns to the plane of the robots' tops.
  const Vec2 pixel = camera.pixel({seen.x(), seen.y(), specs.height});
  detection.set_pixel_x(static_cast<float>(pixel.x()));
  detection.set_pixel_y(static_cast<float>(pixel.y()));
  detection.set_height(mm(specs.height));
}

void Vision::shuffle_balls(SSL_DetectionFrame& frame) {
  // Fisher-Yates, so that a tracker cannot rely on the true ball coming first.
  auto& balls = *frame.mutable_balls();
  for (int i = balls.size() - 1; i > 0; --i) {
    const int j = static_cast<int>(random_.below(static_cast<std::uint64_t>(i) + 1));
    if (j != i) balls.SwapElements(i, j);
  }
}

}  // namespace susano::sim
