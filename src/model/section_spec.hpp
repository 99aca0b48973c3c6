#pragma once
// Beam cross-section and material properties: the <section> / <material>
// of a bs:beam or a superelement <beam>, or a named <bs:section> /
// <bs:material> card (docs/model-format.md). SI units.

namespace boresight::model {

struct SectionSpec {
    double area = 0;                 // m^2
    double iy = 0, iz = 0;           // second moments of area about local y, z, m^4
    double j = 0;                    // torsion constant, m^4
    double shearY = 5.0 / 6.0;       // shear area factors kappa (0: shear-rigid)
    double shearZ = 5.0 / 6.0;
};

struct MaterialSpec {
    double young = 0;                // Pa
    double shear = 0;                // Pa
    double density = 0;              // kg/m^3
};

}  // namespace boresight::model
