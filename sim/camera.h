// Cameras as data: where each camera hangs, which part of the field it reports, and its pinhole
// model for pixel coordinates and SSL_GeometryCameraCalibration. Default layouts for both
// divisions.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/field_geometry.h"
#include "common/geometry.h"
#include "common/ids.h"
#include "messages_robocup_ssl_geometry.pb.h"

namespace susano::sim {

/// An axis-aligned rectangle in the field frame [m].
struct FieldRect {
  double x_min = 0.0;  // [m]
  double x_max = 0.0;  // [m]
  double y_min = 0.0;  // [m]
  double y_max = 0.0;  // [m]

  /// True when `p` [m] lies inside or on the edge.
  bool contains(const Vec2& p) const {
    return p.x() >= x_min && p.x() <= x_max && p.y() >= y_min && p.y() <= y_max;
  }
};

/// One ceiling camera looking straight down, with an ideal pinhole lens (no distortion).
/// Image axes: pixel x grows with field x, pixel y grows towards negative field y (the image's
/// top row sees the field's +y side), as a camera mounted with its top towards +y would.
struct Camera {
  std::uint32_t id = 0;  // camera_id in detection frames and calibration
  /// [m] the centre of projection: x, y in the field frame and height above the carpet.
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// [m] objects whose (x, y) lie in this rectangle are reported by this camera.
  FieldRect region;
  double focal_length = 0.0;            // [pixel]
  Vec2 principal_point = Vec2::Zero();  // [pixel] image of the optical axis
  std::uint32_t image_width = 0;        // [pixel]
  std::uint32_t image_height = 0;       // [pixel]

  /// Pixel coordinates [pixel] of a point `p` (x, y [m] in the field frame, z [m] above the
  /// carpet). Points at or above the camera height are treated as just below it.
  Vec2 pixel(const Eigen::Vector3d& p) const;

  /// SSL-Vision's calibration of this camera (millimetres): focal length, principal point,
  /// distortion 0, the field-to-camera rotation as a quaternion (q0..q3 = x, y, z, w; a half
  /// turn about the field x axis), translation tx, ty, tz and the derived camera position.
  SSL_GeometryCameraCalibration calibration() const;
};

/// How default_cameras lays out its cameras.
struct CameraLayout {
  /// [m] width of the strip along each border between two cameras' regions that both see.
  double overlap = 0.3;
  double height = 4.0;  // [m] cameras hang this high above the carpet (PHYSICS.md: 4-6 m)
  /// [pixel] image size of a 5-megapixel machine-vision camera as used in the league.
  std::uint32_t image_width = 2448;
  std::uint32_t image_height = 2048;
  /// [m] the focal length is chosen so that the camera's region, raised to this height (robot
  /// tops), just fits in the image.
  double fit_height = 0.15;
};

/// Cameras covering the carpet (field plus boundary): Division A four (quadrants, ids 0..3:
/// -x-y, +x-y, -x+y, +x+y), Division B two (halves, ids 0: -x, 1: +x). Each camera hangs above
/// the centre of its share of the carpet; its region reaches overlap / 2 past each inner border.
/// Throws std::invalid_argument for a non-finite or negative overlap, a height not above
/// fit_height, or an empty image.
std::vector<Camera> default_cameras(const FieldGeometry& field, Division division,
                                    const CameraLayout& layout = {});

/// Nothing when `camera` is usable (finite values, a non-empty region, a positive focal length
/// and image size, a positive height), else what is wrong, naming the camera and field.
std::optional<std::string> camera_problem(const Camera& camera);

}  // namespace susano::sim
