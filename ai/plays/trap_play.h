// The seed's Trap play (TDP Table 3; used by the ReceiveBall and PickBall tactics): put the
// robot on the ball's path where it gets there first, face the ball with the dribbler on, and
// give way at contact so that the ball stays on the front; a ball at rest or rolling slowly is
// collected. Stateful over ticks (the interception target is kept with a hysteresis).
#pragma once

#include <optional>

#include "ai/interception.h"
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
  /// less than hold_speed, is held.
  double hold_distance = 0.03;
  double hold_speed = 0.5;  // [m/s]
  InterceptionParams interception;
  InterceptionHysteresisParams hysteresis;
};

/// Trap for one robot.
class TrapPlay {
 public:
  explicit TrapPlay(TrapPlayParams params = {})
      : params_(params), target_(params.interception, params.hysteresis) {}

  /// This tick's command. `receive_point` [m]: where the pass was aimed (the robot waits there
  /// until the ball is on its way; nullopt: go for the ball wherever it is). status(): kDone
  /// when the ball is held on the dribbler, kFailed when the ball cannot be reached before it
  /// stops or leaves the field and someone else is closer (the tactic decides).
  PlayCommand update(const PlayContext& context, std::optional<Vec2> receive_point);
  PlayStatus status() const { return status_; }
  /// The interception point chosen this tick, if any (annotations, tests).
  const std::optional<Interception>& target() const { return target_.target(); }
  void reset();

 private:
  TrapPlayParams params_;
  InterceptionTarget target_;
  PlayStatus status_ = PlayStatus::kRunning;
};

}  // namespace susano::ai
