// The man-to-man marking position, TDP eq. (9)-(12), with its edges clamped: the polar angle,
// the radius inside our defense area, and the field.
#include "ai/man_to_man.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ai/linear_prediction.h"

namespace susano::ai {

GoalPolar to_goal_polar(const Vec2& p, const Vec2& goal_center) {
  const Vec2 d = p - goal_center;
  return {d.norm(), angle_of(d)};  // TDP eq. (9)
}

Vec2 from_goal_polar(const GoalPolar& polar, const Vec2& goal_center) {
  return goal_center + polar.r * unit_vector(polar.theta);
}

double defense_area_exit_radius(const FieldGeometry& field, double theta, double margin) {
  // Our defense area with its lines (FieldGeometry::in_defense_area), relative to our goal
  // centre G, grown by `margin` with rounded corners. G is inside it, so a ray from G leaves it
  // once.
  const Rect area = field.defense_area_with_lines(-1);
  const double depth = area.max.x() - field.goal_center(-1).x();  // to the stretch's outer edge
  const double half_width = area.max.y();
  const double m = std::max(margin, 0.0);
  const Vec2 u = unit_vector(theta);
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  const double t_x = u.x() > 0.0 ? (depth + m) / u.x() : kInfinity;
  const double t_y = u.y() != 0.0 ? (half_width + m) / std::abs(u.y()) : kInfinity;
  const double t_box = std::min(t_x, t_y);  // exit of the grown box with square corners
  const Vec2 q = t_box * u;
  if (m > 0.0 && q.x() > depth && std::abs(q.y()) > half_width) {
    // The box's exit is in a corner square: the rounded area ends on the corner's circle. The
    // ray enters that square inside the circle, so it has a far intersection.
    const Circle corner{Vec2(depth, std::copysign(half_width, u.y())), m};
    const Intersections hits = line_circle_intersections(Vec2::Zero(), u, corner);
    if (!hits.empty()) return std::max(0.0, hits[hits.size() - 1].dot(u));
  }
  return t_box;
}

MarkerPosition marker_position(const Vec2& opponent, const FieldGeometry& field,
                               const ManToManParams& params) {
  const Vec2 goal = field.goal_center(-1);
  MarkerPosition m;
  m.opponent = to_goal_polar(opponent, goal);                     // TDP eq. (9)
  m.x_opponent = m.opponent.r * std::cos(m.opponent.theta);       // TDP eq. (10)
  m.delta_r = std::max(0.0, params.k * m.x_opponent + params.l);  // TDP eq. (11)
  m.formula = {m.opponent.r - m.delta_r, m.opponent.theta};       // TDP eq. (12)

  // Edges: the angle (in front of our goal line), a negative radius, the defense area.
  const double max_angle = std::clamp(params.max_polar_angle, 0.0, kPi / 2.0);
  GoalPolar p = m.formula;
  if (std::abs(p.theta) > max_angle) {
    p.theta = std::copysign(max_angle, p.theta);
    m.angle_clamped = true;
  }
  if (p.r < 0.0) {
    p.r = 0.0;
    m.inside_goal_centre = true;
  }
  const double exit = defense_area_exit_radius(field, p.theta, params.defense_area_margin);
  if (p.r < exit) {
    p.r = exit;
    m.defense_area_clamped = true;
  }
  m.clamped = p;

  // The field: clamp the coordinates to the field lines' outer edges grown by field_margin.
  const Vec2 raw = from_goal_polar(p, goal);
  m.position = field.field_with_lines().clamp_inside(raw, -params.field_margin);
  m.field_clamped = m.position != raw;
  return m;
}

MarkerPosition marker_position_for(const TrackedRobot& opponent, const WorldState& world,
                                   const ManToManParams& params) {
  return marker_position(predict_position(opponent, params.prediction_time), world.field,
                         params);  // TDP eq. (13), then (9)-(12)
}

}  // namespace susano::ai
