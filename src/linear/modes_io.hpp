#pragma once
// Text and JSON views of a modal analysis (used by `boresight modes` and the tour).
#include <nlohmann/json.hpp>

#include <string>

#include "src/linear/modes.hpp"

namespace boresight::linear {

/// {"modes":[{"index","frequency_hz","damping_ratio","dominant_body","label","energy_share":{..},
///   "pointing_arcsec_per_mm":{"xel","el"} (when computed)}], ...}
/// Energy shares below 0.1 % are left out. count <= 0: all modes.
nlohmann::json modesToJson(const ModalResult& r, const ModalOptions& opt, int count);

/// Adds "shape": {body: {"translation":[..], "rotation":[..]}} to each mode
/// of `j`, scaled as modeShapeMotions() does (bodies moving less than 1e-3 of
/// the largest motion left out).
void addShapesToJson(nlohmann::json& j, const model::BuiltSystem& sys, const ModalResult& r);

/// Fixed-width table: index, f [Hz], zeta [%], dominant part (share), the
/// pointing gains in arcsec per mm (when computed), label.
std::string modesTable(const ModalResult& r, int count);

}  // namespace boresight::linear
