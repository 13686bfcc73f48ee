#include "scenarios/controller_registry.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ai/susano_ai.h"
#include "scenarios/scripted/scripted_controllers.h"

namespace susano::scenarios {

namespace {

bool valid_name(std::string_view name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string format_value(const ParamValue& value) {
  if (const double* d = std::get_if<double>(&value)) return format_number(*d);
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  return "\"" + std::get<std::string>(value) + "\"";
}

std::string param_names(const ControllerInfo& info) {
  if (info.params.empty()) return "none";
  std::string names;
  for (const ParamSpec& spec : info.params) names += (names.empty() ? "" : ", ") + spec.name;
  return names;
}

const ParamSpec* find_spec(const ControllerInfo& info, std::string_view name) {
  for (const ParamSpec& spec : info.params) {
    if (spec.name == name) return &spec;
  }
  return nullptr;
}

std::string unknown_param(const ControllerInfo& info, std::string_view name) {
  return "unknown parameter '" + std::string(name) + "' of controller " + info.name +
         " (parameters: " + param_names(info) + ")";
}

}  // namespace

std::string_view to_string(ParamKind kind) {
  switch (kind) {
    case ParamKind::kNumber:
      return "number";
    case ParamKind::kFlag:
      return "flag";
    case ParamKind::kText:
      return "text";
  }
  return "?";
}

ControllerParams::ControllerParams(std::span<const ParamSpec> specs) {
  values_.reserve(specs.size());
  for (const ParamSpec& spec : specs) values_.emplace_back(spec.name, spec.default_value);
}

const ParamValue& ControllerParams::find(std::string_view name) const {
  for (const auto& [key, value] : values_) {
    if (key == name) return value;
  }
  throw std::logic_error("controller parameter '" + std::string(name) + "' is not declared");
}

double ControllerParams::number(std::string_view name) const {
  const ParamValue& v = find(name);
  if (const double* d = std::get_if<double>(&v)) return *d;
  throw std::logic_error("controller parameter '" + std::string(name) + "' is not a number");
}

bool ControllerParams::flag(std::string_view name) const {
  const ParamValue& v = find(name);
  if (const bool* b = std::get_if<bool>(&v)) return *b;
  throw std::logic_error("controller parameter '" + std::string(name) + "' is not a flag");
}

const std::string& ControllerParams::text(std::string_view name) const {
  const ParamValue& v = find(name);
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  throw std::logic_error("controller parameter '" + std::string(name) + "' is not a text");
}

void ControllerParams::set(std::string_view name, ParamValue value) {
  for (auto& [key, old] : values_) {
    if (key == name) {
      old = std::move(value);
      return;
    }
  }
  values_.emplace_back(std::string(name), std::move(value));
}

void ControllerRegistry::add(ControllerInfo info) {
  if (!valid_name(info.name)) {
    throw std::invalid_argument("controller name '" + info.name +
                                "' must be letters, digits, '_' or '-'");
  }
  if (find(info.name) != nullptr) {
    throw std::invalid_argument("controller '" + info.name + "' is registered twice");
  }
  if (!info.make) throw std::invalid_argument("controller '" + info.name + "' has no factory");
  for (const ParamSpec& spec : info.params) {
    if (!valid_name(spec.name)) {
      throw std::invalid_argument("controller '" + info.name + "': bad parameter name '" +
                                  spec.name + "'");
    }
    if (const double* d = std::get_if<double>(&spec.default_value)) {
      if (!std::isfinite(*d) || *d < spec.min || *d > spec.max) {
        throw std::invalid_argument("controller '" + info.name + "': default of " + spec.name +
                                    " lies outside its range");
      }
    }
  }
  const auto at = std::lower_bound(
      controllers_.begin(), controllers_.end(), info.name,
      [](const ControllerInfo& c, const std::string& name) { return c.name < name; });
  controllers_.insert(at, std::move(info));
}

const ControllerInfo* ControllerRegistry::find(std::string_view name) const {
  for (const ControllerInfo& info : controllers_) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

std::string ControllerRegistry::names() const {
  std::string names;
  for (const ControllerInfo& info : controllers_) {
    names += (names.empty() ? "" : ", ") + info.name;
  }
  return names;
}

std::variant<ControllerParams, std::string> ControllerRegistry::check_params(
    const ControllerInfo& info, std::span<const ParamSetting> settings) const {
  ControllerParams params(info.params);
  for (const ParamSetting& setting : settings) {
    const ParamSpec* spec = find_spec(info, setting.name);
    if (spec == nullptr) return unknown_param(info, setting.name);
    if (setting.value.index() != spec->default_value.index()) {
      return info.name + "." + spec->name + " must be a " + std::string(to_string(spec->kind())) +
             ", got " + format_value(setting.value);
    }
    if (const double* d = std::get_if<double>(&setting.value)) {
      if (!std::isfinite(*d) || *d < spec->min || *d > spec->max) {
        return info.name + "." + spec->name + " must be a number in [" + format_number(spec->min) +
               ", " + format_number(spec->max) + "], got " + format_number(*d);
      }
    }
    params.set(spec->name, setting.value);
  }
  return params;
}

std::optional<ParamSetting> ControllerRegistry::parse_setting(const ControllerInfo& info,
                                                              std::string_view assignment,
                                                              std::string& error) const {
  const auto equals = assignment.find('=');
  if (equals == std::string_view::npos) {
    error = "expected NAME=VALUE, got '" + std::string(assignment) + "'";
    return std::nullopt;
  }
  const std::string_view name = assignment.substr(0, equals);
  const std::string_view text = assignment.substr(equals + 1);
  const ParamSpec* spec = find_spec(info, name);
  if (spec == nullptr) {
    error = unknown_param(info, name);
    return std::nullopt;
  }
  ParamSetting setting{std::string(name), {}};
  switch (spec->kind()) {
    case ParamKind::kNumber: {
      double value = 0.0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
      if (ec != std::errc() || end != text.data() + text.size() || text.empty()) {
        error = info.name + "." + spec->name + " must be a number, got '" + std::string(text) + "'";
        return std::nullopt;
      }
      setting.value = value;
      break;
    }
    case ParamKind::kFlag:
      if (text == "true" || text == "1") {
        setting.value = true;
      } else if (text == "false" || text == "0") {
        setting.value = false;
      } else {
        error = info.name + "." + spec->name + " must be true or false, got '" + std::string(text) +
                "'";
        return std::nullopt;
      }
      break;
    case ParamKind::kText:
      setting.value = std::string(text);
      break;
  }
  return setting;
}

std::unique_ptr<Controller> ControllerRegistry::make(std::string_view name, TeamColor team,
                                                     std::span<const ParamSetting> settings) const {
  const ControllerInfo* info = find(name);
  if (info == nullptr) return nullptr;
  auto checked = check_params(*info, settings);
  if (const std::string* error = std::get_if<std::string>(&checked)) {
    throw std::invalid_argument(*error);
  }
  return info->make(team, std::get<ControllerParams>(checked));
}

const ControllerRegistry& default_controllers() {
  static const ControllerRegistry registry = [] {
    ControllerRegistry r;
    add_scripted_controllers(r);
    ControllerInfo ai;
    ai.name = "ai";
    ai.summary =
        "the Susano team AI: tracker, possession finder, SuperStrategy, tactics, plays, "
        "navigation";
    ai.make = [](TeamColor, const ControllerParams&) { return std::make_unique<ai::SusanoAi>(); };
    r.add(std::move(ai));
    return r;
  }();
  return registry;
}

}  // namespace susano::scenarios
