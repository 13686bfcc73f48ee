#include "sim/robot_body.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <box2d/b2_body.h>
#include <box2d/b2_circle_shape.h>
#include <box2d/b2_fixture.h>
#include <box2d/b2_polygon_shape.h>

#include "sim/fixture_tag.h"
#include "sim/units.h"

namespace susano::sim {

namespace {

// The rounded hull is split into this many fan polygons around the centre, each with at most
// b2_maxPolygonVertices - 1 points on the arc.
constexpr int kHullPieces = kBallHullFixtures - 1;
constexpr int kArcPointsPerPiece = b2_maxPolygonVertices - 1;

b2Fixture* add_polygon(b2Body* body, const b2Vec2* points, int count, FixtureKind kind,
                       std::uint32_t robot_index) {
  b2PolygonShape shape;
  shape.Set(points, count);
  b2FixtureDef def;
  def.shape = &shape;
  def.density = 0.0f;  // the circle carries the mass
  def.friction = 0.0f;
  def.restitution = 0.0f;
  def.filter.categoryBits = category::kRobotBallShape;
  def.filter.maskBits = category::kBall;
  def.userData.pointer = FixtureTag{kind, robot_index}.encode();
  return body->CreateFixture(&def);
}

}  // namespace

b2Body* create_robot_body(b2World& world, const RobotSpecs& specs, std::uint32_t robot_index,
                          const b2Vec2& position_b2, float orientation) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = position_b2;
  def.angle = orientation;
  def.allowSleep = false;
  // Continuous collision between robots: without it two robots closing at 5 m/s would overlap by
  // up to one step's travel (2.5 cm) before the solver separates them.
  def.bullet = true;
  b2Body* body = world.CreateBody(&def);

  // Circle for robots and walls; carries the whole mass.
  b2CircleShape circle;
  circle.m_radius = to_b2(specs.radius);
  b2FixtureDef circle_def;
  circle_def.shape = &circle;
  circle_def.density = density_for(specs.mass, std::numbers::pi * specs.radius * specs.radius);
  circle_def.friction = 0.0f;
  circle_def.restitution = 0.0f;
  circle_def.filter.categoryBits = category::kRobotBody;
  circle_def.filter.maskBits = category::kRobotBody | category::kStatic;
  circle_def.userData.pointer = FixtureTag{FixtureKind::kRobotBody, robot_index}.encode();
  body->CreateFixture(&circle_def);
  return body;
}

BallHull add_ball_hull(b2Body* body, const RobotSpecs& specs, std::uint32_t robot_index) {
  BallHull hull{};
  // Polygons carry a skin of b2_polygonRadius; pull the vertices in so that the surface the
  // ball meets lies at the specified radius and front distance. The inscribed arc is at most
  // r (1 - cos(step / 2)) inside the circle, so put the vertices half a skin in.
  const float skin = b2_polygonRadius;
  const float radius = to_b2(specs.radius) - 0.5f * skin;
  const float front = to_b2(specs.center_to_dribbler) - skin;
  const double half_front_angle =
      std::acos(std::clamp(specs.center_to_dribbler / specs.radius, -1.0, 1.0));
  const float half_width = std::sqrt(radius * radius - front * front);

  // Flat front: a triangle from the centre to the front edge.
  const b2Vec2 front_triangle[3] = {b2Vec2(0.0f, 0.0f), b2Vec2(front, -half_width),
                                    b2Vec2(front, half_width)};
  hull[0] = add_polygon(body, front_triangle, 3, FixtureKind::kRobotFront, robot_index);

  // Rounded hull: fans from the front's left corner around the back to its right corner.
  const double arc_start = half_front_angle;
  const double arc_span = 2.0 * std::numbers::pi - 2.0 * half_front_angle;
  const int segments = kHullPieces * (kArcPointsPerPiece - 1);
  for (int piece = 0; piece < kHullPieces; ++piece) {
    b2Vec2 points[b2_maxPolygonVertices];
    points[0] = b2Vec2(0.0f, 0.0f);
    for (int k = 0; k < kArcPointsPerPiece; ++k) {
      const int segment = piece * (kArcPointsPerPiece - 1) + k;
      const double angle = arc_start + arc_span * segment / segments;
      points[k + 1] = b2Vec2(radius * static_cast<float>(std::cos(angle)),
                             radius * static_cast<float>(std::sin(angle)));
    }
    // The first and last arc points meet the flat front exactly.
    if (piece == 0) points[1] = b2Vec2(front, half_width);
    if (piece == kHullPieces - 1) points[kArcPointsPerPiece] = b2Vec2(front, -half_width);
    hull[piece + 1] =
        add_polygon(body, points, kArcPointsPerPiece + 1, FixtureKind::kRobotHull, robot_index);
  }
  return hull;
}

void remove_ball_hull(b2Body* body, BallHull& hull) {
  for (b2Fixture*& fixture : hull) {
    if (fixture != nullptr) body->DestroyFixture(fixture);
    fixture = nullptr;
  }
}

}  // namespace susano::sim
