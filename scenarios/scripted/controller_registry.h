// Scripted controllers by name, for the command line and scenario files.
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include "common/controller.h"
#include "common/ids.h"

namespace susano::scenarios {

/// The names make_controller knows, in a fixed order.
std::span<const std::string_view> controller_names();

/// A new controller for `team`, or nullptr when `name` is unknown.
std::unique_ptr<Controller> make_controller(std::string_view name, TeamColor team);

}  // namespace susano::scenarios
