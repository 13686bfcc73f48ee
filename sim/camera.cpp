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

Camera make_camera(std::uint32_t id, const FieldRect& share, double overlap,
                   const FieldRect& carpet, const CameraLayout& layout) {
  Camera camera;
  camera.id = id;
  camera.position = {(share.x_min + share.x_max) / 2.0, (share.y_min + share.y_max) / 2.0,
                     layout.height};
  // Grow the share by half the overlap at every inner border (not beyond the carpet's edge).
  const double half = overlap / 2.0;
  camera.region.x_min = share.x_min > carpet.x_min ? share.x_min - half : share.x_min;
  camera.region.x_max = share.x_max < carpet.x_max ? share.x_max + half : share.x_max;
  camera.region.y_min = share.y_min > carpet.y_min ? share.y_min - half : share.y_min;
  camera.region.y_max = share.y_max < carpet.y_max ? share.y_max + half : share.y_max;
  camera.image_width = layout.image_width;
  camera.image_height = layout.image_height;
  camera.principal_point = {layout.image_width / 2.0, layout.image_height / 2.0};
  // The region seen at fit_height must fit the image: f * extent / depth <= image size, on both
  // axes and on both sides of the camera.
  const double depth = layout.height - layout.fit_height;
  const double reach_x = std::max(camera.position.x() - camera.region.x_min,
                                  camera.region.x_max - camera.position.x());
  const double reach_y = std::max(camera.position.y() - camera.region.y_min,
                                  camera.region.y_max - camera.position.y());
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
  const double hx = field.carpet_half_length();
  const double hy = field.carpet_half_width();
  const FieldRect carpet{-hx, hx, -hy, hy};
  std::vector<Camera> cameras;
  if (division == Division::kA) {
    // Quadrants; ids: +1 for positive x, +2 for positive y (as the ER-Force simulator numbers
    // them).
    const FieldRect shares[] = {
        {-hx, 0.0, -hy, 0.0}, {0.0, hx, -hy, 0.0}, {-hx, 0.0, 0.0, hy}, {0.0, hx, 0.0, hy}};
    for (std::uint32_t id = 0; id < 4; ++id) {
      cameras.push_back(make_camera(id, shares[id], layout.overlap, carpet, layout));
    }
  } else {
    const FieldRect shares[] = {{-hx, 0.0, -hy, hy}, {0.0, hx, -hy, hy}};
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
  const FieldRect& r = camera.region;
  if (!std::isfinite(r.x_min) || !std::isfinite(r.x_max) || !std::isfinite(r.y_min) ||
      !std::isfinite(r.y_max) || r.x_min >= r.x_max || r.y_min >= r.y_max) {
    message << "region must be finite and non-empty (x_min < x_max, y_min < y_max)";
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
