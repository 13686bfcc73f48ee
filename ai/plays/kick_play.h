// The seed's Pass_kick and Shoot_kick plays (TDP Table 3): get behind the ball (a resting or
// slowly rolling one), turn to the aim, and kick it so that it arrives at the aim at the speed
// asked (a pass the receiver can trap) or as fast as allowed (a shot); chipped over an obstacle
// when asked. Stateful over ticks (approach, align, strike), so one object per robot.
#pragma once

#include "ai/plays/play_command.h"
#include "ai/plays/play_context.h"
#include "common/ball_model.h"

namespace susano::ai {

/// What to do with the ball.
struct KickGoal {
  Vec2 aim = Vec2::Zero();  // [m] team frame: the receiver's point, or the point in the goal
  /// [m/s] the ball's speed when it reaches `aim` (a pass: slow enough to trap); ignored for a
  /// shot, which is kicked at `shot_speed`.
  double arrival_speed = 0.0;
  bool shot = false;  // Shoot_kick: at shot_speed, arrival_speed ignored
  bool chip = false;  // chip instead of a straight kick (over a robot on the line)
  /// [m] for a chip: how far from the ball it first lands (0: at the aim).
  double chip_distance = 0.0;
};

/// Tunable parameters of the kick (defaults are Susano's choices, documented with them).
struct KickPlayParams {
  /// [m/s] the ball's speed off the kicker, the robot's own included: below the rules' 6.5
  /// by two of the realistic kicker's standard deviations (0.1 m/s + 8%: 0.45 m/s at 5.5).
  double shot_speed = 5.5;
  double min_pass_speed = 1.0;      // [m/s] a pass slower than this dies on the carpet
  double approach_distance = 0.12;  // [m] ball centre to robot front while lining up
  /// [rad] heading error at which the strike starts: the kick leaves along the heading, so
  /// this is an aiming error (0.02 rad is 12 cm at 6 m, below the kicker's own 0.035 rad).
  double aim_tolerance = 0.02;
  double lateral_tolerance = 0.01;      // [m] of the ball from the kick line at the strike
  double strike_speed = 0.5;            // [m/s] towards the ball during the strike
  double max_ball_speed_to_kick = 0.5;  // [m/s] a faster ball is received first (TrapPlay)
  /// [degree] above the ground for a chip: 45 flies furthest for a given speed (TIGERs' chip
  /// plate is fixed at 45).
  double chip_angle = 45.0;
  /// [m/s] a chip's 3D speed off the kicker, the robot's own velocity included, at most this:
  /// the rules' 6.5 less 3.5 of the realistic kicker's standard deviations at 5 m/s (0.41 m/s;
  /// a keeper striking at 0.9 m/s with the kicker's full 5 m/s was booked twice in a match).
  double max_chip_ball_speed = 5.0;
  /// [m] beyond the hold point that the strike aims the robot's centre at: the front meets the
  /// ball on the way, at strike_speed, with the kicker armed.
  double strike_depth = 0.05;
  /// [m/s] the ball moving along the kick line faster than this, and away from the front by
  /// more than kick_separation_speed, is the kick: well above the strike's own push (the
  /// front's speed), below any pass (min_pass_speed). The tracker sees a kick's speed a few
  /// ticks late, so the separation asked for is small.
  double kick_detection_speed = 0.8;
  double kick_separation_speed = 0.3;
  /// [s] after the strike ends (the ball left the front, the tracker still catching up) a ball
  /// moving away along the kick line faster than kick_detection_speed still counts as kicked.
  double kick_detection_window = 0.3;
  /// The strike is abandoned (back to lining up) when the heading or the ball's offset from the
  /// kick line grows beyond this multiple of aim_tolerance / lateral_tolerance.
  double abort_factor = 3.0;
  /// [m] ... except when the front is closer to the ball than this: then it kicks.
  double strike_commit_distance = 0.04;
  /// [m] from the behind point within which the robot counts as there (lined up, turning) ...
  double behind_tolerance = 0.04;
  /// [m] ... or farther back than it by up to this, on the kick line: the strike drives in from
  /// there as well, and a robot that the navigation stops a few centimetres short (under
  /// `realistic` the ball and the robot are seen with different 2 cm offsets) still kicks.
  double behind_back_tolerance = 0.1;
  /// [m/s] an average approach speed, to predict where a rolling ball will be when the robot
  /// gets behind it.
  double approach_speed = 1.5;
  /// [m/s] and [rad/s] the strike starts only from (nearly) rest behind the ball: the kicker
  /// adds the robot's velocity to the ball's, so a robot still sliding sideways onto the line
  /// sends the ball off it (0.1 m/s across a 3 m/s kick is 0.03 rad).
  double strike_start_speed = 0.15;
  double strike_start_angular_speed = 0.3;
  double max_lead_time = 1.0;  // [s] cap of that prediction
};

/// Pass_kick / Shoot_kick for one robot.
class KickPlay {
 public:
  explicit KickPlay(KickPlayParams params = {}) : params_(params) {}

  /// This tick's command; status() says whether the ball has left (kDone) or the play cannot
  /// kick now (kFailed: the ball is moving fast, flying, or gone).
  PlayCommand update(const PlayContext& context, const KickGoal& goal);
  PlayStatus status() const { return status_; }
  /// Start over (a new goal or a new robot).
  void reset();
  const KickPlayParams& params() const { return params_; }
  /// True while the play strikes (the kicker armed, the robot going for the ball).
  bool striking() const { return phase_ == Phase::kStrike; }
  /// [m/s] the kick speed commanded last (0 before the strike), for tests and annotations.
  double last_kick_speed() const { return last_kick_speed_; }
  /// [s] world time at which the kick was seen (valid when status() is kDone).
  double kick_time() const { return kick_time_; }

 private:
  enum class Phase { kApproach, kStrike, kDone };
  /// The kick speed [m/s] to command for `goal` from the ball at `ball` along `direction`,
  /// net of the robot's velocity along it.
  double kick_speed(const PlayContext& context, const KickGoal& goal, const Vec2& ball,
                    const Vec2& direction) const;

  KickPlayParams params_;
  PlayStatus status_ = PlayStatus::kRunning;
  Phase phase_ = Phase::kApproach;
  double kick_time_ = 0.0;
  double last_kick_speed_ = 0.0;
  double armed_time_ = -1.0;        // [s] world time of the last tick with the kicker armed
  Vec2 seen_ball_ = Vec2::Zero();   // [m] the predicted ball of the last tick it was not hidden
  bool seen_ = false;               // seen_ball_ is set
  Vec2 direction_ = Vec2::UnitX();  // the kick line's direction at the strike
};

/// [m/s] the straight kick speed that makes a ball on the ground arrive `distance` [m] away at
/// `arrival_speed` [m/s] under `model` (the inverse of the two-phase model); capped at
/// `max_speed` [m/s]. An arrival speed the ball cannot reach (it stops before) gives the speed
/// that makes it stop exactly there.
double kick_speed_for_arrival(const BallModel& model, double distance, double arrival_speed,
                              double max_speed);

/// The largest chip speed [m/s] at `angle` [rad] whose 3D speed, with the robot's `robot_speed`
/// [m/s] along the kick added to the horizontal part (the kicker adds the robot's velocity),
/// stays at most `max_ball_speed` [m/s]; 0 when the robot alone is faster.
double chip_speed_cap(double max_ball_speed, double angle, double robot_speed);

}  // namespace susano::ai
