// Tests of common/field_geometry: the division presets of PHYSICS.md section 1 and the area tests.
#include "common/field_geometry.h"

#include <cmath>

#include <gtest/gtest.h>

namespace susano {
namespace {

TEST(FieldGeometryPresets, DivisionA) {
  const FieldGeometry g = FieldGeometry::division_a();
  EXPECT_EQ(g.division, Division::kA);
  EXPECT_DOUBLE_EQ(g.field_length, 12.0);
  EXPECT_DOUBLE_EQ(g.field_width, 9.0);
  EXPECT_DOUBLE_EQ(g.boundary_width, 0.3);
  EXPECT_DOUBLE_EQ(g.boundary_width_goal_line, 0.6);
  EXPECT_DOUBLE_EQ(g.defense_area_depth, 1.8);
  EXPECT_DOUBLE_EQ(g.defense_area_width, 3.6);
  EXPECT_DOUBLE_EQ(g.goal_width, 1.8);
  EXPECT_DOUBLE_EQ(g.goal_center_to_penalty_mark, 8.0);
  EXPECT_EQ(g.max_robots_per_team, 11);
  // Inside the walls from the boundary widths. (PHYSICS.md's carpet row says 13.4 x 10.4,
  // which does not follow from its boundary row; the boundary widths are what the walls use.)
  EXPECT_DOUBLE_EQ(2.0 * g.carpet_half_length(), 13.2);  // 12 + 2 * 0.6
  EXPECT_DOUBLE_EQ(2.0 * g.carpet_half_width(), 9.6);    // 9 + 2 * 0.3
}

TEST(FieldGeometryPresets, DivisionB) {
  const FieldGeometry g = FieldGeometry::division_b();
  EXPECT_EQ(g.division, Division::kB);
  EXPECT_DOUBLE_EQ(g.field_length, 9.0);
  EXPECT_DOUBLE_EQ(g.field_width, 6.0);
  EXPECT_DOUBLE_EQ(g.boundary_width, 0.3);
  EXPECT_DOUBLE_EQ(g.boundary_width_goal_line, 0.3);
  EXPECT_DOUBLE_EQ(g.defense_area_depth, 1.0);
  EXPECT_DOUBLE_EQ(g.defense_area_width, 2.0);
  EXPECT_DOUBLE_EQ(g.goal_width, 1.0);
  EXPECT_DOUBLE_EQ(g.goal_center_to_penalty_mark, 6.0);
  EXPECT_EQ(g.max_robots_per_team, 6);
}

TEST(FieldGeometryPresets, SharedValuesAndForDivision) {
  for (const Division d : {Division::kA, Division::kB}) {
    const FieldGeometry g = FieldGeometry::for_division(d);
    EXPECT_EQ(g.division, d);
    EXPECT_DOUBLE_EQ(g.goal_depth, 0.18);
    EXPECT_DOUBLE_EQ(g.goal_wall_thickness, 0.02);
    EXPECT_DOUBLE_EQ(g.goal_height, 0.16);
    EXPECT_DOUBLE_EQ(g.line_thickness, 0.01);
    EXPECT_DOUBLE_EQ(g.center_circle_radius, 0.5);
    EXPECT_DOUBLE_EQ(g.ball_radius, 0.0215);
    EXPECT_DOUBLE_EQ(g.max_robot_radius, 0.09);
  }
  EXPECT_DOUBLE_EQ(FieldGeometry::for_division(Division::kA).field_length, 12.0);
  EXPECT_DOUBLE_EQ(FieldGeometry::for_division(Division::kB).field_length, 9.0);
}

TEST(FieldGeometryPoints, GoalCentreAndPenaltyMark) {
  const FieldGeometry a = FieldGeometry::division_a();
  EXPECT_EQ(a.goal_center(1), Vec2(6.0, 0.0));
  EXPECT_EQ(a.goal_center(-1), Vec2(-6.0, 0.0));
  // 8 m from the goal centre: 6 - 8 = -2, beyond the halfway line.
  EXPECT_EQ(a.penalty_mark(1), Vec2(-2.0, 0.0));
  const FieldGeometry b = FieldGeometry::division_b();
  EXPECT_EQ(b.penalty_mark(-1), Vec2(1.5, 0.0));  // -(4.5 - 6)
}

TEST(FieldGeometryAreas, InFieldIncludesTheLines) {
  const FieldGeometry g = FieldGeometry::division_b();  // half 4.5 x 3, lines 0.01
  EXPECT_TRUE(g.in_field({0.0, 0.0}));
  EXPECT_TRUE(g.in_field({4.5, 3.0}));    // the corner, on the line centres
  EXPECT_TRUE(g.in_field({4.504, 0.0}));  // on the goal line, near its outer edge (4.505)
  EXPECT_FALSE(g.in_field({4.506, 0.0}));
  EXPECT_FALSE(g.in_field({0.0, -3.006}));
  // Positive margin grows the field with rounded corners.
  EXPECT_TRUE(g.in_field({4.6, 0.0}, 0.1));
  EXPECT_TRUE(g.in_field({4.505 + 0.05, 3.005 + 0.08}, 0.1));   // hypot(0.05, 0.08) = 0.094
  EXPECT_FALSE(g.in_field({4.505 + 0.08, 3.005 + 0.08}, 0.1));  // corner is rounded
  // Negative margin shrinks it.
  EXPECT_TRUE(g.in_field({4.4, 0.0}, -0.1));
  EXPECT_FALSE(g.in_field({4.45, 0.0}, -0.1));
}

TEST(FieldGeometryAreas, DefenseArea) {
  const FieldGeometry g = FieldGeometry::division_b();  // 1.0 deep, 2.0 wide, goal line at 4.5
  EXPECT_TRUE(g.in_defense_area(1, {4.0, 0.0}));
  EXPECT_TRUE(g.in_defense_area(1, {3.5, 1.0}));    // stretch corner (line centres)
  EXPECT_TRUE(g.in_defense_area(1, {3.496, 0.0}));  // near the stretch's inner edge (3.495)
  EXPECT_FALSE(g.in_defense_area(1, {3.49, 0.0}));
  EXPECT_FALSE(g.in_defense_area(1, {4.0, 1.01}));
  EXPECT_FALSE(g.in_defense_area(-1, {4.0, 0.0}));  // other side
  EXPECT_TRUE(g.in_defense_area(-1, {-4.0, 0.5}));
  EXPECT_FALSE(g.in_defense_area(1, {4.6, 0.0}));  // behind the goal line
  // Rules: during STOP robots keep 0.2 from the opponent defense area.
  EXPECT_TRUE(g.in_defense_area(1, {3.3, 0.0}, 0.2));
  EXPECT_FALSE(g.in_defense_area(1, {3.28, 0.0}, 0.2));
  EXPECT_FALSE(g.in_defense_area(1, {3.495 - 0.15, 1.005 + 0.15}, 0.2));  // hypot = 0.212
  EXPECT_TRUE(g.in_defense_area(1, {3.495 - 0.11, 1.005 + 0.16}, 0.2));   // hypot = 0.194
  EXPECT_TRUE(g.in_defense_area(1, {4.0, 0.0}, -0.4));
  EXPECT_FALSE(g.in_defense_area(1, {3.7, 0.0}, -0.4));
}

TEST(FieldGeometryProblems, PresetsAreValid) {
  EXPECT_FALSE(field_geometry_problem(FieldGeometry::division_a()));
  EXPECT_FALSE(field_geometry_problem(FieldGeometry::division_b()));
  EXPECT_FALSE(field_geometry_problem(FieldGeometry{}));
}

TEST(FieldGeometryProblems, NameTheMember) {
  const auto problem_with = [](auto change) {
    FieldGeometry g = FieldGeometry::division_a();
    change(g);
    return field_geometry_problem(g);
  };
  auto p = problem_with([](FieldGeometry& g) { g.field_length = -12.0; });
  ASSERT_TRUE(p);
  EXPECT_EQ(p->field, "field_length");
  EXPECT_DOUBLE_EQ(p->value, -12.0);
  EXPECT_EQ(p->expected, "a length in [1, 50] m");

  p = problem_with([](FieldGeometry& g) { g.field_width = 9000.0; });  // millimetres as metres
  ASSERT_TRUE(p);
  EXPECT_EQ(p->field, "field_width");

  p = problem_with([](FieldGeometry& g) { g.goal_depth = 0.0; });
  ASSERT_TRUE(p);
  EXPECT_EQ(p->field, "goal_depth");

  p = problem_with([](FieldGeometry& g) { g.ball_radius = std::nan(""); });
  ASSERT_TRUE(p);
  EXPECT_EQ(p->field, "ball_radius");

  p = problem_with([](FieldGeometry& g) { g.defense_area_depth = 6.0; });  // half the field
  ASSERT_TRUE(p);
  EXPECT_EQ(p->field, "defense_area_depth");
  EXPECT_EQ(p->expected, "a length in (0, field_length / 2) m");

  p = problem_with([](FieldGeometry& g) { g.goal_width = 9.5; });
  ASSERT_TRUE(p);
  EXPECT_EQ(p->field, "goal_width");

  p = problem_with([](FieldGeometry& g) { g.boundary_width = -0.1; });
  ASSERT_TRUE(p);
  EXPECT_EQ(p->field, "boundary_width");
  EXPECT_FALSE(problem_with([](FieldGeometry& g) { g.boundary_width = 0.0; }));

  p = problem_with([](FieldGeometry& g) { g.max_robots_per_team = 17; });
  ASSERT_TRUE(p);
  EXPECT_EQ(p->field, "max_robots_per_team");
}

}  // namespace
}  // namespace susano
