// The Box2D shape of an SSL robot: a circle of the robot's radius for robot-robot and wall
// contacts, and for the ball a hull with a flat front at center_to_dribbler, built from several
// convex fixtures because Box2D 2.4 polygons have at most 8 vertices.
#pragma once

#include <array>
#include <cstdint>

#include <box2d/b2_world.h>

#include "common/robot_specs.h"

namespace susano::sim {

/// Creates a dynamic robot body at `position_b2` (Box2D units) with heading `orientation` [rad],
/// with its circle only; the fixture is tagged with `robot_index`. Mass and rotational inertia
/// follow the specs (a solid disc).
b2Body* create_robot_body(b2World& world, const RobotSpecs& specs, std::uint32_t robot_index,
                          const b2Vec2& position_b2, float orientation);

/// The fixtures that the ball meets: the flat front and the rounded hull.
inline constexpr int kBallHullFixtures = 4;
using BallHull = std::array<b2Fixture*, kBallHullFixtures>;

/// Adds the ball-facing hull to a robot body (massless fixtures, tagged with `robot_index`).
BallHull add_ball_hull(b2Body* body, const RobotSpecs& specs, std::uint32_t robot_index);
/// Removes a hull made by add_ball_hull.
void remove_ball_hull(b2Body* body, BallHull& hull);

}  // namespace susano::sim
