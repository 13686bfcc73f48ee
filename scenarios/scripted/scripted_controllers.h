// The scripted opponents as registry entries: idle, chaser, wall, marker, passer, runner and
// shooter, each with its parameters.
#pragma once

#include "scenarios/controller_registry.h"

namespace susano::scenarios {

/// Adds every scripted opponent to `registry`.
void add_scripted_controllers(ControllerRegistry& registry);

}  // namespace susano::scenarios
