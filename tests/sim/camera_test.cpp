// Default camera layouts (regions, overlap, positions) and the pinhole model against an
// independent SSL-Vision-style field-to-image mapping from the published calibration.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <stdexcept>

#include "common/geometry.h"
#include "sim/camera.h"

namespace susano::sim {
namespace {

// SSL-Vision's CameraParameters::field2image with distortion 0: p_c = q * p_f + t (mm), then
// f * (x / z, y / z) + principal point. The quaternion is (q0, q1, q2, q3) = (x, y, z, w).
Vec2 field_to_image(const SSL_GeometryCameraCalibration& c, const Eigen::Vector3d& p_mm) {
  const Eigen::Quaterniond q(c.q3(), c.q0(), c.q1(), c.q2());
  const Eigen::Vector3d p = q.normalized() * p_mm + Eigen::Vector3d(c.tx(), c.ty(), c.tz());
  return {c.focal_length() * p.x() / p.z() + c.principal_point_x(),
          c.focal_length() * p.y() / p.z() + c.principal_point_y()};
}

TEST(DefaultCameras, DivisionAHasFourQuadrantsWithOverlap) {
  const FieldGeometry field = FieldGeometry::division_a();
  const auto cameras = default_cameras(field, Division::kA);
  ASSERT_EQ(cameras.size(), 4u);
  const double hx = field.carpet_half_length();  // 6.6
  const double hy = field.carpet_half_width();   // 4.8
  const double half_overlap = 0.15;
  for (std::uint32_t i = 0; i < 4; ++i) {
    const Camera& c = cameras[i];
    EXPECT_EQ(c.id, i);
    const double sx = (i & 1u) ? 1.0 : -1.0;
    const double sy = (i & 2u) ? 1.0 : -1.0;
    EXPECT_DOUBLE_EQ(c.position.x(), sx * hx / 2.0);
    EXPECT_DOUBLE_EQ(c.position.y(), sy * hy / 2.0);
    EXPECT_DOUBLE_EQ(c.position.z(), 4.0);
    // Outer edges at the carpet's edge, inner edges half the overlap past the centre lines.
    EXPECT_DOUBLE_EQ(sx > 0 ? c.region.x_max : -c.region.x_min, hx);
    EXPECT_DOUBLE_EQ(sx > 0 ? -c.region.x_min : c.region.x_max, half_overlap);
    EXPECT_DOUBLE_EQ(sy > 0 ? c.region.y_max : -c.region.y_min, hy);
    EXPECT_DOUBLE_EQ(sy > 0 ? -c.region.y_min : c.region.y_max, half_overlap);
  }
}

TEST(DefaultCameras, DivisionBHasTwoHalvesAndParametersApply) {
  const FieldGeometry field = FieldGeometry::division_b();
  CameraLayout layout;
  layout.overlap = 0.5;
  layout.height = 6.0;
  const auto cameras = default_cameras(field, Division::kB, layout);
  ASSERT_EQ(cameras.size(), 2u);
  EXPECT_DOUBLE_EQ(cameras[0].region.x_max, 0.25);
  EXPECT_DOUBLE_EQ(cameras[1].region.x_min, -0.25);
  EXPECT_DOUBLE_EQ(cameras[0].region.y_min, -field.carpet_half_width());
  EXPECT_DOUBLE_EQ(cameras[0].region.y_max, field.carpet_half_width());
  EXPECT_DOUBLE_EQ(cameras[1].position.x(), field.carpet_half_length() / 2.0);
  EXPECT_DOUBLE_EQ(cameras[1].position.y(), 0.0);
  EXPECT_DOUBLE_EQ(cameras[1].position.z(), 6.0);
}

TEST(DefaultCameras, EveryCarpetPointIsSeenByAtLeastOneCamera) {
  for (Division division : {Division::kA, Division::kB}) {
    const FieldGeometry field = FieldGeometry::for_division(division);
    const auto cameras = default_cameras(field, division);
    const double hx = field.carpet_half_length();
    const double hy = field.carpet_half_width();
    constexpr int kSteps = 40;
    for (int i = 0; i <= kSteps; ++i) {
      for (int j = 0; j <= kSteps; ++j) {
        const Vec2 p(-hx + 2.0 * hx * i / kSteps, -hy + 2.0 * hy * j / kSteps);
        int seen = 0;
        for (const Camera& c : cameras) seen += c.region.contains(p) ? 1 : 0;
        EXPECT_GE(seen, 1) << "at " << p.transpose();
      }
    }
  }
}

TEST(DefaultCameras, RejectsBadLayouts) {
  const FieldGeometry field = FieldGeometry::division_b();
  CameraLayout bad_overlap;
  bad_overlap.overlap = -0.1;
  EXPECT_THROW(default_cameras(field, Division::kB, bad_overlap), std::invalid_argument);
  CameraLayout low;
  low.height = 0.1;
  EXPECT_THROW(default_cameras(field, Division::kB, low), std::invalid_argument);
  CameraLayout no_image;
  no_image.image_width = 0;
  EXPECT_THROW(default_cameras(field, Division::kB, no_image), std::invalid_argument);
}

TEST(CameraModel, PixelsFollowTheImageAxesAndTheRegionFits) {
  const FieldGeometry field = FieldGeometry::division_a();
  for (const Camera& c : default_cameras(field, Division::kA)) {
    EXPECT_FALSE(camera_problem(c).has_value());
    // Straight below: the principal point.
    const Vec2 centre = c.pixel({c.position.x(), c.position.y(), 0.0});
    EXPECT_NEAR(centre.x(), c.principal_point.x(), 1e-9);
    EXPECT_NEAR(centre.y(), c.principal_point.y(), 1e-9);
    // +x to the right, +y up (smaller pixel y).
    const Vec2 right = c.pixel({c.position.x() + 1.0, c.position.y(), 0.0});
    const Vec2 up = c.pixel({c.position.x(), c.position.y() + 1.0, 0.0});
    EXPECT_GT(right.x(), centre.x());
    EXPECT_LT(up.y(), centre.y());
    // Every corner of the region fits in the image, on the carpet and at robot height.
    for (double x : {c.region.x_min, c.region.x_max}) {
      for (double y : {c.region.y_min, c.region.y_max}) {
        for (double z : {0.0, 0.15}) {
          const Vec2 p = c.pixel({x, y, z});
          EXPECT_GE(p.x(), -1e-6);
          EXPECT_LE(p.x(), c.image_width + 1e-6);
          EXPECT_GE(p.y(), -1e-6);
          EXPECT_LE(p.y(), c.image_height + 1e-6);
        }
      }
    }
  }
}

TEST(CameraModel, CalibrationReproducesThePixelsInSslVisionsModel) {
  const FieldGeometry field = FieldGeometry::division_a();
  for (const Camera& c : default_cameras(field, Division::kA)) {
    const SSL_GeometryCameraCalibration calib = c.calibration();
    EXPECT_EQ(calib.camera_id(), c.id);
    EXPECT_FLOAT_EQ(calib.distortion(), 0.0f);
    EXPECT_EQ(calib.pixel_image_width(), 2448u);
    EXPECT_EQ(calib.pixel_image_height(), 2048u);
    EXPECT_FLOAT_EQ(calib.derived_camera_world_tx(), static_cast<float>(c.position.x() * 1000.0));
    EXPECT_FLOAT_EQ(calib.derived_camera_world_ty(), static_cast<float>(c.position.y() * 1000.0));
    EXPECT_FLOAT_EQ(calib.derived_camera_world_tz(), 4000.0f);
    // The camera centre maps to the camera frame's origin: R c + t = 0.
    const Eigen::Quaterniond q(calib.q3(), calib.q0(), calib.q1(), calib.q2());
    const Eigen::Vector3d origin =
        q * (c.position * 1000.0) + Eigen::Vector3d(calib.tx(), calib.ty(), calib.tz());
    EXPECT_NEAR(origin.norm(), 0.0, 1e-3);
    for (const Eigen::Vector3d& p :
         {Eigen::Vector3d(1.0, 2.0, 0.0), Eigen::Vector3d(-3.0, 0.5, 0.15),
          Eigen::Vector3d(5.5, -4.0, 0.5)}) {
      const Vec2 expected = field_to_image(calib, p * 1000.0);
      const Vec2 actual = c.pixel(p);
      EXPECT_NEAR(actual.x(), expected.x(), 0.01);
      EXPECT_NEAR(actual.y(), expected.y(), 0.01);
    }
  }
}

}  // namespace
}  // namespace susano::sim
