#pragma once
// The pointing model of a telescope: the repeatable static pointing error
// under gravity as a function of the commanded pose, as an observatory
// removes it with a pointing model fitted to star observations
// (docs/pointing.md, "Pointing model"). Computed from quasi-static
// equilibria of the structure (drives holding the commanded pose, no wind) at
// elevation nodes over the elevation axis's range, fitted per coordinate by
// the gravity-flexure terms of a classic pointing model,
//
//     PE(el) = c0 + c1 cos(el) + c2 sin(el),
//
// which is exact for a linear-elastic structure: gravity enters the
// elevation assembly's frame as g (sin el, cos el) components, and the
// azimuth structure's constant load tilts the elevation axis by a constant
// rotation whose projection onto the sky is again c0 + c1 cos + c2 sin. The
// fit residual at the nodes measures what is not (geometric nonlinearity).
// With a vertical azimuth axis gravity does not depend on azimuth, so the
// model has no azimuth term (tests/sim/test_pointing_model.cpp checks it).
#include <array>
#include <vector>

#include "src/pointing/optics.hpp"

namespace boresight::sim {

class TelescopeSystem;

struct PointingModel {
    double azimuth = 0;                          // rad, the azimuth of the equilibria
    std::vector<double> nodeElevation;           // rad, ascending
    std::vector<pointing::SkyOffset> nodePe;     // rad, static PE of the equilibria
    std::array<double, 3> xel{{0, 0, 0}};        // rad: c0, c1 (cos el), c2 (sin el)
    std::array<double, 3> el{{0, 0, 0}};
    double maxFitResidual = 0;                   // rad, largest |equilibrium - fit| at the nodes, both coordinates

    /// The modelled static PE at commanded elevation `elevation` (rad).
    pointing::SkyOffset at(double elevation) const;
};

/// Elevation nodes of the pointing model over [elMin, elMax] (rad): equally
/// spaced, both ends included, at most 10 deg apart, at least four.
std::vector<double> pointingModelNodes(double elMin, double elMax);

/// The pointing model of `tel` from equilibria at pointingModelNodes() of the
/// elevation joint's range (0..90 deg without limits). RunError if an
/// equilibrium is not found.
PointingModel calcPointingModel(const TelescopeSystem& tel);

}  // namespace boresight::sim
