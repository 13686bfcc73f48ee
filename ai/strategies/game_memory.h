// What the team remembers about the game between ticks beyond each robot's plays: the kicker of
// a set piece, who must not touch the ball again before another robot has (rules 8.2 double
// touch), and the pass in flight, whose receiver keeps the ball role until it has the ball.
#pragma once

#include <cstdint>
#include <optional>

#include "ai/ai_params.h"
#include "ai/world_state.h"
#include "common/geometry.h"
#include "common/referee_situation.h"

namespace susano::ai {

/// A pass that was kicked and is on its way.
struct PassInFlight {
  bool active = false;
  std::uint32_t receiver = 0;
  Vec2 point = Vec2::Zero();  // [m] team frame, where it was aimed
  double kick_time = 0.0;     // [s]
};

/// Team memory, updated once per tick before the strategies.
class GameMemory {
 public:
  explicit GameMemory(const AttackParams& params = {}) : params_(params) {}

  /// One tick: follows the situation (a set piece's kick turning into RUNNING bans its kicker)
  /// and the ball (a touch by another robot lifts the ban; a received or lost pass ends).
  void update(const WorldState& world);
  /// Robot `id` took our set piece and the ball has touched nobody since.
  bool banned(std::uint32_t id) const { return ban_active_ && ban_id_ == id; }
  /// Our robot `id` is about to take the set piece (kickoff, free kick, penalty).
  void set_kicker(std::uint32_t id) {
    kicker_ = id;
    has_kicker_ = true;
  }
  /// The robot taking our set piece now, once one was set in this set piece (its preparation
  /// included).
  std::optional<std::uint32_t> kicker() const {
    return has_kicker_ ? std::optional<std::uint32_t>(kicker_) : std::nullopt;
  }
  /// A pass to `receiver` at `point` was kicked at `time` [s].
  void start_pass(std::uint32_t receiver, const Vec2& point, double time) {
    pass_ = PassInFlight{true, receiver, point, time};
  }
  const PassInFlight& pass() const { return pass_; }
  void end_pass() { pass_.active = false; }
  void reset();

 private:
  AttackParams params_;
  GameSituation last_situation_ = GameSituation::kHalt;
  std::uint32_t kicker_ = 0;
  bool has_kicker_ = false;
  std::uint32_t ban_id_ = 0;
  bool ban_active_ = false;
  PassInFlight pass_;
};

}  // namespace susano::ai
