#pragma once
// Line of sight from the frame kinematics of the optics (docs/pointing.md).
//
// The chief ray is the ray from the receiver's reference point (the focus)
// that, after the fold mirrors and M2, passes through the centre of the
// aperture stop, the M1 vertex. Traced backwards it leaves M1 towards the sky:
// that direction is the line of sight. Mirror surfaces are conics in their
// vertex frames (z along the axis, towards the incoming light); M2's vertex
// radius follows from the reference geometry (M2 images the prime focus onto
// the receiver). Everything moves with the bodies carrying it, so any
// deformation, drive twist or rigid rotation changes the line of sight.
#include <Simbody.h>

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <vector>

#include "src/model/builder.hpp"
#include "src/pointing/paraboloid_fit.hpp"

namespace boresight::pointing {

struct Surface {
    SimTK::MobilizedBodyIndex body;
    SimTK::Transform X_BS;   // vertex frame S on the body
    double curvature = 0;    // c = 1/R along +z of S (R > 0: concave towards +z), 0: flat
    double conic = 0;
};

/// Most fold mirrors between M2 and the receiver.
inline constexpr std::size_t kMaxFolds = 8;

/// A deformable M1 (<m1><surface>): its best-fit paraboloid follows the
/// output points of a superelement whose reference link carries M1. The fit
/// is linear in the superelement's modal coordinates zeta, so it is held as
/// one 6 x nm matrix (docs/pointing.md, "Deformed M1").
struct ReflectorSurface {
    bool present = false;
    std::size_t superelement = 0;        // index in BuiltSystem::superelements
    std::vector<int> outputs;            // output point indices of that superelement
    std::vector<std::string> names;
    Eigen::Matrix<double, kParaboloidParameters, Eigen::Dynamic> fitPerMode;  // BFP parameters per zeta_j
    Eigen::MatrixXd normalPerMode;       // points x nm: normal displacement per zeta_j
    /// The fit on the points (on the nominal surface, in M1's vertex frame;
    /// weights: aperture area or 1, normalised to sum 1).
    std::shared_ptr<const ParaboloidFit> fit;
    double bdf = 1;                      // beam deviation factor applied to the BFP decentre
};

/// Optics of a built system, resolved once.
struct Optics {
    Surface m1, m2;
    ReflectorSurface m1Surface;
    std::vector<Surface> folds;          // flat, in order from M2 to the receiver
    SimTK::MobilizedBodyIndex receiverBody;
    SimTK::Vec3 p_BR{0};                 // receiver point on its body
    double m1FocalLength = 0;
    double spacing = 0;                  // M1-M2 vertex distance at the reference configuration
    double m2Radius = 0;                 // |R2|
    double m2ToFocus = 0;                // path length M2 vertex -> receiver
};

/// Resolve the optics of a telescope model (InputError if it has none or its
/// geometry is not a Cassegrain-type two-mirror system with consistent frames).
Optics resolveOptics(const model::BuiltSystem& sys);

struct ChiefRay {
    SimTK::Vec3 direction{0};            // line of sight, unit, site frame (towards the sky)
    SimTK::Vec3 hitM2{0};                // where the chief ray meets M2, site frame
    int iterations = 0;
    bool converged = false;
};

/// Trace the chief ray in a state realized to Position. Throws RunError if the
/// ray misses a mirror or the solve does not converge (a grossly deformed
/// structure).
ChiefRay traceChiefRay(const model::BuiltSystem& sys, const Optics& optics, const SimTK::State& s);

/// The best-fit paraboloid of the deformed M1 at a state (Position stage), in
/// M1's vertex frame; all zero without <surface>. `surfaceRms` (optional)
/// receives the weighted RMS normal residual, m.
ParaboloidMotion calcM1BestFit(const model::BuiltSystem& sys, const Optics& optics, const SimTK::State& s,
                               double* surfaceRms = nullptr);

/// Pointing error of a line-of-sight direction d (site frame) against the
/// commanded azimuth/elevation (rad): tangent-plane coordinates
///   xel = asin(d . e_az),  el = atan2(d . e_el, d . b)
/// with b the commanded direction and e_az, e_el the unit vectors of
/// increasing azimuth and elevation there. These agree with
/// (AZ_los - AZ_cmd) cos EL and EL_los - EL_cmd to first order in the errors
/// (they differ at second order) and stay defined at the zenith.
struct SkyOffset {
    double xel = 0, el = 0;  // rad
};
SkyOffset pointingError(const SimTK::Vec3& d, double azCmd, double elCmd);

/// Unit direction of (azimuth, elevation): (cos el cos az, cos el sin az, sin el).
SimTK::Vec3 skyDirection(double az, double el);

}  // namespace boresight::pointing
