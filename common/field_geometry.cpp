// Division presets (SSL rules 2026, PHYSICS.md section 1) and point-in-area tests.
#include "common/field_geometry.h"

#include <algorithm>
#include <cmath>

namespace susano {

namespace {

// Both divisions (SSL rules 2026, PHYSICS.md sections 1 and 2) [m].
constexpr double kGoalDepth = 0.18;
constexpr double kGoalWallThickness = 0.02;
constexpr double kGoalHeight = 0.16;
constexpr double kLineThickness = 0.01;
constexpr double kCenterCircleRadius = 0.5;
constexpr double kBallRadius = 0.0215;    // diameter 43 mm
constexpr double kMaxRobotRadius = 0.09;  // robots fit a cylinder 0.18 wide

// Division A [m].
constexpr double kDivAFieldLength = 12.0;
constexpr double kDivAFieldWidth = 9.0;
constexpr double kDivABoundaryWidth = 0.3;          // along the touch lines
constexpr double kDivABoundaryWidthGoalLine = 0.6;  // behind the goal lines
constexpr double kDivAGoalWidth = 1.8;
constexpr double kDivADefenseAreaDepth = 1.8;
constexpr double kDivADefenseAreaWidth = 3.6;
constexpr double kDivAPenaltyMark = 8.0;  // from the goal centre
constexpr int kDivARobotsPerTeam = 11;

// Division B [m].
constexpr double kDivBFieldLength = 9.0;
constexpr double kDivBFieldWidth = 6.0;
constexpr double kDivBBoundaryWidth = 0.3;  // all round
constexpr double kDivBGoalWidth = 1.0;
constexpr double kDivBDefenseAreaDepth = 1.0;
constexpr double kDivBDefenseAreaWidth = 2.0;
constexpr double kDivBPenaltyMark = 6.0;  // from the goal centre
constexpr int kDivBRobotsPerTeam = 6;

FieldGeometry common_values(Division division) {
  FieldGeometry g;
  g.division = division;
  g.goal_depth = kGoalDepth;
  g.goal_height = kGoalHeight;
  g.goal_wall_thickness = kGoalWallThickness;
  g.center_circle_radius = kCenterCircleRadius;
  g.line_thickness = kLineThickness;
  g.ball_radius = kBallRadius;
  g.max_robot_radius = kMaxRobotRadius;
  return g;
}

/// True when `p` is within `margin` (Euclidean) of the rectangle [x0, x1] x [y0, y1], or, for a
/// negative margin, at least -margin inside it.
bool in_rectangle(const Eigen::Vector2d& p, double x0, double x1, double y0, double y1,
                  double margin) {
  if (margin < 0.0) {
    return p.x() >= x0 - margin && p.x() <= x1 + margin && p.y() >= y0 - margin &&
           p.y() <= y1 + margin;
  }
  const double dx = std::max({x0 - p.x(), 0.0, p.x() - x1});
  const double dy = std::max({y0 - p.y(), 0.0, p.y() - y1});
  return dx * dx + dy * dy <= margin * margin;
}

}  // namespace

FieldGeometry FieldGeometry::division_a() {
  FieldGeometry g = common_values(Division::kA);
  g.field_length = kDivAFieldLength;
  g.field_width = kDivAFieldWidth;
  g.boundary_width = kDivABoundaryWidth;
  g.boundary_width_goal_line = kDivABoundaryWidthGoalLine;
  g.goal_width = kDivAGoalWidth;
  g.defense_area_depth = kDivADefenseAreaDepth;
  g.defense_area_width = kDivADefenseAreaWidth;
  g.goal_center_to_penalty_mark = kDivAPenaltyMark;
  g.max_robots_per_team = kDivARobotsPerTeam;
  return g;
}

FieldGeometry FieldGeometry::division_b() {
  FieldGeometry g = common_values(Division::kB);
  g.field_length = kDivBFieldLength;
  g.field_width = kDivBFieldWidth;
  g.boundary_width = kDivBBoundaryWidth;
  g.boundary_width_goal_line = kDivBBoundaryWidth;
  g.goal_width = kDivBGoalWidth;
  g.defense_area_depth = kDivBDefenseAreaDepth;
  g.defense_area_width = kDivBDefenseAreaWidth;
  g.goal_center_to_penalty_mark = kDivBPenaltyMark;
  g.max_robots_per_team = kDivBRobotsPerTeam;
  return g;
}

FieldGeometry FieldGeometry::for_division(Division division) {
  return division == Division::kA ? division_a() : division_b();
}

bool FieldGeometry::in_field(const Eigen::Vector2d& p, double margin) const {
  // Dimensions are between line centres; the lines belong to the field, so the field reaches
  // the outer edge of each line.
  const double hl = half_length() + line_thickness / 2.0;
  const double hw = half_width() + line_thickness / 2.0;
  return in_rectangle(p, -hl, hl, -hw, hw, margin);
}

bool FieldGeometry::in_defense_area(int sign, const Eigen::Vector2d& p, double margin) const {
  // The area runs from the goal line to the penalty stretch (line centres) and its lines belong
  // to it, as for the field.
  const double half_line = line_thickness / 2.0;
  const double s = sign >= 0 ? 1.0 : -1.0;
  const double goal_side = half_length() + half_line;
  const double field_side = half_length() - defense_area_depth - half_line;
  const double hw = defense_area_width / 2.0 + half_line;
  // Mirror to the positive side so one rectangle serves both goals.
  const Eigen::Vector2d q(s * p.x(), p.y());
  return in_rectangle(q, field_side, goal_side, -hw, hw, margin);
}

}  // namespace susano
