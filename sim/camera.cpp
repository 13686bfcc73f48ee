// Default camera layouts and the pinhole model: field point -> camera frame (a half turn about
// the field x axis, then the camera's translation) -> pixel, as SSL-Vision's field2image does.
#include "sim/camera.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace susano::sim {

namespace {

constexpr double kMillimetresPerMetre = 1000.0;
/// Points at or above the camera are projected as if this far below it [m].
constexpr double kMinDepth = 0.01;

/// Field frame to camera frame: a half turn about the field x axis, so the camera's z (optical
/// axis) points down, its x along field x and its y along field -y. As a quaternion (x, y, z, w).
constexpr double kQx = 1.0;
constexpr double kQy = 0.0;
constexpr double kQz = 0.0;
constexpr double kQw = 0.0;

/// The camera frame coordinates [m] of a field point: R (p - c) with R = diag(1, -1, -1).
Eigen::Vector3d to_camera_frame(const Camera& camera, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = p - camera.position;
  return {d.x(), -d.y(), -d.z()};
}

Camera make_camera(std::uint32_t id, const Rect& share, double overlap, const Rect& carpet,
                   const CameraLayout& layout) {
  Camera camera;
  camera.id = id;
  camera.position = {(share.min.x() + share.max.x()) / 2.0, (share.min.y() + share.max.y()) / 2.0,
                     layout.height};
  // Grow the share by half the overlap at every inner border (not beyond the carpet's edge).
  const double half = overlap / 2.0;
  Rect& region = camera.region;
  region.min.x() = share.min.x() > carpet.min.x() ? share.min.x() - half : share.min.x();
  region.max.x() = share.max.x() < carpet.max.x() ? share.max.x() + half : share.max.x();
  region.min.y() = share.min.y() > carpet.min.y() ? share.min.y() - half : share.min.y();
  region.max.y() = share.max.y() < carpet.max.y() ? share.max.y() + half : share.max.y();
  camera.image_width = layout.image_width;
  camera.image_height = layout.image_height;
  camera.principal_point = {layout.image_width / 2.0, layout.image_height / 2.0};
  // The region seen at fit_height must fit the image: f * extent / depth <= image size, on both
  // axes and on both sides of the camera.
  const double depth = layout.height - layout.fit_height;
  const double reach_x =
      std::max(camera.position.x() - region.min.x(), region.max.x() - camera.position.x());
  const double reach_y =
      std::max(camera.position.y() - region.min.y(), region.max.y() - camera.position.y());
  camera.focal_length = std::min(camera.principal_point.x() * depth / reach_x,
                                 camera.principal_point.y() * depth / reach_y);
  return camera;
}

}  // namespace

Vec2 Camera::pixel(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d c = to_camera_frame(*this, p);
  const double depth = std::max(c.z(), kMinDepth);
  return {focal_length * c.x() / depth + principal_point.x(),
          focal_length * c.y() / depth + principal_point.y()};
}

SSL_GeometryCameraCalibration Camera::calibration() const {
  SSL_GeometryCameraCalibration calib;
  calib.set_camera_id(id);
  calib.set_focal_length(static_cast<float>(focal_length));
  calib.set_principal_point_x(static_cast<float>(principal_point.x()));
  calib.set_principal_point_y(static_cast<float>(principal_point.y()));
  calib.set_distortion(0.0f);
  calib.set_q0(static_cast<float>(kQx));
  calib.set_q1(static_cast<float>(kQy));
  calib.set_q2(static_cast<float>(kQz));
  calib.set_q3(static_cast<float>(kQw));
  // p_camera = R p_field + t, so t = -R c with R = diag(1, -1, -1) [mm].
  const Eigen::Vector3d c_mm = position * kMillimetresPerMetre;
  calib.set_tx(static_cast<float>(-c_mm.x()));
  calib.set_ty(static_cast<float>(c_mm.y()));
  calib.set_tz(static_cast<float>(c_mm.z()));
  // The camera's position in the field frame, -R^T t [mm].
  calib.set_derived_camera_world_tx(static_cast<float>(c_mm.x()));
  calib.set_derived_camera_world_ty(static_cast<float>(c_mm.y()));
  calib.set_derived_camera_world_tz(static_cast<float>(c_mm.z()));
  calib.set_pixel_image_width(image_width);
  calib.set_pixel_image_height(image_height);
  return calib;
}

std::vector<Camera> default_cameras(const FieldGeometry& field, Division division,
                                    const CameraLayout& layout) {
  if (!std::isfinite(layout.overlap) || layout.overlap < 0.0) {
    throw std::invalid_argument("camera layout: overlap must be finite and >= 0 m, got " +
                                std::to_string(layout.overlap));
  }
  if (!std::isfinite(layout.height) || !std::isfinite(layout.fit_height) ||
      layout.fit_height < 0.0 || layout.height <= layout.fit_height) {
    throw std::invalid_argument("camera layout: height (" + std::to_string(layout.height) +
                                " m) must be finite and above fit_height (" +
                                std::to_string(layout.fit_height) + " m)");
  }
  if (layout.image_width == 0 || layout.image_height == 0) {
    throw std::invalid_argument("camera layout: image width and height must be positive");
  }
  const Rect carpet = field.playing_area();
  const double hx = carpet.max.x();
  const double hy = carpet.max.y();
  // A share of the carpet from (x0, y0) to (x1, y1).
  const auto share = [](double x0, double y0, double x1, double y1) {
    return Rect{Vec2(x0, y0), Vec2(x1, y1)};
  };
  std::vector<Camera> cameras;
  if (division == Division::kA) {
    // Quadrants; ids: +1 for positive x, +2 for positive y (as the ER-Force simulator numbers
    // them).
    const Rect shares[] = {share(-hx, -hy, 0.0, 0.0), share(0.0, -hy, hx, 0.0),
                           share(-hx, 0.0, 0.0, hy), share(0.0, 0.0, hx, hy)};
    for (std::uint32_t id = 0; id < 4; ++id) {
      cameras.push_back(make_camera(id, shares[id], layout.overlap, carpet, layout));
    }
  } else {
    const Rect shares[] = {share(-hx, -hy, 0.0, hy), share(0.0, -hy, hx, hy)};
    for (std::uint32_t id = 0; id < 2; ++id) {
      cameras.push_back(make_camera(id, shares[id], layout.overlap, carpet, layout));
    }
  }
  return cameras;
}

std::optional<std::string> camera_problem(const Camera& camera) {
  std::ostringstream message;
  message << "camera " << camera.id << ": ";
  if (!camera.position.allFinite() || camera.position.z() <= 0.0) {
    message << "position must be finite with a positive height";
    return message.str();
  }
  const Rect& r = camera.region;
  if (!is_finite(r.min) || !is_finite(r.max) || r.min.x() >= r.max.x() || r.min.y() >= r.max.y()) {
    message << "region must be finite and non-empty (min.x < max.x, min.y < max.y)";
    return message.str();
  }
  if (!std::isfinite(camera.focal_length) || camera.focal_length <= 0.0) {
    message << "focal_length must be positive and finite, got " << camera.focal_length;
    return message.str();
  }
  if (!camera.principal_point.allFinite()) {
    message << "principal_point must be finite";
    return message.str();
  }
  if (camera.image_width == 0 || camera.image_height == 0) {
    message << "image width and height must be positive";
    return message.str();
  }
  return std::nullopt;
}

}  // namespace susano::sim
