// Division presets (SSL rules 2026, PHYSICS.md section 1) and point-in-area tests.
#include "common/field_geometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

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

// Plausibility bounds for field_geometry_problem [m]: wide enough for any venue (rules allow 10%
// per dimension) and for test fields, narrow enough to catch millimetres read as metres or the
// reverse.
constexpr double kPlausibleMinFieldSize = 1.0;      // field_length and field_width
constexpr double kPlausibleMaxFieldSize = 50.0;     // field_length, field_width, boundary widths
constexpr double kPlausibleMaxGoalSize = 1.0;       // goal_depth, goal_height (rules: 0.18, 0.16)
constexpr double kPlausibleMaxLineThickness = 0.1;  // rules: 0.01
constexpr double kPlausibleMaxWallThickness = 0.5;  // rules: 0.02
constexpr double kPlausibleMaxBallRadius = 0.2;     // rules: 0.0215
constexpr double kPlausibleMaxRobotRadius = 1.0;    // rules: 0.09
constexpr int kPlausibleMaxRobotsPerTeam = static_cast<int>(kMaxRobotId) + 1;  // ids 0..15

/// True when `p` is within `margin` (Euclidean) of the rectangle [x0, x1] x [y0, y1], or, for a
/// negative margin, at least -margin inside it.
bool in_rectangle(const Vec2& p, double x0, double x1, double y0, double y1, double margin) {
  if (margin < 0.0) {
    return p.x() >= x0 - margin && p.x() <= x1 + margin && p.y() >= y0 - margin &&
           p.y() <= y1 + margin;
  }
  const double dx = std::max({x0 - p.x(), 0.0, p.x() - x1});
  const double dy = std::max({y0 - p.y(), 0.0, p.y() - y1});
  return dx * dx + dy * dy <= margin * margin;
}

/// `x` in the shortest form that reads back to it ("50", "0.1").
std::string number_text(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

}  // namespace

std::optional<FieldGeometryProblem> field_geometry_problem(const FieldGeometry& g) {
  // Each check names the member, the interval it must lie in and, for limits that depend on
  // other members, which ones.
  struct Check {
    const char* field;
    double value;
    bool open_low;  // (lo, ... instead of [lo, ...
    double lo;
    double hi;
    bool open_high;       // ..., hi) instead of ..., hi]
    const char* hi_name;  // shown instead of the number when the limit is another member
  };
  const Check checks[] = {
      {"field_length", g.field_length, false, kPlausibleMinFieldSize, kPlausibleMaxFieldSize, false,
       nullptr},
      {"field_width", g.field_width, false, kPlausibleMinFieldSize, kPlausibleMaxFieldSize, false,
       nullptr},
      {"boundary_width", g.boundary_width, false, 0.0, kPlausibleMaxFieldSize, false, nullptr},
      {"boundary_width_goal_line", g.boundary_width_goal_line, false, 0.0, kPlausibleMaxFieldSize,
       false, nullptr},
      {"goal_width", g.goal_width, true, 0.0, g.field_width, false, "field_width"},
      {"goal_depth", g.goal_depth, true, 0.0, kPlausibleMaxGoalSize, false, nullptr},
      {"goal_height", g.goal_height, true, 0.0, kPlausibleMaxGoalSize, false, nullptr},
      {"goal_wall_thickness", g.goal_wall_thickness, true, 0.0, kPlausibleMaxWallThickness, false,
       nullptr},
      {"defense_area_depth", g.defense_area_depth, true, 0.0, g.half_length(), true,
       "field_length / 2"},
      {"defense_area_width", g.defense_area_width, true, 0.0, g.field_width, false, "field_width"},
      {"goal_center_to_penalty_mark", g.goal_center_to_penalty_mark, true, 0.0, g.field_length,
       true, "field_length"},
      {"center_circle_radius", g.center_circle_radius, true, 0.0,
       std::min(g.half_length(), g.half_width()), false, "half the field's width and length"},
      {"line_thickness", g.line_thickness, true, 0.0, kPlausibleMaxLineThickness, false, nullptr},
      {"ball_radius", g.ball_radius, true, 0.0, kPlausibleMaxBallRadius, false, nullptr},
      {"max_robot_radius", g.max_robot_radius, true, 0.0, kPlausibleMaxRobotRadius, false, nullptr},
  };
  for (const Check& c : checks) {
    // Written so that NaN fails.
    const bool above = c.open_low ? c.value > c.lo : c.value >= c.lo;
    const bool below = c.open_high ? c.value < c.hi : c.value <= c.hi;
    if (above && below) continue;
    const std::string expected =
        std::string("a length in ") + (c.open_low ? "(" : "[") + number_text(c.lo) + ", " +
        (c.hi_name ? std::string(c.hi_name) : number_text(c.hi)) + (c.open_high ? ")" : "]") + " m";
    return FieldGeometryProblem{c.field, expected, c.value};
  }
  if (g.max_robots_per_team < 1 || g.max_robots_per_team > kPlausibleMaxRobotsPerTeam) {
    return FieldGeometryProblem{
        "max_robots_per_team", "a count in [1, " + std::to_string(kPlausibleMaxRobotsPerTeam) + "]",
        static_cast<double>(g.max_robots_per_team)};
  }
  return std::nullopt;
}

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

bool FieldGeometry::in_field(const Vec2& p, double margin) const {
  // Dimensions are between line centres; the lines belong to the field, so the field reaches
  // the outer edge of each line.
  const double hl = half_length() + line_thickness / 2.0;
  const double hw = half_width() + line_thickness / 2.0;
  return in_rectangle(p, -hl, hl, -hw, hw, margin);
}

bool FieldGeometry::in_defense_area(int sign, const Vec2& p, double margin) const {
  // The area runs from the goal line to the penalty stretch (line centres) and its lines belong
  // to it, as for the field.
  const double half_line = line_thickness / 2.0;
  const double s = sign >= 0 ? 1.0 : -1.0;
  const double goal_side = half_length() + half_line;
  const double field_side = half_length() - defense_area_depth - half_line;
  const double hw = defense_area_width / 2.0 + half_line;
  // Mirror to the positive side so one rectangle serves both goals.
  const Vec2 q(s * p.x(), p.y());
  return in_rectangle(q, field_side, goal_side, -hw, hw, margin);
}

}  // namespace susano
