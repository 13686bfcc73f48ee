// A validator for the subset of JSON Schema (2020-12) that the benchmark's result schema uses:
// type, const, enum, required, properties, additionalProperties, items, minItems, maxItems,
// minimum, maximum, pattern and local $ref. Any other keyword is an error, so that a schema
// using more than this never passes unchecked.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace susano::test {

/// The violations of `schema` by `value`, each with its JSON pointer ("/matches/3/seed: ...");
/// empty when it validates.
std::vector<std::string> validate_json_schema(const nlohmann::json& schema,
                                              const nlohmann::json& value);

}  // namespace susano::test
