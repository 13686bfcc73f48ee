// Controllers by name, with their tunable parameters: what `susano match --blue NAME`, scenario
// files and the benchmark choose from. A library adds a controller with ControllerRegistry::add.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "common/controller.h"
#include "common/ids.h"

namespace susano::scenarios {

/// What kind of value a parameter takes.
enum class ParamKind { kNumber, kFlag, kText };
std::string_view to_string(ParamKind kind);

/// A parameter's value: a number (in the parameter's unit), a flag or a text.
using ParamValue = std::variant<double, bool, std::string>;

/// One tunable parameter of a controller, as --list-controllers and scenario files show it.
struct ParamSpec {
  std::string name;         // e.g. "kick_speed"
  std::string description;  // one line, with the unit: "straight kick speed [m/s]"
  ParamValue default_value = 0.0;
  double min = -std::numeric_limits<double>::infinity();  // smallest number (kNumber only)
  double max = std::numeric_limits<double>::infinity();   // largest number (kNumber only)

  ParamKind kind() const { return static_cast<ParamKind>(default_value.index()); }
};

/// Values for a controller's parameters, checked against its specs: every parameter has a value
/// (given or default). Reading a parameter the specs do not name, or as the wrong kind, throws
/// std::logic_error (a bug in the controller, not in the input).
class ControllerParams {
 public:
  ControllerParams() = default;
  /// All defaults of `specs`.
  explicit ControllerParams(std::span<const ParamSpec> specs);

  double number(std::string_view name) const;
  bool flag(std::string_view name) const;
  const std::string& text(std::string_view name) const;
  /// Sets a value without checking (ControllerRegistry::check_params checks).
  void set(std::string_view name, ParamValue value);
  /// Names and values in the order of the specs.
  const std::vector<std::pair<std::string, ParamValue>>& values() const { return values_; }

 private:
  const ParamValue& find(std::string_view name) const;
  std::vector<std::pair<std::string, ParamValue>> values_;
};

/// Makes a controller for one team from checked parameters.
using ControllerFactory =
    std::function<std::unique_ptr<Controller>(TeamColor team, const ControllerParams& params)>;

/// A named controller.
struct ControllerInfo {
  std::string name;     // e.g. "wall"; letters, digits, '_' and '-'
  std::string summary;  // one line for --list-controllers
  std::vector<ParamSpec> params;
  ControllerFactory make;
};

/// One given parameter: its name and value as written (a number, true/false, or a text).
struct ParamSetting {
  std::string name;
  ParamValue value;
};

class ControllerRegistry {
 public:
  /// Adds a controller. Throws std::invalid_argument for an empty or duplicate name, a missing
  /// factory, or a parameter whose default lies outside its range.
  void add(ControllerInfo info);

  /// The controller of this name, or nullptr.
  const ControllerInfo* find(std::string_view name) const;
  /// Every controller, ordered by name.
  std::span<const ControllerInfo> controllers() const { return controllers_; }
  /// The names, ordered, separated by ", " (for error messages).
  std::string names() const;

  /// Checks `settings` against the controller's specs: the values, or what is wrong ("unknown
  /// parameter 'speed' of wall (parameters: distance, spacing, ...)", "wall.distance must be a
  /// number in [0.5, 4], got 9"). The controller must exist.
  std::variant<ControllerParams, std::string> check_params(
      const ControllerInfo& info, std::span<const ParamSetting> settings) const;
  /// Parses one "NAME=VALUE" setting for the controller as the command line gives it: the value
  /// is read as the parameter's kind (a number, true/false/1/0, or any text). nullopt and
  /// `error` set when the name is unknown or the value does not parse.
  std::optional<ParamSetting> parse_setting(const ControllerInfo& info, std::string_view assignment,
                                            std::string& error) const;

  /// A new controller, or nullptr when the name is unknown. Throws std::invalid_argument when
  /// the settings are wrong (the message of check_params).
  std::unique_ptr<Controller> make(std::string_view name, TeamColor team,
                                   std::span<const ParamSetting> settings = {}) const;

 private:
  std::vector<ControllerInfo> controllers_;  // ordered by name
};

/// The controllers Susano ships: the scripted opponents (and the AI once it registers itself in
/// controller_registry.cpp). Built once, on first use; safe to read from many threads.
const ControllerRegistry& default_controllers();

}  // namespace susano::scenarios
