#include "scenarios/scripted/controller_registry.h"

#include <array>

#include "scenarios/scripted/chaser_controller.h"
#include "scenarios/scripted/idle_controller.h"

namespace susano::scenarios {

namespace {
constexpr std::array<std::string_view, 2> kNames = {"chaser", "idle"};
}  // namespace

std::span<const std::string_view> controller_names() {
  return kNames;
}

std::unique_ptr<Controller> make_controller(std::string_view name, TeamColor team) {
  if (name == "chaser") return std::make_unique<ChaserController>(team);
  if (name == "idle") return std::make_unique<IdleController>(team);
  return nullptr;
}

}  // namespace susano::scenarios
