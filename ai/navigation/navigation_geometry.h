// The field's areas as navigation sees them (team frame: our goal at -x), and the distance
// functions of the shapes it keeps robots out of. All field shapes navigation uses are built
// here, so that they can follow common/field_geometry when it gains shape types.
#pragma once

#include <algorithm>
#include <cmath>

#include "common/field_geometry.h"
#include "common/geometry.h"

namespace susano::ai {

/// An axis-aligned rectangle [m].
struct AxisRectangle {
  Vec2 min = Vec2::Zero();  // [m] lower left corner
  Vec2 max = Vec2::Zero();  // [m] upper right corner

  // Inline: the path checks call these millions of times a minute.
  /// Signed distance [m] from `p` to the rectangle: negative inside (minus the distance to the
  /// nearest side), positive outside (Euclidean to the nearest point).
  double signed_distance(const Vec2& p) const {
    const double dx = std::max(min.x() - p.x(), p.x() - max.x());
    const double dy = std::max(min.y() - p.y(), p.y() - max.y());
    if (dx <= 0.0 && dy <= 0.0) return std::max(dx, dy);
    const double ox = std::max(dx, 0.0);
    const double oy = std::max(dy, 0.0);
    return std::sqrt(ox * ox + oy * oy);  // not std::hypot: far from overflow, and cheaper
  }
  /// The rectangle grown by `margin` [m] on every side (shrunk for a negative margin).
  AxisRectangle grown(double margin) const {
    return {min - Vec2(margin, margin), max + Vec2(margin, margin)};
  }
  /// True when `p` lies inside or on the boundary.
  bool contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
};

/// The defense area on the side of `side` (< 0: ours at -x, >= 0: the opponent's at +x),
/// from the goal line to the penalty stretch, its lines included (as
/// FieldGeometry::in_defense_area), in the team frame.
AxisRectangle defense_area(const FieldGeometry& field, int side);
/// The field inside its lines' outer edges (as FieldGeometry::in_field).
AxisRectangle field_area(const FieldGeometry& field);
/// The carpet inside the walls: the field and its boundary.
AxisRectangle carpet_area(const FieldGeometry& field);

/// The goal on the side of `side` (< 0: ours) with its walls, behind the goal line.
AxisRectangle goal_area(const FieldGeometry& field, int side);

/// Signed distance [m] from `p` to the circle's disc: negative inside.
double signed_distance(const Circle& circle, const Vec2& p);

}  // namespace susano::ai
