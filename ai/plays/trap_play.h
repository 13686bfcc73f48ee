// The seed's Trap play (TDP Table 3; used by the ReceiveBall and PickBall tactics): put the
// robot on the ball's path where it gets there first, face the ball with the dribbler on, and
// give way at contact so that the ball stays on the front; a ball at rest or rolling slowly is
// collected. Stateful over ticks (the interception target is kept with a hysteresis).
#pragma once

#include <optional>

#include "ai/interception.h"
#include "ai/navigation/motion_control.h"
#include "ai/plays/play_command.h"
#include "ai/plays/play_context.h"

namespace susano::ai {

/// Tunable parameters of receiving.
struct TrapPlayParams {
  double dribbler_speed = 10000.0;  // [rpm] while receiving
  /// [m/s] the robot moves with the ball at contact by this fraction of its speed (cushion),
  /// so that the relative speed stays under the dribbler's bounce speed.
  double give_way_fraction = 0.3;
  /// [m] the ball within this distance of the front centre, and slower than the robot by
  /// less than hold_speed, is held. Above the tracker's noise, the roller's capture gap
  /// (5 mm) and the offset at which the tracker keeps a ball it no longer sees at a robot's
  /// front (where it last saw it relative to the robot: a ball coming in at 0.6 m/s is seen
  /// about 4 cm short of the front).
  double hold_distance = 0.05;
  double hold_speed = 0.5;  // [m/s]
  /// Ticks in a row the ball must be held before the trap counts as done (one noisy tick is
  /// not a reception).
  int hold_ticks = 3;
  /// [m/s] a ball slower than this is collected (driven to) rather than intercepted.
  double slow_ball_speed = 0.3;
  /// [s] the robot starts to give way when the ball is this far from its front.
  double give_way_time = 0.25;
  /// [s] with the ball this close in time, and the robot within commit_distance [m] of its
  /// place, the point is kept whatever the search says (a point that is reached is not left
  /// for one reached by a slightly larger slack).
  double commit_time = 0.6;
  double commit_distance = 0.1;
  /// [m] the front is aimed this far into a ball that is collected, so that it touches it at
  /// a walking pace instead of stopping just short of it.
  double collect_depth = 0.01;
  /// [rad] while the heading is further than this from the ball, a collecting robot keeps clear
  /// of it (the ball would be hit by the side of the hull).
  double collect_heading_tolerance = 0.3;
  /// [m] ... and waits this far beyond the front while turning.
  double collect_standoff = 0.05;
  /// Fraction of the dribbler's max_pull_acceleration used to brake with the ball once held.
  double brake_fraction = 0.5;
  /// [m] a pass whose path passes farther than this from the receive point is not this
  /// robot's yet (it waits at the receive point).
  double receive_radius = 1.0;
  /// [m/s] the navigation plans a speed cap this much lower (MotionControlParams'
  /// speed_cap_margin): the cap the play asks for adds it back.
  double speed_cap_margin = MotionControlParams{}.speed_cap_margin;
  InterceptionParams interception;
  InterceptionHysteresisParams hysteresis;
};

/// Trap for one robot.
class TrapPlay {
 public:
  explicit TrapPlay(TrapPlayParams params = {}) : params_(params) {}

  /// This tick's command. `receive_point` [m]: where the pass was aimed (the robot waits there
  /// until the ball is on its way; nullopt: go for the ball wherever it is). status(): kDone
  /// when the ball is held on the dribbler, kFailed when the ball cannot be reached before it
  /// stops or leaves the field and someone else is closer (the tactic decides).
  PlayCommand update(const PlayContext& context, std::optional<Vec2> receive_point);
  PlayStatus status() const { return status_; }
  /// The interception point chosen this tick, if any (annotations, tests).
  const std::optional<Interception>& target() const { return target_; }
  void reset();
  /// True when the ball is on the dribbler this tick (before hold_ticks have passed).
  bool holding() const { return held_ticks_ > 0; }

 private:
  /// Brake to rest with the ball on the front, no harder than the dribbler holds it.
  PlayCommand hold(const PlayContext& context) const;
  /// Drive to a slow or resting ball and take it on the front.
  PlayCommand collect(const PlayContext& context) const;
  /// Go to where the moving ball can be met, face it and give way at contact.
  PlayCommand intercept(const PlayContext& context);

  TrapPlayParams params_;
  /// The point the robot goes to: the nearest point of the path it reaches in time, else the
  /// earliest (find_interception); kept with keep_or_replace's hysteresis.
  std::optional<Interception> target_;
  PlayStatus status_ = PlayStatus::kRunning;
  int held_ticks_ = 0;
  bool giving_way_ = false;  // committed: the ball is about to arrive, the point is frozen
  double last_time_ = -1.0;  // [s] of the last update
  double dt_ = 0.0;          // [s] since the update before
  bool ball_came_ = false;   // the pass was seen on its way (the receive point is done with)
};

}  // namespace susano::ai
