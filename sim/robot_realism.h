// How far the simulated robots depart from ideal ones: kicker noise, the dribbler's envelope and
// the drive's response (docs/realism.md). The defaults are the ideal robots of the `none` preset.
#pragma once

namespace susano::sim {

/// Realism of the robots themselves. Every random effect draws from its own seeded stream, so
/// turning one on leaves the draws of the others unchanged.
struct RobotRealism {
  /// [m/s] absolute part of the kick speed's standard deviation.
  double kick_speed_noise = 0.0;
  /// [fraction of the kick speed] relative part of the kick speed's standard deviation; the two
  /// parts add as independent errors: sigma = sqrt(absolute^2 + (relative * speed)^2).
  double kick_speed_noise_relative = 0.0;
  /// [rad] standard deviation of a kick's direction about the robot's heading.
  double kick_direction_noise = 0.0;
  /// [rad] standard deviation of a chip kick's angle above the ground.
  double chip_angle_noise = 0.0;
  /// ER-Force's simulate_dribbling: true, the dribbler holds the ball with a bounded force (below);
  /// false, it holds the ball perfectly, as a joint would, up to a large force that still lets
  /// another robot take the ball away.
  bool simulate_dribbling = true;
  /// True: the bounded dribbler follows the robot specs' envelope (pull limit, friction cone, a
  /// fast ball bouncing off the roller). False: one grip force in every direction but into the
  /// robot (DribblerParams::grip_force), the ideal model of the `none` preset.
  bool dribbler_envelope = false;
  /// [fraction] standard deviation of the pull limit, drawn anew each time a robot captures the
  /// ball (grip varies with the contact point and wear), so that the limit is not a sharp,
  /// repeatable threshold.
  double dribbler_pull_noise = 0.0;
  /// True: the wheels follow the onboard controller's velocity with the first-order lag of the
  /// specs' drive_time_constant.
  bool drive_response = false;
  /// True: the onboard controller limits the jerk of its velocity setpoint to the specs' jerk
  /// limits.
  bool jerk_limit = false;
};

}  // namespace susano::sim
