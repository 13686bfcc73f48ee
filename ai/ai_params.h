// Every parameter of the Susano AI in one struct of structs (world model, navigation, roles,
// evaluation, plays, strategies), with the seed's values or Susano's documented choices as
// defaults; loadable from a protobuf text file (ai/ai_config.h).
#pragma once

#include "ai/ball_prediction.h"
#include "ai/evaluation/goalie_position.h"
#include "ai/evaluation/pass_sampler.h"
#include "ai/evaluation/shot.h"
#include "ai/navigation/motion_constraints.h"
#include "ai/navigation/navigator.h"
#include "ai/plays/dribble_play.h"
#include "ai/plays/kick_play.h"
#include "ai/plays/trap_play.h"
#include "ai/possession.h"
#include "ai/roles/role_assignment.h"
#include "ai/strategies/ball_in_play.h"
#include "ai/tactics/dribble_guard.h"
#include "ai/tracking/tracker_params.h"
#include "common/robot_specs.h"

namespace susano::ai {

/// Where the robots stand when they do not play the ball (formations of every strategy).
struct FormationParams {
  /// [m] from the ball's centre to a wall robot's centre, on the line from the ball to our goal,
  /// in STOP and their free kicks: the rules' 0.5 to the robot's side plus its radius and 0.1 m
  /// of room for tracking and control errors (Susano's choice).
  double wall_distance = 0.7;
  /// [m] between the two wall robots' centres across the line (two robot widths and a gap).
  double wall_spacing = 0.22;
  /// [m] defenders stand this far outside our defense area (its lines included), centre to edge:
  /// the robot's radius and 0.11 m against the multiple-defender foul (Susano's choice).
  double defender_area_margin = 0.2;
  /// [rad] between neighbouring defenders on their arc around our goal.
  double defender_spacing_angle = 0.35;
  /// [m] a supporter keeps this far from the ball along x while the ball is in play.
  double supporter_ball_gap = 1.0;
  /// [m] kept from the field lines by formation spots.
  double field_margin = 0.3;
  /// [m] supporters wait this far behind the line a kickoff (the centre line) or a penalty holds
  /// them behind.
  double kickoff_depth = 0.6;
  /// [m] robots at a penalty stand this much farther than the rules' 1 m behind the ball.
  double penalty_extra_distance = 0.35;
  /// [m] between robots waiting in a line (penalties, timeout).
  double line_spacing = 0.35;
  /// [m] the timeout parking line lies this far inside our touch line.
  double parking_margin = 0.35;
};

/// How the ball is played in RUNNING and at our set pieces.
struct AttackParams {
  /// A shot is taken when its rating (ai/evaluation shot rating) is at least this ...
  double min_shot_rating = 0.15;
  /// ... or when no pass rates at least this (then the shot at the widest open angle anyway).
  double min_pass_rating = 0.2;
  /// A pass replaces a shot when it rates this many times higher than the shot.
  double pass_over_shot = 2.0;
  /// [s] a kick decision (shot or pass, the aim) is kept at least this long, so the kicker does
  /// not start over every tick (Susano's choice: about the time to line up).
  double decision_hold = 0.6;
  /// [m] a new aim closer than this to the held one keeps the held decision.
  double aim_tolerance = 0.3;
  /// [m] the ball within this margin of a defense area is nobody's to take but our keeper's
  /// (ours) or nobody's (theirs): touching it there is a foul.
  double defense_area_margin = 0.25;
  /// [m] the ball this close to another robot's centre counts as touched by it (ends the
  /// double-touch ban on the kicker of a set piece): radius, ball radius, 2 cm.
  double touch_distance = 0.135;
  /// [m] an opponent's centre this close to the ball contests it: the robot at the ball pokes
  /// it on from where it stands (DrawBall) rather than walking round the opponent for a shot or
  /// a pass, which two robots at one ball keep each other from (Susano's choice).
  double contest_distance = 0.35;
  /// [m] and [m/s] the poke aims this far ahead, arriving there this fast.
  double poke_distance = 2.0;
  double poke_arrival_speed = 1.5;
  /// [m] robot side to ball kept by the kicker of our set piece until another robot touched the
  /// ball (rules 8.2 double touch): clear of its momentum after the kick (Susano's choice).
  double banned_ball_distance = 0.2;
  /// [m] and [s] a kick or a placement that has not moved the ball this far for this long has
  /// stalled (the play lost track of it) and starts over (Susano's choice: a kick is lined up
  /// in about a second).
  double stall_distance = 0.05;
  double stall_time = 3.0;
  /// [s] a pass counts as received or lost after this long at most.
  double pass_timeout = 3.0;
  /// [m/s] a ball slower than this has stopped (the seed's V_stop).
  double ball_stop_speed = 0.3;
};

/// The strategies' own parameters.
struct StrategyParams {
  FormationParams formation;
  AttackParams attack;
  BallInPlayParams ball_in_play;
  /// Defenders (besides the keeper) in RUNNING when the opponent or nobody has the ball, and
  /// when we have it (Division B has 6 robots: keeper, ball, 2 defenders, 2 supporters).
  int defenders_defending = 2;
  int defenders_attacking = 1;
  /// [m/s] top speed of every robot while the game is stopped or a set piece is prepared or
  /// taken (everything but RUNNING and HALT): the referee calls a crash faster than 1.5 m/s
  /// relative a foul of the faster robot (rules 8.4.2), and robots of both teams cross the field
  /// to their positions then. Susano's choice: the STOP speed.
  double set_piece_max_speed = 1.5;
  /// [s] one of our robots that vision has not seen for this long is no longer commanded (it
  /// was taken off the field): well above the 35 ms delay of `realistic` and a few missed
  /// frames (2 % each), well below the tracker's 0.5 s timeout.
  double robot_absent_after = 0.15;
};

/// The whole AI.
struct AiParams {
  RobotSpecs robot;  // our robots' specification (the motion limits plan every move)
  TrackerParams tracker;
  PossessionParams possession;
  BallPhaseEstimatorParams ball_phase;
  NavigationParams navigation;
  RuleDistances rules;
  RoleAssignmentParams roles;
  ShotParams shot;
  PassSamplerParams pass;
  GoalieParams goalie;
  KickPlayParams kick;
  TrapPlayParams trap;
  DribblePlayParams dribble;
  StrategyParams strategies;
  DribbleGuardParams dribble_guard;
};

}  // namespace susano::ai
