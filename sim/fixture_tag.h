// Every Box2D fixture carries a tag saying what it is, so that each pair of kinds gets its own
// contact parameters and so that touches can be attributed to a robot.
#pragma once

#include <cstdint>

#include <box2d/b2_fixture.h>

namespace susano::sim {

enum class FixtureKind : std::uint8_t {
  kBall,
  kRobotHull,   // the rounded part of a robot, as the ball sees it
  kRobotFront,  // the flat front (dribbler and kicker)
  kRobotBody,   // the robot's circle, as other robots and walls see it
  kWall,        // the field walls at the carpet edge
  kGoalSide,    // a goal's side wall
  kGoalBack,    // a goal's back wall
};

/// Collision categories: ball fixtures meet the robot hull and front, robot bodies meet each other;
/// both meet walls and goals.
namespace category {
inline constexpr std::uint16_t kBall = 1u << 0;
inline constexpr std::uint16_t kRobotBallShape = 1u << 1;  // hull and front
inline constexpr std::uint16_t kRobotBody = 1u << 2;
inline constexpr std::uint16_t kStatic = 1u << 3;  // walls and goals
}  // namespace category

/// The tag stored in a fixture's user data: its kind and, for robots, the robot's index in the
/// simulator's robot table.
struct FixtureTag {
  FixtureKind kind = FixtureKind::kWall;
  std::uint32_t robot_index = 0;

  std::uintptr_t encode() const {
    return (static_cast<std::uintptr_t>(robot_index) << 8) | static_cast<std::uintptr_t>(kind);
  }
  static FixtureTag decode(std::uintptr_t value) {
    return {static_cast<FixtureKind>(value & 0xffu), static_cast<std::uint32_t>(value >> 8)};
  }
  static FixtureTag of(const b2Fixture* fixture) {
    // b2Fixture::GetUserData has no const overload in Box2D 2.4.1.
    return decode(const_cast<b2Fixture*>(fixture)->GetUserData().pointer);
  }
};

}  // namespace susano::sim
