// The SSL field as data: Division A and B presets from the rules (PHYSICS.md section 1),
// derived points and areas, and conversion to and from SSL_GeometryData.
#pragma once

#include <optional>
#include <string>

#include "common/geometry.h"
#include "common/ids.h"

namespace susano {

/// Field dimensions [m] in the field frame (origin at the centre, x along the long axis).
/// Names follow SSL_GeometryFieldSize.
struct FieldGeometry {
  Division division = Division::kB;
  double field_length = 9.0;                 // between the goal line centres
  double field_width = 6.0;                  // between the touch line centres
  double boundary_width = 0.3;               // touch line to wall
  double boundary_width_goal_line = 0.3;     // goal line to wall
  double goal_width = 1.0;                   // inner width between the posts
  double goal_depth = 0.18;                  // inner depth
  double goal_height = 0.16;                 // crossbar height
  double goal_wall_thickness = 0.02;         // side and back walls of the goal
  double defense_area_depth = 1.0;           // penalty_area_depth
  double defense_area_width = 2.0;           // penalty_area_width
  double goal_center_to_penalty_mark = 6.0;  // goal line centre to the penalty mark
  double center_circle_radius = 0.5;         // to the line centre
  double line_thickness = 0.01;              // width of the field lines
  double ball_radius = 0.0215;
  double max_robot_radius = 0.09;
  int max_robots_per_team = 6;  // robots on the field per team (rules)

  /// Division A of the rules: 12 x 9, 11 robots (PHYSICS.md section 1).
  static FieldGeometry division_a();
  /// Division B of the rules: 9 x 6, 6 robots.
  static FieldGeometry division_b();
  /// division_a() or division_b().
  static FieldGeometry for_division(Division division);

  double half_length() const { return field_length / 2.0; }
  double half_width() const { return field_width / 2.0; }
  /// Half extents of the carpet inside the walls [m].
  double carpet_half_length() const { return half_length() + boundary_width_goal_line; }
  double carpet_half_width() const { return half_width() + boundary_width; }

  /// Centre of the goal line of the goal on the side of `sign` (+1 positive x, -1 negative x).
  Vec2 goal_center(int sign) const { return {sign * half_length(), 0.0}; }
  /// The penalty mark in front of the goal on the side of `sign`.
  Vec2 penalty_mark(int sign) const {
    return {sign * (half_length() - goal_center_to_penalty_mark), 0.0};
  }
  /// Inside the field lines (the lines belong to the field, so it reaches their outer edges),
  /// grown by `margin` [m]: within `margin` (Euclidean, rounded corners) of the field, or for a
  /// negative margin at least -margin inside it.
  bool in_field(const Vec2& p, double margin = 0.0) const;
  /// Inside the defense area on the side of `sign` (>= 0 positive x, < 0 negative x), from the
  /// goal line to the penalty stretch with its lines, grown by `margin` [m] as for in_field
  /// (a positive margin also reaches behind the goal line).
  bool in_defense_area(int sign, const Vec2& p, double margin = 0.0) const;

  bool operator==(const FieldGeometry&) const = default;
};

/// What is wrong with a FieldGeometry: the member's name and what was expected.
struct FieldGeometryProblem {
  std::string field;     // member name, e.g. "defense_area_depth"
  std::string expected;  // e.g. "a length in (0, field_length / 2) [m]"
  double value = 0.0;    // the offending value [m] (a count for max_robots_per_team)
};

/// Nothing when `geometry` is usable, else its first problem: every size finite and positive
/// (boundary widths may be 0), within plausible bounds that catch unit mix-ups (a field of 1 to
/// 50 m, a ball under 0.2 m, ...), and consistent (goal and defense area fit the field).
std::optional<FieldGeometryProblem> field_geometry_problem(const FieldGeometry& geometry);

}  // namespace susano
