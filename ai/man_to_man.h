// The seed's man-to-man marking position (TDP section 2.3, eq. (9)-(12)): where our robot stands
// to mark one opponent, on the line from our goal centre to the opponent's (predicted) position.
// The equations and their edges: docs/ai.md section 4.
#pragma once

#include "ai/world_state.h"
#include "common/field_geometry.h"
#include "common/geometry.h"

namespace susano::ai {

/// The marker's constants, with the seed's values as defaults.
struct ManToManParams {
  /// TDP eq. (11): proportional constant k = 0.077 (dimensionless: delta_r grows by 77 mm per
  /// metre of x_opponent).
  double k = 0.077;
  /// TDP eq. (11): distance offset l = 530 mm [m].
  double l = 0.53;
  /// Clearance [m] of the marker's centre from our defense area: the rules' robot radius 0.09
  /// plus 0.05 for tracking and control errors (Susano's choice; the seed does not say). A
  /// defender touching its own defense area commits a foul.
  double defense_area_margin = 0.14;
  /// Largest |polar angle| [rad] of the marker around our goal centre: 90 degrees keeps it in
  /// front of our goal line, also when the opponent is behind it (Susano's choice). Values
  /// beyond 90 degrees count as 90.
  double max_polar_angle = to_radians(90.0);
  /// How far [m] the marker's centre may be beyond the outer edges of the field lines (negative:
  /// stay that far inside). 0: on the field (Susano's choice).
  double field_margin = 0.0;
  /// Horizon t [s] of the linear prediction (TDP eq. (13)) in marker_position_for: about the
  /// marker's own lag behind a small move (Susano's choice, docs/ai.md section 4).
  double prediction_time = 0.3;
};

/// A point in the seed's polar frame: origin at the centre of our goal (on the goal line), polar
/// axis along the team frame's +x (towards the opponent's goal).
struct GoalPolar {
  double r = 0.0;      // [m] distance from our goal centre
  double theta = 0.0;  // [rad] in (-pi, pi]; 0 straight out of our goal, +-pi/2 along the line
};

/// TDP eq. (9): `p` [m, team frame] as r at theta around `goal_center` [m].
GoalPolar to_goal_polar(const Vec2& p, const Vec2& goal_center);
/// The team-frame point [m] at `polar` around `goal_center` [m].
Vec2 from_goal_polar(const GoalPolar& polar, const Vec2& goal_center);

/// The marking position with the numbers behind it, for annotations.
struct MarkerPosition {
  Vec2 position = Vec2::Zero();     // [m] team frame: where the marker should stand
  GoalPolar opponent;               // eq. (9): r_opponent, theta_opponent
  double x_opponent = 0.0;          // [m] eq. (10): r_opponent cos(theta_opponent)
  double delta_r = 0.0;             // [m] eq. (11): k x_opponent + l (never negative)
  GoalPolar formula;                // eq. (12): (r_opponent - delta_r) at theta_opponent, unclamped
  GoalPolar clamped;                // the polar position after the angle and defense-area clamps
  bool angle_clamped = false;       // |theta| was limited to max_polar_angle
  bool inside_goal_centre = false;  // r_opponent < delta_r: the formula's radius was negative
  bool defense_area_clamped = false;  // pushed out along the ray to clear the defense area
  bool field_clamped = false;         // moved onto the field (coordinates clamped)
};

/// Distance [m] from our goal centre along the polar angle `theta` [rad, |theta| <= pi/2] to the
/// boundary of our defense area grown by `margin` [m] (rounded corners, as
/// FieldGeometry::in_defense_area with a margin).
double defense_area_exit_radius(const FieldGeometry& field, double theta, double margin);

/// TDP eq. (9)-(12) for an opponent at `opponent` [m, team frame], with the edges handled in
/// order (docs/ai.md section 4): the polar angle, a negative gap or radius, our defense area
/// grown by defense_area_margin, the field grown by field_margin.
MarkerPosition marker_position(const Vec2& opponent, const FieldGeometry& field,
                               const ManToManParams& params = {});

/// marker_position for `opponent`'s predicted position after params.prediction_time (TDP eq.
/// (13)), on `world`'s field: the seed's improved marker.
MarkerPosition marker_position_for(const TrackedRobot& opponent, const WorldState& world,
                                   const ManToManParams& params = {});

}  // namespace susano::ai
