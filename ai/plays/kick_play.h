// The seed's Pass_kick and Shoot_kick plays (TDP Table 3): get behind the ball (a resting or
// slowly rolling one), turn to the aim, and kick it so that it arrives at the aim at the speed
// asked (a pass the receiver can trap) or as fast as allowed (a shot); chipped over an obstacle
// when asked. Stateful over ticks (approach, align, strike), so one object per robot.
#pragma once

#include <string_view>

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
  double shot_speed = 6.0;              // [m/s] below the rules' 6.5 with the kicker's spread
  double min_pass_speed = 1.0;          // [m/s] a pass slower than this dies on the carpet
  double approach_distance = 0.12;      // [m] ball centre to robot front while lining up
  double aim_tolerance = 0.03;          // [rad] heading error at which the strike starts
  double lateral_tolerance = 0.015;     // [m] of the ball from the kick line at the strike
  double strike_speed = 0.5;            // [m/s] towards the ball during the strike
  double max_ball_speed_to_kick = 0.5;  // [m/s] a faster ball is received first (TrapPlay)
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

 private:
  KickPlayParams params_;
  PlayStatus status_ = PlayStatus::kRunning;
  int phase_ = 0;  // the play's own stages (approach, align, strike)
  double kick_time_ = 0.0;
};

/// [m/s] the straight kick speed that makes a ball on the ground arrive `distance` [m] away at
/// `arrival_speed` [m/s] under `model` (the inverse of the two-phase model); capped at
/// `max_speed` [m/s]. An arrival speed the ball cannot reach (it stops before) gives the speed
/// that makes it stop exactly there.
double kick_speed_for_arrival(const BallModel& model, double distance, double arrival_speed,
                              double max_speed);

}  // namespace susano::ai
