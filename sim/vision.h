// Simulated SSL-Vision: every vision tick, one SSL_DetectionFrame per camera from the true
// state (with the realism's noise, missed, hidden and false detections, calibration errors, and
// the camera's view of an airborne ball), delivered after the vision delay; periodically the
// geometry packet.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "common/ball_model.h"
#include "common/field_geometry.h"
#include "common/robot_specs.h"
#include "messages_robocup_ssl_wrapper.pb.h"
#include "sim/body_state.h"
#include "sim/camera.h"
#include "sim/packet_buffer.h"
#include "sim/packet_delay_queue.h"
#include "sim/random.h"
#include "sim/vision_realism.h"

namespace susano::sim {

/// Everything about the vision that is neither a camera nor realism.
struct VisionOptions {
  /// Per team, indexed by static_cast<int>(TeamColor): `height` [m] is reported in each robot
  /// detection; `center_to_dribbler` and the dribbler width [m] place false ball detections.
  std::array<RobotSpecs, 2> robot_specs{};
  /// [s] of simulated time between geometry packets; the first goes with the first capture.
  /// Infinity sends it once.
  double geometry_interval = 1.0;
  /// [s] added to the simulated time in t_capture, t_sent and t_capture_camera (for example a
  /// UNIX time, for tools that expect one). Arrival times stay in simulated time.
  double time_epoch = 0.0;
};

/// The wrapper's `source`: SSL_SOURCE_OTHER. The packets are neither from SSL-Vision nor from a
/// vision processor, and SSL_SOURCE_GRSIM / SSL_SOURCE_ERFORCE_SIM would tell receivers that they
/// may rely on those simulators' quirks; SSL_SOURCE_UNKNOWN means "not said". OTHER says the
/// sender knows what it is and that it is none of the listed ones (no new value may be added).
inline constexpr SSL_Source kVisionSource = SSL_SOURCE_OTHER;

class Vision {
 public:
  /// Throws std::invalid_argument when there are no cameras, two share an id, a camera is
  /// invalid (camera_problem), the realism is invalid (realism_problem), the field or ball model
  /// is invalid, or an option is out of range (non-positive geometry interval, non-finite epoch,
  /// robot specs with a non-positive height or a dribbler outside the robot).
  Vision(std::vector<Camera> cameras, VisionRealism realism, FieldGeometry field,
         BallModelParams ball_model, std::uint64_t seed, VisionOptions options = {});

  /// Sees the world at simulated time `t` [s]: queues one detection frame per camera (in camera
  /// order; every camera sends a frame, empty or not), preceded by the geometry packet when one
  /// is due. An object is reported by every camera whose region contains its true (x, y); each
  /// camera draws its own noise and misses. `robots` as Simulator::robots(). Throws
  /// std::invalid_argument when `t` is not finite or earlier than the previous capture. Objects
  /// with a non-finite position are not reported.
  void capture(double t, const BallState& ball, std::span<const RobotState> robots);

  /// Appends to `out` every queued packet whose arrival time (capture time + vision_delay) is at
  /// or before `now` [s] (simulated), in capture order and, within a capture, geometry first
  /// and then camera order.
  void deliver(double now, std::vector<SSL_WrapperPacket>& out);
  /// The same into a reusable buffer: no allocation once the buffer has seen a tick like this.
  void deliver(double now, PacketBuffer& out);

  /// The geometry packet's content (field, calibrations, ball models), as sent.
  const SSL_GeometryData& geometry() const { return geometry_; }
  std::span<const Camera> cameras() const { return cameras_; }
  const VisionRealism& realism() const { return realism_; }
  const VisionOptions& options() const { return options_; }
  /// Packets captured but not yet delivered.
  std::size_t pending() const { return queue_.size(); }
  /// Packets the queue holds before it must grow; constant in steady state (for tests).
  std::size_t queue_capacity() const { return queue_.capacity(); }

 private:
  void fill_frame(std::size_t camera_index, double t, double elapsed, const BallState& ball,
                  std::span<const RobotState> robots, SSL_DetectionFrame& frame);
  /// `offset` [m] is the camera's object position offset, `visible` [0-1] the part of the ball
  /// it sees.
  void add_ball(const Camera& camera, const Eigen::Vector3d& centre, const Vec2& offset,
                double visible, double noise, SSL_DetectionFrame& frame);
  void add_robot(const Camera& camera, const RobotState& robot, const Vec2& offset,
                 SSL_DetectionFrame& frame);
  void shuffle_balls(SSL_DetectionFrame& frame);

  std::vector<Camera> cameras_;
  VisionRealism realism_;
  FieldGeometry field_;
  VisionOptions options_;
  SSL_GeometryData geometry_;
  Random random_;       // noise, misses and false balls, in the order of fill_frame
  Random area_random_;  // ball area noise
  PacketDelayQueue queue_;
  std::vector<Vec2> object_offsets_;          // [m] per camera (index as cameras_)
  std::vector<std::uint32_t> frame_numbers_;  // next frame number per camera (index as cameras_)
  std::optional<double> last_capture_;        // [s]
  double next_geometry_ = 0.0;                // [s] simulated time the next geometry packet is due
};

}  // namespace susano::sim
