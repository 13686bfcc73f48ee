#include "synthetic_vision.h"

#include "common/field_geometry_proto.h"

namespace susano::ai::test {

namespace {
constexpr double kMillimetresPerMetre = 1000.0;
constexpr float kFocalLength = 1000.0f;  // [pixel], any positive value
}  // namespace

SSL_GeometryData synthetic_geometry(const FieldGeometry& field, const BallModelParams& ball_model,
                                    std::span<const SyntheticCamera> cameras) {
  SSL_GeometryData data = to_geometry_data(field, ball_model);
  for (const SyntheticCamera& camera : cameras) {
    SSL_GeometryCameraCalibration& c = *data.add_calib();
    const Eigen::Vector3d mm = camera.position * kMillimetresPerMetre;
    c.set_camera_id(camera.id);
    c.set_focal_length(kFocalLength);
    c.set_principal_point_x(0.0f);
    c.set_principal_point_y(0.0f);
    c.set_distortion(0.0f);
    // Looking straight down: a half turn about x (q = x, y, z, w), t = -R c.
    c.set_q0(1.0f);
    c.set_q1(0.0f);
    c.set_q2(0.0f);
    c.set_q3(0.0f);
    c.set_tx(static_cast<float>(-mm.x()));
    c.set_ty(static_cast<float>(mm.y()));
    c.set_tz(static_cast<float>(mm.z()));
    c.set_derived_camera_world_tx(static_cast<float>(mm.x()));
    c.set_derived_camera_world_ty(static_cast<float>(mm.y()));
    c.set_derived_camera_world_tz(static_cast<float>(mm.z()));
  }
  return data;
}

Eigen::Vector2d seen_from(const Eigen::Vector3d& camera, const Eigen::Vector2d& ground, double lift,
                          double ball_radius) {
  const double h = camera.z() - ball_radius;
  const Eigen::Vector2d c = camera.head<2>();
  return c + (ground - c) * (h / (h - lift));
}

FrameBuilder::FrameBuilder(std::uint32_t camera, double t_capture) {
  frame_.set_frame_number(0);
  frame_.set_t_capture(t_capture);
  frame_.set_t_sent(t_capture);
  frame_.set_camera_id(camera);
}

FrameBuilder& FrameBuilder::ball(const Eigen::Vector2d& position) {
  SSL_DetectionBall& b = *frame_.add_balls();
  b.set_confidence(1.0f);
  b.set_x(static_cast<float>(position.x() * kMillimetresPerMetre));
  b.set_y(static_cast<float>(position.y() * kMillimetresPerMetre));
  b.set_pixel_x(0.0f);
  b.set_pixel_y(0.0f);
  return *this;
}

FrameBuilder& FrameBuilder::robot(TeamColor team, std::uint32_t id, const Eigen::Vector2d& position,
                                  double orientation) {
  SSL_DetectionRobot& r =
      team == TeamColor::kBlue ? *frame_.add_robots_blue() : *frame_.add_robots_yellow();
  r.set_confidence(1.0f);
  r.set_robot_id(id);
  r.set_x(static_cast<float>(position.x() * kMillimetresPerMetre));
  r.set_y(static_cast<float>(position.y() * kMillimetresPerMetre));
  r.set_orientation(static_cast<float>(orientation));
  r.set_pixel_x(0.0f);
  r.set_pixel_y(0.0f);
  return *this;
}

FrameBuilder& FrameBuilder::sent(double t_sent) {
  frame_.set_t_sent(t_sent);
  return *this;
}

Observation observation(double time, std::vector<SSL_DetectionFrame> frames,
                        const std::optional<SSL_GeometryData>& geometry, bool flipped) {
  Observation o;
  o.time = time;
  o.own_color = TeamColor::kBlue;
  o.own_goal_on_positive_x = flipped;
  o.detections = std::move(frames);
  o.geometry = geometry;
  o.geometry_is_new = geometry.has_value();
  return o;
}

}  // namespace susano::ai::test
