#include "scenarios/scripted/controller_registry.h"

#include <vector>

namespace susano::scenarios {

std::span<const std::string_view> controller_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> n;
    for (const ControllerInfo& info : default_controllers().controllers()) n.push_back(info.name);
    return n;
  }();
  return names;
}

std::unique_ptr<Controller> make_controller(std::string_view name, TeamColor team) {
  return default_controllers().make(name, team);
}

}  // namespace susano::scenarios
