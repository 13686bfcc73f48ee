#include "ai/tracking/command_history.h"

#include <cmath>
#include <type_traits>
#include <variant>

namespace susano::ai {

void CommandHistory::clear() {
  for (Ring& ring : robots_) ring = Ring{};
}

void CommandHistory::record(const TeamCommand& command, double time) {
  for (const RobotCommand& robot : command.robots) {
    if (robot.id > kMaxRobotId) continue;
    VelocityCommand entry;
    entry.time = time;
    const bool usable = std::visit(
        [&](const auto& move) {
          using T = std::decay_t<decltype(move)>;
          if constexpr (std::is_same_v<T, LocalVelocity>) {
            entry.local = true;
            entry.velocity = {move.forward, move.left};
            entry.angular = move.angular;
            return true;
          } else if constexpr (std::is_same_v<T, GlobalVelocity>) {
            entry.velocity = {move.x, move.y};
            entry.angular = move.angular;
            return true;
          } else {
            return false;
          }
        },
        robot.move);
    if (!usable || !entry.velocity.allFinite() || !std::isfinite(entry.angular)) continue;
    Ring& ring = robots_[robot.id];
    // A second command in the same tick replaces the first.
    if (ring.size > 0) {
      VelocityCommand& last = ring.commands[(ring.next + kDepth - 1) % kDepth];
      if (last.time >= time) {
        last = entry;
        continue;
      }
    }
    ring.commands[ring.next] = entry;
    ring.next = (ring.next + 1) % kDepth;
    if (ring.size < kDepth) ++ring.size;
  }
}

std::optional<VelocityCommand> CommandHistory::active(std::uint32_t id, double t,
                                                      double timeout) const {
  if (id > kMaxRobotId) return std::nullopt;
  const Ring& ring = robots_[id];
  for (std::size_t i = 0; i < ring.size; ++i) {
    const VelocityCommand& c = ring.commands[(ring.next + kDepth - 1 - i) % kDepth];
    if (c.time <= t) {
      if (t - c.time <= timeout) return c;
      return std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace susano::ai
