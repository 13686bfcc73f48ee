// Division presets (SSL rules 2026, docs/physics.md section 1) and the field's areas.
#include "common/field_geometry.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/number_checks.h"

namespace susano {

namespace {

// Both divisions (SSL rules 2026, docs/physics.md sections 1 and 2) [m].
constexpr double kGoalDepth = 0.18;
constexpr double kGoalWallThickness = 0.02;
constexpr double kGoalHeight = 0.16;
// The wall round the robot area is 0.1 m tall (rules 2.1.2 Field Surface).
constexpr double kWallHeight = 0.1;
constexpr double kLineThickness = 0.01;
constexpr double kCenterCircleRadius = 0.5;
constexpr double kBallRadius = 0.0215;    // diameter 43 mm
constexpr double kMaxRobotRadius = 0.09;  // robots fit a cylinder 0.18 wide

/// What differs between the divisions [m] (a count for robots_per_team).
struct DivisionSizes {
  double field_length;
  double field_width;
  double boundary_width;            // along the touch lines
  double boundary_width_goal_line;  // behind the goal lines
  double goal_width;
  double defense_area_depth;
  double defense_area_width;
  double penalty_mark;  // from the goal centre
  int robots_per_team;
};

// Division A: 12 x 9, boundary 0.3 along the touch lines and 0.6 behind the goal lines, goal
// 1.8, defense area 1.8 x 3.6, penalty mark 8 from the goal, 11 robots. Division B: 9 x 6,
// boundary 0.3 all round, goal 1.0, defense area 1.0 x 2.0, penalty mark 6, 6 robots.
constexpr DivisionSizes kDivisionA{12.0, 9.0, 0.3, 0.6, 1.8, 1.8, 3.6, 8.0, 11};
constexpr DivisionSizes kDivisionB{9.0, 6.0, 0.3, 0.3, 1.0, 1.0, 2.0, 6.0, 6};

/// A division's preset: the sizes both share and its own.
FieldGeometry preset(Division division, const DivisionSizes& d) {
  FieldGeometry g;
  g.division = division;
  g.field_length = d.field_length;
  g.field_width = d.field_width;
  g.boundary_width = d.boundary_width;
  g.boundary_width_goal_line = d.boundary_width_goal_line;
  g.goal_width = d.goal_width;
  g.defense_area_depth = d.defense_area_depth;
  g.defense_area_width = d.defense_area_width;
  g.goal_center_to_penalty_mark = d.penalty_mark;
  g.max_robots_per_team = d.robots_per_team;
  g.goal_depth = kGoalDepth;
  g.goal_height = kGoalHeight;
  g.wall_height = kWallHeight;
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
constexpr double kPlausibleMaxGoalSize = 1.0;       // goal_depth, goal_height, wall_height (0.18, 0.16, 0.1)
constexpr double kPlausibleMaxLineThickness = 0.1;  // rules: 0.01
constexpr double kPlausibleMaxWallThickness = 0.5;  // rules: 0.02
constexpr double kPlausibleMaxBallRadius = 0.2;     // rules: 0.0215
constexpr double kPlausibleMaxRobotRadius = 1.0;    // rules: 0.09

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
      {"wall_height", g.wall_height, true, 0.0, kPlausibleMaxGoalSize, false, nullptr},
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
  if (g.max_robots_per_team < 1 || g.max_robots_per_team > static_cast<int>(kRobotIdsPerTeam)) {
    return FieldGeometryProblem{"max_robots_per_team",
                                "a count in [1, " + std::to_string(kRobotIdsPerTeam) + "]",
                                static_cast<double>(g.max_robots_per_team)};
  }
  return std::nullopt;
}

std::string to_string(const FieldGeometryProblem& problem) {
  return problem.field + ": expected " + problem.expected + ", got " + number_text(problem.value);
}

FieldGeometry FieldGeometry::division_a() {
  return preset(Division::kA, kDivisionA);
}

FieldGeometry FieldGeometry::division_b() {
  return preset(Division::kB, kDivisionB);
}

FieldGeometry FieldGeometry::for_division(Division division) {
  return division == Division::kA ? division_a() : division_b();
}

Rect FieldGeometry::defense_area(int sign) const {
  const double goal_line = half_length();
  const double stretch = half_length() - defense_area_depth;
  const double half = defense_area_width / 2.0;
  if (sign >= 0) return {Vec2(stretch, -half), Vec2(goal_line, half)};
  return {Vec2(-goal_line, -half), Vec2(-stretch, half)};
}

Rect FieldGeometry::goal(int sign) const {
  const double goal_line = half_length();
  const double back = half_length() + goal_depth;
  const double half = goal_width / 2.0;
  if (sign >= 0) return {Vec2(goal_line, -half), Vec2(back, half)};
  return {Vec2(-back, -half), Vec2(-goal_line, half)};
}

}  // namespace susano
