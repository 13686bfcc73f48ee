// The geometry packet the simulated vision sends periodically: the field and the ball models
// (common/field_geometry_proto.h) plus one calibration per camera.
#pragma once

#include <span>

#include "common/ball_model.h"
#include "common/field_geometry.h"
#include "messages_robocup_ssl_geometry.pb.h"
#include "sim/camera.h"

namespace susano::sim {

/// SSL_GeometryData for this field, ball model and cameras (millimetres, as SSL-Vision sends it):
/// `field` and `models` from to_geometry_data, `calib` from Camera::calibration in camera order.
/// Throws std::invalid_argument when the field or the ball model is invalid.
SSL_GeometryData vision_geometry_data(const FieldGeometry& field, const BallModelParams& ball_model,
                                      std::span<const Camera> cameras);

}  // namespace susano::sim
