// Where each camera hangs, read from the calibrations of the geometry packet, and how it sees an
// airborne ball: SSL-Vision maps every ball blob to the plane of a ground ball's centre, so a
// flying ball is reported where the camera's ray through it meets that plane.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "messages_robocup_ssl_geometry.pb.h"

namespace susano::ai {

/// One camera as the tracker needs it (field frame).
struct TrackingCamera {
  std::uint32_t id = 0;
  /// [m] centre of projection: x, y and height above the carpet.
  Eigen::Vector3d position = Eigen::Vector3d::Zero();

  /// [m] height of the centre of projection above the plane in which balls are reported (the
  /// plane of a ground ball's centre, `ball_radius` [m] above the carpet).
  double height_above_ball_plane(double ball_radius) const { return position.z() - ball_radius; }
  /// [m] where this camera reports a ball whose lowest point is `lift` [m] above the carpet
  /// at `ground` [m] (x, y): c + (p - c) h / (h - lift). A ball at or above the camera (not
  /// physical) is reported as if at 90% of its height, as the simulators do.
  Eigen::Vector2d project(const Eigen::Vector2d& ground, double lift, double ball_radius) const;
};

/// The camera position [m] that a calibration describes, or nullopt when it is unusable (not
/// finite, not above the carpet, a zero rotation). Uses derived_camera_world_t* when the packet
/// has them, else -R^T t from the rotation quaternion (q0..q3 = x, y, z, w) and translation.
std::optional<Eigen::Vector3d> camera_position(const SSL_GeometryCameraCalibration& calibration);

/// The cameras of a geometry packet, known by id. Allocation-free after construction when a
/// packet with the same number of cameras comes again.
class CameraSet {
 public:
  /// Replaces the cameras with the usable calibrations of `geometry` (unusable ones are
  /// skipped and counted).
  void update(const SSL_GeometryData& geometry);
  /// The camera with this id, or null when no calibration has been received for it.
  const TrackingCamera* find(std::uint32_t id) const;
  std::span<const TrackingCamera> cameras() const { return cameras_; }
  /// Calibrations skipped in the last update.
  int rejected() const { return rejected_; }

 private:
  std::vector<TrackingCamera> cameras_;
  int rejected_ = 0;
};

}  // namespace susano::ai
