// Detection frames, geometry packets and observations written by hand, for unit tests of the
// tracker that control every detection (no simulator).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "common/ball_model.h"
#include "common/field_geometry.h"
#include "common/ids.h"
#include "common/observation.h"

namespace susano::ai::test {

/// A ceiling camera as a geometry packet describes it.
struct SyntheticCamera {
  std::uint32_t id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // [m] centre of projection
};

/// The geometry packet of `field` and `ball_model` with one calibration per camera (only the
/// derived camera position matters to the tracker; the rest is a plausible pinhole).
SSL_GeometryData synthetic_geometry(const FieldGeometry& field, const BallModelParams& ball_model,
                                    std::span<const SyntheticCamera> cameras);

/// Where a camera at `camera` [m] reports a ball whose lowest point is `lift` [m] above the
/// carpet over `ground` [m]: c + (p - c) h / (h - lift), h the camera's height above the plane of
/// a ground ball's centre (balls of `ball_radius` [m]).
Eigen::Vector2d seen_from(const Eigen::Vector3d& camera, const Eigen::Vector2d& ground, double lift,
                          double ball_radius);

/// One camera's detection frame, built up detection by detection (metres in, millimetres out).
class FrameBuilder {
 public:
  FrameBuilder(std::uint32_t camera, double t_capture);
  FrameBuilder& ball(const Eigen::Vector2d& position);
  FrameBuilder& robot(TeamColor team, std::uint32_t id, const Eigen::Vector2d& position,
                      double orientation);
  /// t_sent [s] (default: t_capture).
  FrameBuilder& sent(double t_sent);
  const SSL_DetectionFrame& frame() const { return frame_; }

 private:
  SSL_DetectionFrame frame_;
};

/// An observation for blue (own goal at -x unless `flipped`) at `time` [s].
Observation observation(double time, std::vector<SSL_DetectionFrame> frames,
                        const std::optional<SSL_GeometryData>& geometry = std::nullopt,
                        bool flipped = false);

}  // namespace susano::ai::test
