// The scripted controllers by name, for callers that need no parameters (tests, examples): a
// thin front over default_controllers() in scenarios/controller_registry.h.
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include "common/controller.h"
#include "common/ids.h"
#include "scenarios/controller_registry.h"

namespace susano::scenarios {

/// The names of default_controllers(), ordered.
std::span<const std::string_view> controller_names();

/// A new controller for `team` with default parameters, or nullptr when `name` is unknown.
std::unique_ptr<Controller> make_controller(std::string_view name, TeamColor team);

}  // namespace susano::scenarios
