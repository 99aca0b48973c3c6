#pragma once
// What-if overrides of a controller file (docs/control.md, "Overrides"):
// `KEYPATH=VALUE` sets and `KEYPATH*=FACTOR` scales the numbers a dotted key
// path of the YAML file addresses, before the file is parsed and checked
// like any controller file. KEYPATH is the key path the controller file's
// messages use (axes.el.position.kp); a part `*` matches every key of a
// mapping or item of a list, a whole number indexes a list
// (axes.el.filters.0.frequency_hz). Used by the case key
// `control_overrides` and `boresight sensitivity --param control:KEYPATH`.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "controllers/control_config.hpp"

namespace boresight::control {

/// The key path of an override without its value: InputError naming
/// `origin` and the override for an empty path or an empty part.
std::vector<std::string> splitControlKeyPath(const std::string& path, const std::string& origin);

/// Apply overrides in order to the YAML tree of the controller file `file`
/// (modified in place). InputError naming `origin` (e.g. "case.yaml:
/// control_overrides") and the override for: no '=', a value that is not a
/// decimal number, a key path that matches nothing in `file`, a match that
/// is a section or list rather than a value, and (`*=`) a value that is not a
/// number to scale.
void applyControlOverrides(YAML::Node root, const std::vector<std::string>& overrides, const std::string& file,
                           const std::string& origin);

/// loadControlConfig with the overrides applied first; the parsed result is
/// checked like the file (ranges, keys), its messages naming the file.
ControlConfig loadControlConfig(const std::string& path, const std::vector<std::string>& overrides,
                                const std::string& origin);

}  // namespace boresight::control
