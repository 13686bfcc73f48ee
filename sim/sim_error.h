// An error answered to a caller that asked the simulator for something it cannot do; codes are
// unique, as the simulation protocol's SimulatorError asks.
#pragma once

#include <optional>
#include <string>

namespace susano::sim {

struct SimError {
  std::string code;     // e.g. "SUSANO_NONFINITE_VALUE"
  std::string message;  // names the field and the value
};

/// nullopt when the request was carried out.
using SimResult = std::optional<SimError>;

}  // namespace susano::sim
