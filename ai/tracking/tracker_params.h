// Every tuning parameter of the tracker in one place: the Kalman filters' noise, the gates that
// tell a ball from a false detection, chip detection, time-outs. Defaults with units and reasons.
#pragma once

#include "common/robot_specs.h"

namespace susano::ai {

/// One robot's filter: position, velocity and acceleration per axis under two white-jerk models
/// at once (steady and manoeuvring, interacting multiple models), heading with angular velocity
/// under a white angular-acceleration model. Noise densities tuned against the simulator under
/// `realistic` (tests/ai/tracking/tracker_measurement_test.cpp, docs/ai/tracker.md).
struct RobotFilterParams {
  /// [m] standard deviation of one camera's robot position per coordinate. ER-Force's
  /// `realistic` preset draws 1.3 mm; SSL-Vision on a real field reports 1-2 mm.
  double position_noise = 0.0015;
  /// [rad] standard deviation of one camera's robot heading (`realistic`: 0.01 rad).
  double orientation_noise = 0.01;
  /// [m^2/s^5] spectral density of the white jerk of the steady model: an onboard controller
  /// holds its acceleration (at a limit, or zero at cruise) for tenths of a second, so this
  /// model averages over many frames (0.02 m/s of velocity noise at cruise).
  double steady_jerk_noise = 0.5;
  /// [m^2/s^5] the same for the manoeuvring model: the controller steps its acceleration (from
  /// speeding up at 3 m/s^2 to braking at 6 m/s^2 within a step), and this model follows a step
  /// within a few frames.
  double manoeuvre_jerk_noise = 300.0;
  /// [1/s] prior rate at which a steady robot starts a manoeuvre. Robots in a match change
  /// their acceleration about twice a second, but the detections reveal a step within a few
  /// frames anyway; a lower prior keeps the steady model's estimate smoother (eq. (13) 0.3 s
  /// ahead of a cruising opponent: 20 mm RMS at 0.5/s, 42 mm at 2/s, with the same errors on
  /// manoeuvring robots).
  double manoeuvre_rate = 0.5;
  /// [1/s] rate at which a manoeuvre ends: it lasts a few frames (a step in the acceleration).
  double manoeuvre_end_rate = 10.0;
  /// [rad^2/s^3] spectral density of the white angular acceleration (turns of up to 50 rad/s^2).
  double angular_acceleration_noise = 200.0;
  /// [m/s] standard deviation of a new track's unknown velocity: the robots' top speed.
  double initial_velocity_std = 3.0;
  /// [m/s^2] standard deviation of a new track's unknown acceleration: the brake limit.
  double initial_acceleration_std = 6.0;
  /// [rad/s] standard deviation of a new track's unknown angular velocity.
  double initial_angular_velocity_std = 10.0;
  /// [m/s^2] standard deviation of the acceleration an onboard controller model predicts from
  /// a command (our robots): slip, wheel saturation, a push.
  double known_acceleration_std = 0.5;
  /// [s] the reported acceleration is the slope of the filtered velocity over this window: at
  /// least 0.1 s, because a raw second difference of 1.3 mm noise at 66.7 Hz is about 14 m/s^2
  /// (0.6 m of jitter in a TDP eq. (13) prediction 0.3 s ahead). 0.15 s: eq. (13) 0.3 s ahead
  /// of a cruising opponent jitters 20 mm RMS against 29 mm at 0.1 s, and misses a manoeuvring
  /// one by 1 mm more (130 mm, set by the robots' own changes of mind).
  double acceleration_window = 0.15;
  /// [m] a detection farther than this from the prediction is not this robot (a misread
  /// pattern, a reflection); a robot at 3 m/s moves 0.05 m per frame, so nothing real is lost.
  double gate_distance = 0.25;
  /// Consecutive detections (at distinct capture times) outside the gate after which the track
  /// restarts there: the robot was really moved (by hand, a card, the half-time side change).
  int outliers_to_restart = 3;
  /// [s] a robot unseen this long is dropped from the world state (taken off the field).
  double timeout = 0.5;
  /// [s] an unseen robot is extrapolated at most this far past its last detection, then held.
  double max_extrapolation = 0.1;
  /// Limits the reported acceleration is clamped to (speed-up along the motion, brake against
  /// it, speed-up across it, as an onboard controller limits it). Opponents' limits are not
  /// known: the specs' defaults stand in for both teams.
  RobotLimits limits;
};

/// The ball's filters on the ground and the choice among several ball tracks.
struct BallFilterParams {
  /// [m] standard deviation of one camera's ball position per coordinate (`realistic`: 1.4 mm).
  double position_noise = 0.0015;
  /// [m^2/s^3] spectral density of the white acceleration beyond the ball model's deceleration.
  /// Kicks and bounces start new tracks, so this only covers the model's errors: with the
  /// published model exact, 0.002 gives the smoothest estimate (1.7 mm, 0.02 m/s while rolling
  /// under `realistic`, 2.8 mm and 0.035 m/s with 0.05); 0.05 keeps 4 mm and 0.07 m/s when the
  /// published model is TIGERs' and the ball follows ER-Force's (rolling deceleration 0.26
  /// against 0.33 m/s^2), where 0.002 lags to 10 mm (tests/ai/tracking).
  double acceleration_noise = 0.05;
  /// [m/s] standard deviation of a new track's unknown velocity: a hard kick (6.5 m/s rules).
  double initial_velocity_std = 6.5;
  /// [m/s] no ball is faster (the rules' 6.5 m/s plus a margin): bounds how far a new ball
  /// track may be from the old one to count as the same ball kicked.
  double max_speed = 8.0;
  /// Mahalanobis distance (in standard deviations of the predicted detection) beyond which a
  /// detection does not belong to a track. 4 passes 99.97% of genuine detections.
  double gate_sigmas = 4.0;
  /// [m] the gate is at least this wide: room for model errors, but narrower than the 0.047 m
  /// between a ball at the dribbler and a false detection at the dribbler's corner.
  double gate_min = 0.015;
  /// [m] and at most this wide (a track whose velocity is still unknown).
  double gate_max = 0.5;
  /// Distinct capture times at which a new track must have been seen before it can become the
  /// ball: a false detection at a dribbler lasts one frame.
  int confirm_detections = 2;
  /// [s] the chosen ball may go unseen this long before a confirmed track that began where it
  /// was (a kick, a bounce) replaces it: a little more than one frame at 60-75 Hz.
  double switch_after = 0.025;
  /// [m] a new track that began within this distance (plus max_speed times the time the ball
  /// was unseen) of the chosen ball's prediction is the same ball after a kick or a bounce.
  double kick_origin_distance = 0.3;
  /// [m/s] a track that takes over the ball with a velocity this different was kicked (or hit
  /// something): it slides and may be a chip. Less is the same ball seen anew (a duplicate, a
  /// track that lost it for a frame). Well above a young track's velocity noise (0.13 m/s
  /// after two frames), well below a pass.
  double kick_speed_change = 0.5;
  /// [s] a track of something else (no kick from the ball) becomes the ball only once the
  /// ball has been unseen this long (it was picked up, or teleported for a placement).
  double lost_after = 0.5;
  /// [s] tracks other than the ball are dropped after this long unseen.
  double track_timeout = 0.2;
  /// [s] the ball counts as visible while seen within this time (or hidden at a robot).
  double visible_timeout = 0.5;
  /// [s] the ball unseen for longer than this, near a robot's front, is taken to be hidden by
  /// that robot (held at its dribbler, behind its body) and moves with it...
  double occlusion_after = 0.05;
  /// [m] ... when its centre was within this distance of the robot's hull.
  double occlusion_distance = 0.05;
  /// [s] ... for at most this long; afterwards it is no longer visible, unless the robot is ours
  /// and reports the ball on its dribbler.
  double max_occlusion = 1.0;
  /// [s] an unseen ball is extrapolated at most this far (with the ball model's deceleration).
  double max_extrapolation = 1.0;
};

/// Telling a chipped ball from a rolling one (a parabola in 3D seen through each camera's
/// projection, fitted by least squares) and following its hops.
struct ChipParams {
  /// Try the chip fit on tracks younger than this [s] (a chip is always a new track: it leaves
  /// the kicker faster than the old track's gate allows).
  double detection_window = 0.4;
  /// Detections (any camera) needed before a fit is trusted.
  int min_detections = 6;
  /// [s] and the time they must span.
  double min_duration = 0.06;
  /// [m/s] below this upward speed the ball is treated as rolling (a hop of 5 mm).
  double min_vz = 0.3;
  /// The fitted upward speed must exceed this many of its standard errors (the evidence test
  /// does the rest).
  double vz_significance = 3.0;
  /// The ground model (a straight path from the kick point, slowing down by at most the
  /// sliding deceleration) must leave a sum of squared residuals larger than the chip's by at
  /// least this many detection variances (with the start pinned, both have three free
  /// unknowns). In 96 straight
  /// kicks under `realistic`, 4 flags 52 ticks as flying, 9 none; 16 leaves a margin and
  /// delays the detection of a chip by about a frame.
  double evidence = 16.0;
  /// [m] a chip fit with a larger RMS residual is rejected (not a chip, or disturbed).
  double max_residual = 0.01;
  /// [m/s^2] the ground model may slow down by this much more than the model's sliding
  /// deceleration (the published model may be off).
  double ground_acceleration_tolerance = 0.5;
  /// [m] standard deviation of the kick point and of its height at a candidate kick time (the
  /// fits start at the old track, where the ball lay or rolled when it was kicked): the old
  /// estimate's error and the ball's lift off the dribbler. Half the spacing of the candidate
  /// times at the fastest speed is added.
  double kick_position_std = 0.005;
  double kick_height_std = 0.005;
  /// [m] and [m/s] prior standard deviations of a later hop's start and velocity around the
  /// ball model's prediction of the bounce (SSL_BallModelChipFixedLoss).
  double hop_position_std = 0.05;
  double hop_velocity_std = 0.5;
  /// [s] detections this close to a predicted touchdown belong to no hop's fit: the
  /// touchdown's time is known to about a frame, and a detection on the wrong side of it would
  /// bend the fit.
  double touchdown_margin = 0.03;
  /// [m^2/s^3] process noise of the ground filter of a kicked ball while it may still be a
  /// chip: the image of a chip seems to accelerate by up to |p - c| g / h + 2 v v_z / h (5 to
  /// 10 m/s^2) and the filter must follow it until the fit decides.
  double acceleration_noise = 10.0;
  /// [m] a detection farther than this from a flying ball's predicted image does not belong
  /// to it (the fit's prediction error is a few centimetres).
  double gate = 0.15;
};

/// Predicting our own robots over the vision delay with the commands we sent them.
struct CommandPredictionParams {
  /// Predict our robots with their commands (set_commands); off: extrapolate them like the
  /// opponent's.
  bool enabled = true;
  /// [s] from sending a command to the robot acting on it. Susano's lock-step match applies a
  /// command from the next physics step on; a real radio link adds a few milliseconds.
  double latency = 0.0;
  /// [s] integration step of the onboard controller model: the simulator's physics step.
  double step = 0.005;
  /// [s] a command older than this no longer drives the robot (its onboard controller brakes
  /// after the simulator's 0.1 s command timeout); the prediction falls back to extrapolation.
  double timeout = 0.1;
};

/// How capture times (t_capture, the vision's clock) relate to the observation's time.
struct ClockParams {
  /// [s] capture times within this of the observation time are taken to be on the same clock
  /// (Susano's lock-step match). Otherwise (a vision that stamps UNIX time) the offset between
  /// the clocks is estimated from t_sent, the latest possible send time of each frame.
  double same_clock_tolerance = 1.0;
};

/// Everything the tracker can be tuned by; the defaults are the measured choices.
struct TrackerParams {
  RobotFilterParams robot;
  BallFilterParams ball;
  ChipParams chip;
  CommandPredictionParams commands;
  ClockParams clock;
};

}  // namespace susano::ai
