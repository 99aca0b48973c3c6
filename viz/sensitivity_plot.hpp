#pragma once
// The tornado chart of a sensitivity study (sim::SensitivityResult).
#include <string>

#include "src/sim/sensitivity.hpp"

namespace boresight::viz {

/// One horizontal bar per parameter and axis (XEL, EL): its elasticity of
/// the dynamic PE, the largest at the top. Writes <base>.png/.svg/.gp/.dat.
void writeTornadoPlot(const sim::SensitivityResult& r, const std::string& basePath);

}  // namespace boresight::viz
