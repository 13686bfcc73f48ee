// Conversion between FieldGeometry (plus the ball model) and SSL_GeometryData, the geometry
// packet of SSL-Vision: millimetres, named field lines and arcs, and the ball models.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "common/ball_model.h"
#include "common/field_geometry.h"
#include "messages_robocup_ssl_geometry.pb.h"

namespace susano {

/// An SSL_GeometryData that cannot be used. what() names the field (as a path in the message,
/// e.g. "SSL_GeometryData.field.penalty_area_depth") and says what was expected.
class GeometryDataError : public std::runtime_error {
 public:
  GeometryDataError(std::string field, const std::string& message);
  /// The offending field's path in the message.
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// The geometry packet SSL-Vision would send for this field, in millimetres: every size of
/// SSL_GeometryFieldSize, the field lines and the centre circle as SSL-Vision names and places
/// them, and the ball models (decelerations negative, as SSL-Vision publishes them). No camera
/// calibrations. Throws std::invalid_argument when field_geometry_problem or
/// ball_model_params_problem reports a problem.
SSL_GeometryData to_geometry_data(const FieldGeometry& geometry, const BallModelParams& ball);

/// What a geometry packet says, in SI units.
struct ReceivedGeometry {
  FieldGeometry field;
  /// Present when the packet has `models` with a straight or chip model. What the packet does
  /// not carry (the other model, stop_speed, min_hop_height, gravity) comes from `defaults`.
  std::optional<BallModelParams> ball_model;
};

/// Reads and checks a geometry packet. The division is the one whose field length is closer
/// (Division A from 10.5 m); optional sizes the packet leaves out come from that division's
/// preset, boundary_width_goal_line from boundary_width (packets before 2026 had one boundary),
/// and goal_wall_thickness and max_robots_per_team, which the packet does not carry, always do.
/// Field lines and arcs are not read: the sizes define the field. Throws GeometryDataError for
/// a missing required value, a non-finite, non-positive or implausible size (see
/// field_geometry_problem) or bad ball model values. Decelerations are read as magnitudes, so
/// either sign is accepted.
ReceivedGeometry from_geometry_data(const SSL_GeometryData& data,
                                    const BallModelParams& defaults = BallModelParams{});

}  // namespace susano
