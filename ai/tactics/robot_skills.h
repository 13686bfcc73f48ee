// The stateful plays of one robot (kick, trap, dribble) and the tactic it ran last, kept from
// tick to tick; the plays start over when the robot's tactic changes.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "ai/ai_params.h"
#include "ai/plays/dribble_play.h"
#include "ai/plays/kick_play.h"
#include "ai/plays/trap_play.h"

namespace susano::ai {

/// A kick decision held over ticks (shot or pass, where to).
struct HeldKick {
  bool valid = false;
  KickGoal goal;
  std::string_view tactic;  // "MovePosShoot" or "SendPass"
  std::uint32_t receiver = 0;
  bool has_receiver = false;
  double since = 0.0;  // [s] observation time of the decision
};

/// One robot's plays and memory.
struct RobotSkills {
  explicit RobotSkills(const AiParams& params = {})
      : kick(params.kick), trap(params.trap), dribble(params.dribble) {}
  KickPlay kick;
  TrapPlay trap;
  DribblePlay dribble;
  HeldKick held;             // the kick decision the robot works on
  std::string_view tactic;   // the tactic of the last tick it was given one
  bool placed = false;       // PlaceBall: the dribble play reported the ball placed
  Vec2 park = Vec2::Zero();  // [m] PlaceBall: where it waits once placed
  /// Stall watch: where the ball was when it last moved, and when [s]; a play that has not
  /// moved the ball for a while starts over (stalled()).
  Vec2 watch_ball = Vec2::Zero();
  double watch_since = -1.0;
  /// Goalie: [s] since when the ball has lain in our defense area in play (-1: it does not).
  double area_since = -1.0;
  /// True when the ball at `ball` [m] has stayed within `distance` [m] for `seconds` [s] by
  /// `now` [s]; restarts the watch then (and whenever the ball moves).
  bool stalled(const Vec2& ball, double now, double distance, double seconds) {
    if (watch_since < 0.0 || (ball - watch_ball).norm() > distance) {
      watch_ball = ball;
      watch_since = now;
      return false;
    }
    if (now - watch_since < seconds) return false;
    watch_since = now;
    return true;
  }
};

/// The skills of every robot id of ours.
class SkillBank {
 public:
  static constexpr std::size_t kSlots = 16;  // robot ids 0..15

  explicit SkillBank(const AiParams& params = {});

  /// Robot `id`'s skills for tactic `tactic` this tick: its plays and held decisions start over
  /// when the tactic differs from the last one it ran.
  RobotSkills& begin(std::uint32_t id, std::string_view tactic);
  /// Robot `id`'s skills without changing its tactic.
  RobotSkills& of(std::uint32_t id) { return slots_[id < kSlots ? id : kSlots - 1]; }
  /// Every robot starts over (a new match or side).
  void reset();

 private:
  std::array<RobotSkills, kSlots> slots_;
};

}  // namespace susano::ai
