#include "sim/field_bodies.h"

#include <box2d/b2_body.h>
#include <box2d/b2_fixture.h>
#include <box2d/b2_polygon_shape.h>

#include "sim/fixture_tag.h"
#include "sim/units.h"

namespace susano::sim {

namespace {

// Thickness of the field walls beyond the carpet edge [m]: thick enough that nothing tunnels.
constexpr double kFieldWallThickness = 0.2;

// An axis-aligned box given by its corners [m].
void add_box(b2Body* body, double x0, double y0, double x1, double y1, FixtureKind kind) {
  b2PolygonShape shape;
  const double hx = (x1 - x0) / 2.0, hy = (y1 - y0) / 2.0;
  shape.SetAsBox(to_b2(hx), to_b2(hy), b2Vec2(to_b2(x0 + hx), to_b2(y0 + hy)), 0.0f);
  b2FixtureDef def;
  def.shape = &shape;
  def.friction = 0.0f;  // per-pair values are set by the contact router
  def.restitution = 0.0f;
  def.filter.categoryBits = category::kStatic;
  def.filter.maskBits = category::kBall | category::kRobotBody;
  def.userData.pointer = FixtureTag{kind, 0}.encode();
  body->CreateFixture(&def);
}

}  // namespace

b2Body* create_field_bodies(b2World& world, const FieldGeometry& g) {
  b2BodyDef def;
  def.type = b2_staticBody;
  b2Body* body = world.CreateBody(&def);

  // Walls just outside the carpet.
  const double hx = g.carpet_half_length(), hy = g.carpet_half_width();
  const double t = kFieldWallThickness;
  add_box(body, -hx - t, hy, hx + t, hy + t, FixtureKind::kWall);
  add_box(body, -hx - t, -hy - t, hx + t, -hy, FixtureKind::kWall);
  add_box(body, hx, -hy, hx + t, hy, FixtureKind::kWall);
  add_box(body, -hx - t, -hy, -hx, hy, FixtureKind::kWall);

  // Goals: the inner faces of the side walls are at +-goal_width/2, the inner face of the back
  // wall at goal_depth behind the goal line.
  const double wt = g.goal_wall_thickness;
  const double half_goal = g.goal_width / 2.0;
  for (int sign : {-1, 1}) {
    const double line = sign * g.half_length();
    const double back_inner = sign * (g.half_length() + g.goal_depth);
    const double back_outer = sign * (g.half_length() + g.goal_depth + wt);
    const double x_near = std::min(line, back_outer), x_far = std::max(line, back_outer);
    add_box(body, x_near, half_goal, x_far, half_goal + wt, FixtureKind::kGoalSide);
    add_box(body, x_near, -half_goal - wt, x_far, -half_goal, FixtureKind::kGoalSide);
    add_box(body, std::min(back_inner, back_outer), -half_goal - wt,
            std::max(back_inner, back_outer), half_goal + wt, FixtureKind::kGoalBack);
  }
  return body;
}

}  // namespace susano::sim
