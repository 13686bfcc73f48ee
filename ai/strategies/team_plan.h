// What a strategy decides for one tick: the strategy's name and, per robot of ours, its tactic
// and the play command of that tactic, in the order navigation plans them.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>

#include "ai/plays/play_command.h"
#include "common/geometry.h"

namespace susano::ai {

/// Navigation order: robots planned earlier take precedence (the others avoid their paths).
enum class PlanOrder { kKeeper = 0, kBall = 1, kSupport = 2 };

/// One robot's decision.
struct RobotPlan {
  std::uint32_t id = 0;
  std::string_view tactic = "MovePos";  // the seed's tactic name (static storage)
  PlayCommand command;
  PlanOrder order = PlanOrder::kSupport;
};

/// The whole team's decision.
struct TeamPlan {
  static constexpr std::size_t kMaxRobots = 16;

  std::string_view strategy;  // the seed's / Susano's strategy name (static storage)
  std::array<RobotPlan, kMaxRobots> robots{};
  std::size_t count = 0;
  std::optional<std::pair<Vec2, Vec2>> pass_line;  // [m] team frame, from, to
  std::optional<Vec2> intercept_point;             // [m] team frame

  void clear() {
    strategy = {};
    count = 0;
    pass_line.reset();
    intercept_point.reset();
  }
  /// Adds robot `id`'s decision (ignored beyond kMaxRobots).
  void add(std::uint32_t id, std::string_view tactic, const PlayCommand& command,
           PlanOrder order = PlanOrder::kSupport) {
    if (count >= kMaxRobots) return;
    robots[count++] = RobotPlan{id, tactic, command, order};
  }
  /// The decision for robot `id`, or nullptr.
  const RobotPlan* find(std::uint32_t id) const {
    for (std::size_t i = 0; i < count; ++i) {
      if (robots[i].id == id) return &robots[i];
    }
    return nullptr;
  }
};

}  // namespace susano::ai
