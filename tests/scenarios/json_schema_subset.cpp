#include "tests/scenarios/json_schema_subset.h"

#include <regex>
#include <set>

namespace susano::test {

namespace {

using nlohmann::json;

class Validator {
 public:
  explicit Validator(const json& root) : root_(root) {}

  void check(const json& schema, const json& value, const std::string& where) {
    static const std::set<std::string> kIgnored = {"$schema", "title", "description", "$defs"};
    static const std::set<std::string> kKnown = {"$ref",
                                                 "type",
                                                 "const",
                                                 "enum",
                                                 "required",
                                                 "properties",
                                                 "additionalProperties",
                                                 "items",
                                                 "minItems",
                                                 "maxItems",
                                                 "minimum",
                                                 "maximum",
                                                 "pattern"};
    for (const auto& [key, unused] : schema.items()) {
      if (kIgnored.count(key) == 0 && kKnown.count(key) == 0) {
        fail(where, "schema keyword '" + key + "' is not supported by this validator");
      }
    }
    if (schema.contains("$ref")) {
      const std::string ref = schema["$ref"];
      const std::string prefix = "#/$defs/";
      if (ref.rfind(prefix, 0) != 0 || !root_["$defs"].contains(ref.substr(prefix.size()))) {
        fail(where, "unresolved $ref " + ref);
        return;
      }
      check(root_["$defs"][ref.substr(prefix.size())], value, where);
    }
    if (schema.contains("type") && !has_type(value, schema["type"])) {
      fail(where, "expected type " + schema["type"].get<std::string>() + ", got " + value.dump());
      return;
    }
    if (schema.contains("const") && value != schema["const"]) {
      fail(where, "expected " + schema["const"].dump() + ", got " + value.dump());
    }
    if (schema.contains("enum")) {
      bool found = false;
      for (const json& option : schema["enum"]) found = found || option == value;
      if (!found) fail(where, value.dump() + " is not one of " + schema["enum"].dump());
    }
    if (value.is_number()) {
      if (schema.contains("minimum") && value.get<double>() < schema["minimum"].get<double>()) {
        fail(where, value.dump() + " < minimum " + schema["minimum"].dump());
      }
      if (schema.contains("maximum") && value.get<double>() > schema["maximum"].get<double>()) {
        fail(where, value.dump() + " > maximum " + schema["maximum"].dump());
      }
    }
    if (value.is_string() && schema.contains("pattern")) {
      if (!std::regex_search(value.get<std::string>(),
                             std::regex(schema["pattern"].get<std::string>()))) {
        fail(where, value.dump() + " does not match " + schema["pattern"].dump());
      }
    }
    if (value.is_object()) check_object(schema, value, where);
    if (value.is_array()) {
      if (schema.contains("minItems") && value.size() < schema["minItems"].get<std::size_t>()) {
        fail(where, "fewer than " + schema["minItems"].dump() + " items");
      }
      if (schema.contains("maxItems") && value.size() > schema["maxItems"].get<std::size_t>()) {
        fail(where, "more than " + schema["maxItems"].dump() + " items");
      }
      if (schema.contains("items")) {
        for (std::size_t i = 0; i < value.size(); ++i) {
          check(schema["items"], value[i], where + "/" + std::to_string(i));
        }
      }
    }
  }

  std::vector<std::string> errors;

 private:
  void check_object(const json& schema, const json& value, const std::string& where) {
    if (schema.contains("required")) {
      for (const json& name : schema["required"]) {
        if (!value.contains(name.get<std::string>())) {
          fail(where, "missing required property " + name.dump());
        }
      }
    }
    for (const auto& [key, item] : value.items()) {
      const std::string at = where + "/" + key;
      if (schema.contains("properties") && schema["properties"].contains(key)) {
        check(schema["properties"][key], item, at);
      } else if (schema.contains("additionalProperties")) {
        const json& extra = schema["additionalProperties"];
        if (extra.is_boolean()) {
          if (!extra.get<bool>()) fail(at, "property not allowed");
        } else {
          check(extra, item, at);
        }
      }
    }
  }

  static bool has_type(const json& value, const json& type) {
    const std::string t = type;
    if (t == "object") return value.is_object();
    if (t == "array") return value.is_array();
    if (t == "string") return value.is_string();
    if (t == "boolean") return value.is_boolean();
    if (t == "integer") return value.is_number_integer();
    if (t == "number") return value.is_number();
    if (t == "null") return value.is_null();
    return false;
  }

  void fail(const std::string& where, const std::string& what) {
    errors.push_back((where.empty() ? "/" : where) + ": " + what);
  }

  const json& root_;
};

}  // namespace

std::vector<std::string> validate_json_schema(const nlohmann::json& schema,
                                              const nlohmann::json& value) {
  Validator v(schema);
  v.check(schema, value, "");
  return v.errors;
}

}  // namespace susano::test
