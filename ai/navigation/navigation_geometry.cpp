// Rectangles of the field in the team frame, and the signed distance of a circle.
#include "ai/navigation/navigation_geometry.h"

#include <algorithm>
#include <cmath>

namespace susano::ai {

AxisRectangle defense_area(const FieldGeometry& field, int side) {
  // Lines belong to the area: its rectangle reaches their outer edges.
  const double half_line = field.line_thickness / 2.0;
  const double goal_side = field.half_length() + half_line;
  const double field_side = field.half_length() - field.defense_area_depth - half_line;
  const double hw = field.defense_area_width / 2.0 + half_line;
  if (side < 0) return {Vec2(-goal_side, -hw), Vec2(-field_side, hw)};
  return {Vec2(field_side, -hw), Vec2(goal_side, hw)};
}

AxisRectangle field_area(const FieldGeometry& field) {
  const double hl = field.half_length() + field.line_thickness / 2.0;
  const double hw = field.half_width() + field.line_thickness / 2.0;
  return {Vec2(-hl, -hw), Vec2(hl, hw)};
}

AxisRectangle carpet_area(const FieldGeometry& field) {
  const double hl = field.carpet_half_length();
  const double hw = field.carpet_half_width();
  return {Vec2(-hl, -hw), Vec2(hl, hw)};
}

AxisRectangle goal_area(const FieldGeometry& field, int side) {
  const double inner = field.half_length();
  const double outer = inner + field.goal_depth + field.goal_wall_thickness;
  const double hw = field.goal_width / 2.0 + field.goal_wall_thickness;
  if (side < 0) return {Vec2(-outer, -hw), Vec2(-inner, hw)};
  return {Vec2(inner, -hw), Vec2(outer, hw)};
}

double signed_distance(const Circle& circle, const Vec2& p) {
  return (p - circle.center).norm() - circle.radius;
}

}  // namespace susano::ai
