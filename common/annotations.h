// What a controller reports about its own decisions, for the renderer and the trace (field frame).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/geometry.h"

namespace susano {

/// One robot's role in this tick.
struct RobotAnnotation {
  std::uint32_t id = 0;
  std::string tactic;          // e.g. "ReceiveBall"
  std::string play;            // e.g. "Trap"
  std::optional<Vec2> target;  // [m] where the robot is going
};

/// A controller's decisions in one tick, in the field frame [m]. Every member is optional.
struct Annotations {
  std::string strategy;    // e.g. "PassShoot"
  std::string possession;  // "friend", "opponent", "ambiguous" or empty
  std::vector<RobotAnnotation> robots;
  std::optional<std::pair<Vec2, Vec2>> pass_line;  // [m] from, to
  std::optional<Vec2> intercept_point;             // [m]
  /// Free-form key/value notes, kept in insertion order.
  std::vector<std::pair<std::string, std::string>> notes;

  bool empty() const {
    return strategy.empty() && possession.empty() && robots.empty() && !pass_line &&
           !intercept_point && notes.empty();
  }
  void clear() {
    strategy.clear();
    possession.clear();
    robots.clear();
    pass_line.reset();
    intercept_point.reset();
    notes.clear();
  }
};

}  // namespace susano
