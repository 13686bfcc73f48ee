// Keeps every robot of ours within the rules' dribbling distance (rules 8.4.1: a robot may not
// keep contact with the ball over more than 1 m). It follows, per robot, where its contact with
// the ball began; a robot that has carried or pushed the ball nearly that far lets go of it
// (dribbler off, a step back from the ball), whatever its play wanted, unless it is about to kick.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "ai/strategies/team_plan.h"
#include "ai/world_state.h"
#include "common/robot_specs.h"

namespace susano::ai {

struct DribbleGuardParams {
  /// [m] the ball may move this far from where a robot's contact began before the robot lets
  /// go: the rules' 1 m less the tracker's error, the vision delay at a carrying speed of
  /// 1.5 m/s (5 cm) and the stopping distance of the release (Susano's choice).
  double release_distance = 0.75;
  /// [m] the ball's centre counts as touching the robot within its radius, the ball's and this
  /// (the tracker's noise and a ball bouncing along the front).
  double contact_tolerance = 0.03;
  /// [m] a robot that lets go steps back this far from the ball.
  double release_step = 0.15;
};

class DribbleGuard {
 public:
  static constexpr std::size_t kSlots = 16;  // robot ids 0..15

  explicit DribbleGuard(DribbleGuardParams params = {}) : params_(params) {}

  /// Follows our robots' contacts with the ball in `world` (the team frame).
  void update(const WorldState& world, const RobotSpecs& specs);
  /// Replaces the command of every robot in `plan` that must let go of the ball (not while our
  /// team places it: the rules let the placer dribble), and keeps it letting go until its
  /// contact has ended.
  void apply(const WorldState& world, TeamPlan& plan) const;
  /// [m] how far the ball has moved from where robot `id`'s contact began (0 without contact).
  double carried(std::uint32_t id) const;
  void reset();

 private:
  DribbleGuardParams params_;
  std::array<std::optional<Vec2>, kSlots> start_{};  // where each robot's contact began
  std::array<bool, kSlots> releasing_{};
  Vec2 ball_ = Vec2::Zero();
};

}  // namespace susano::ai
