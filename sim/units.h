// Conversion between SI units (used everywhere in Susano) and Box2D's internal units.
// The Box2D world is scaled by 10 units per metre: the packaged library's linear slop of 0.005
// units becomes 0.5 mm instead of 5 mm (a quarter of the ball's radius), and the per-step
// translation limit of 2 units still allows 40 m/s at 5 ms (PHYSICS.md section 9).
#pragma once

#include <box2d/b2_math.h>

#include "common/geometry.h"

namespace susano::sim {

inline constexpr double kBox2dUnitsPerMetre = 10.0;

/// Box2D length units of a length [m].
constexpr float to_b2(double metres) {
  return static_cast<float>(metres * kBox2dUnitsPerMetre);
}
inline b2Vec2 to_b2(const Vec2& v) {
  return {to_b2(v.x()), to_b2(v.y())};
}

/// Metres (or m/s) of a Box2D length (or velocity).
constexpr double from_b2(float units) {
  return static_cast<double>(units) / kBox2dUnitsPerMetre;
}
inline Vec2 from_b2(const b2Vec2& v) {
  return {from_b2(v.x), from_b2(v.y)};
}

/// Box2D force units of a force [N], masses kept in kg: 1 N = 10 kg unit/s^2.
constexpr float force_to_b2(double newtons) {
  return static_cast<float>(newtons * kBox2dUnitsPerMetre);
}
inline b2Vec2 force_to_b2(const Vec2& f) {
  return {force_to_b2(f.x()), force_to_b2(f.y())};
}

/// Box2D torque units of a torque [N m]: lengths scale twice.
constexpr float torque_to_b2(double newton_metres) {
  return static_cast<float>(newton_metres * kBox2dUnitsPerMetre * kBox2dUnitsPerMetre);
}

/// Box2D density [kg per unit^2] that gives `mass` [kg] to a shape of `area` [m^2].
constexpr float density_for(double mass, double area) {
  return static_cast<float>(mass / (area * kBox2dUnitsPerMetre * kBox2dUnitsPerMetre));
}

}  // namespace susano::sim
