// The one interface between a match and whatever drives a team: the Susano AI, a scripted
// opponent, or a bridge to an external AI over the network.
#pragma once

#include <string>

#include "common/observation.h"
#include "common/robot_command.h"

namespace susano {

class Controller {
 public:
  virtual ~Controller() = default;

  /// A short name for summaries and traces ("chaser", "susano", ...).
  virtual std::string name() const = 0;

  /// Called once per vision tick. Fills `command` (cleared by the caller) with this team's robot
  /// commands and annotations. Must be deterministic given the sequence of observations.
  virtual void tick(const Observation& observation, TeamCommand& command) = 0;
};

}  // namespace susano
