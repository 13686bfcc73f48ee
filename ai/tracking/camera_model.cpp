// Camera positions from SSL-Vision calibrations (millimetres, field-to-camera rotation and
// translation) and the projection of an airborne ball.
#include "ai/tracking/camera_model.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace susano::ai {

namespace {

constexpr double kMetresPerMillimetre = 0.001;
/// A ball is projected as if at most this fraction of the camera's height above the ball plane
/// (the ER-Force simulator's SCALING_LIMIT, which Susano's vision follows as well).
constexpr double kMaxProjectedHeightFraction = 0.9;
/// A rotation quaternion shorter than this is no rotation at all.
constexpr double kMinQuaternionNorm = 1e-6;

}  // namespace

Eigen::Vector2d TrackingCamera::project(const Eigen::Vector2d& ground, double lift,
                                        double ball_radius) const {
  const double h = height_above_ball_plane(ball_radius);
  const double z = std::clamp(lift, 0.0, kMaxProjectedHeightFraction * h);
  const Eigen::Vector2d c = position.head<2>();
  return c + (ground - c) * (h / (h - z));
}

std::optional<Eigen::Vector3d> camera_position(const SSL_GeometryCameraCalibration& calibration) {
  Eigen::Vector3d position;
  if (calibration.has_derived_camera_world_tx() && calibration.has_derived_camera_world_ty() &&
      calibration.has_derived_camera_world_tz()) {
    position = {calibration.derived_camera_world_tx(), calibration.derived_camera_world_ty(),
                calibration.derived_camera_world_tz()};
  } else {
    // p_camera = R p_field + t, so the centre of projection is -R^T t.
    Eigen::Quaterniond q(calibration.q3(), calibration.q0(), calibration.q1(), calibration.q2());
    if (!std::isfinite(q.norm()) || q.norm() < kMinQuaternionNorm) return std::nullopt;
    q.normalize();
    const Eigen::Vector3d t(calibration.tx(), calibration.ty(), calibration.tz());
    position = -(q.toRotationMatrix().transpose() * t);
  }
  position *= kMetresPerMillimetre;
  if (!position.allFinite() || position.z() <= 0.0) return std::nullopt;
  return position;
}

void CameraSet::update(const SSL_GeometryData& geometry) {
  cameras_.clear();
  rejected_ = 0;
  for (const SSL_GeometryCameraCalibration& calibration : geometry.calib()) {
    const std::optional<Eigen::Vector3d> position = camera_position(calibration);
    if (!position) {
      ++rejected_;
      continue;
    }
    cameras_.push_back({calibration.camera_id(), *position});
  }
}

const TrackingCamera* CameraSet::find(std::uint32_t id) const {
  for (const TrackingCamera& camera : cameras_) {
    if (camera.id == id) return &camera;
  }
  return nullptr;
}

}  // namespace susano::ai
