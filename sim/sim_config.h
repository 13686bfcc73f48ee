// Everything that defines a simulated world: geometry, ball model, robot specs, contact and
// actuator parameters, and the time step. Defaults are documented with their sources; nothing
// else in sim/ hard-codes a physical number.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "common/ball_model.h"
#include "common/field_geometry.h"
#include "common/ids.h"
#include "common/robot_specs.h"
#include "sim/dribbler.h"
#include "sim/kicker.h"

namespace susano::sim {

/// Restitution and friction for each pair of fixture kinds (PHYSICS.md section 5).
struct ContactParams {
  double ball_robot_restitution = 0.5;  // hull; TIGERs 0.5, ER-Force 0.6
  double ball_robot_friction = 0.22;    // ER-Force
  /// The flat front without the dribbler: a low bounce (TIGERs absorb it entirely).
  double ball_front_restitution = 0.2;
  /// The flat front with the dribbler turning absorbs the ball's relative speed (receiving).
  double ball_front_restitution_dribbling = 0.0;
  double ball_front_friction = 0.22;
  double ball_wall_restitution = 0.3;  // ER-Force walls
  double ball_wall_friction = 0.2;
  double ball_goal_restitution = 0.3;       // goal side walls, as the field walls
  double ball_goal_back_restitution = 0.1;  // foam on the goal's back wall (ER-Force)
  double ball_goal_friction = 0.2;
  double robot_robot_restitution = 0.0;  // robots do not bounce off each other
  double robot_robot_friction = 0.3;
  double robot_wall_restitution = 0.0;
  double robot_wall_friction = 0.3;
  /// Impacts slower than this still bounce (Box2D's default of 1 unit/s would be 0.1 m/s).
  double restitution_threshold = 0.01;  // [m/s]
};

/// The onboard controller.
struct DriveParams {
  /// A robot with no new command for this long brakes to a stop (standby) [s].
  double command_timeout = 0.1;
  /// Distance from the centre to the wheels' contact points [m], for wheel velocity commands
  /// (ER-Force gen 2020 about 0.08).
  double wheel_distance = 0.08;
};

struct SimConfig {
  FieldGeometry geometry = FieldGeometry::division_b();
  BallModelParams ball_model = ball_presets::erforce_field();
  /// Specs per team, indexed by static_cast<int>(TeamColor).
  std::array<RobotSpecs, 2> robot_specs{};
  ContactParams contacts;
  KickerParams kicker;
  DribblerParams dribbler;
  DriveParams drive;
  double ball_mass = 0.046;     // [kg] (rules)
  double ball_radius = 0.0215;  // [m] (rules)
  double dt = 0.005;            // [s] physics step (200 Hz, as ER-Force)
  int velocity_iterations = 8;  // Box2D solver iterations (Thunderbots' values)
  int position_iterations = 3;

  const RobotSpecs& specs(TeamColor team) const { return robot_specs[static_cast<int>(team)]; }
  RobotSpecs& specs(TeamColor team) { return robot_specs[static_cast<int>(team)]; }

  /// A configuration for a division with its geometry preset.
  static SimConfig for_division(Division division);

  /// Describes the first invalid parameter ("dt must be positive and finite, got -1"), or nullopt.
  std::optional<std::string> validate() const;
};

}  // namespace susano::sim
