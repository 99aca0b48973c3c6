#pragma once
// YAML -> canonical JSON: one typed, key-sorted form of a YAML document, so
// that two spellings of the same content (20 and 20.0, key order, yes/true)
// compare equal. Used for case ids and sweep parameters (src/campaign/sweep).
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <string>

namespace boresight {

/// Canonical JSON of a YAML node: mappings become objects (keys sorted),
/// plain scalars that read as numbers become numbers (integral values as
/// integers, so 20 and 20.0 are the same), true/false/yes/no/on/off become
/// booleans, null/~ become null, quoted scalars stay strings.
nlohmann::json canonicalJson(const YAML::Node& node);

/// A number in canonical form: 0 for +-0, integral values below 1e15 as
/// integers, anything else as a double.
nlohmann::json canonicalNumber(double v);

/// Emit a YAML node as block YAML (indent 2, newline at the end); quoted
/// scalars stay double-quoted so they read back as text.
std::string emitYaml(const YAML::Node& node);

}  // namespace boresight
