// The AI's picture of the world, in the team frame: our goal is at -x, the opponent's at +x, so
// no AI code asks which side it plays on. Built once per tick from observations by the tracker.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "common/ball_model.h"
#include "common/field_geometry.h"
#include "common/geometry.h"
#include "common/ids.h"
#include "common/referee_situation.h"

namespace susano::ai {

/// The ball as the tracker estimates it (team frame), predicted to the observation's time.
struct TrackedBall {
  Vec2 position = Vec2::Zero();  // [m] on the ground: the point below the ball when it flies
  Vec2 velocity = Vec2::Zero();  // [m/s] horizontal
  double z = 0.0;                // [m] height of the lowest point (0 on the ground)
  double vz = 0.0;               // [m/s] upward speed (0 on the ground)
  /// In the air after a chip: `position` is the point below it (not where a camera sees it),
  /// and it comes down at `landing_point` at `landing_time`.
  bool flying = false;
  Vec2 landing_point = Vec2::Zero();  // [m] valid while flying
  double landing_time = 0.0;          // [s] observation time, valid while flying
  /// Not seen, but taken to be hidden by a robot (at its dribbler, behind it): it moves with it.
  bool occluded = false;
  bool visible = false;    // seen within the tracker's timeout (or hidden by a robot a short time)
  double last_seen = 0.0;  // [s] observation time of the capture of the last detection used
};

/// One robot as the tracker estimates it (team frame).
struct TrackedRobot {
  std::uint32_t id = 0;
  bool ours = false;
  Vec2 position = Vec2::Zero();      // [m]
  Vec2 velocity = Vec2::Zero();      // [m/s]
  Vec2 acceleration = Vec2::Zero();  // [m/s^2] (TDP eq. (13) needs it)
  double orientation = 0.0;          // [rad]
  double angular_velocity = 0.0;     // [rad/s]
  double last_seen = 0.0;            // [s] observation time of the capture of the last detection
};

/// Everything a strategy needs for one tick. Robots are ordered by id.
struct WorldState {
  double time = 0.0;  // [s] of the observation
  TeamColor own_color = TeamColor::kBlue;
  FieldGeometry field;             // from the geometry packet, else the Division B preset
  BallModelParams ball_model;      // from the geometry packet's models, else erforce_field
  bool geometry_received = false;  // field and ball model come from a geometry packet
  TrackedBall ball;
  std::vector<TrackedRobot> ours;
  std::vector<TrackedRobot> theirs;
  GameSituation situation = GameSituation::kHalt;
  std::uint32_t our_keeper = 0;
  std::uint32_t their_keeper = 0;
  std::optional<Vec2> designated_position;  // [m] team frame, during ball placement
  /// The referee's next command is our free kick (then robots need only 0.05 m from a placed
  /// ball instead of 0.5 m, rules 5.2).
  bool our_free_kick_next = false;

  /// Our goal centre (-x) and the opponent's (+x).
  Vec2 own_goal() const { return field.goal_center(-1); }
  Vec2 opponent_goal() const { return field.goal_center(1); }
};

}  // namespace susano::ai
