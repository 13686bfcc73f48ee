// Field and models from the common conversion, calibrations from the cameras.
#include "sim/vision_geometry.h"

#include "common/field_geometry_proto.h"

namespace susano::sim {

SSL_GeometryData vision_geometry_data(const FieldGeometry& field, const BallModelParams& ball_model,
                                      std::span<const Camera> cameras) {
  SSL_GeometryData data = to_geometry_data(field, ball_model);
  data.clear_calib();
  for (const Camera& camera : cameras) *data.add_calib() = camera.calibration();
  return data;
}

}  // namespace susano::sim
