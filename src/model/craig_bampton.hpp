#pragma once
// Finite-element beam meshes, their Craig-Bampton reduction, and the
// realisation of a reduced superelement as Simbody bodies (the "mode bodies",
// docs/model-format.md "How a superelement becomes bodies").
//
// Frames as in superelement_spec.hpp (S superelement frame, F reference
// interface frame with S axes). Simbody spatial order (rx ry rz tx ty tz) is
// used for 6-vectors of the realisation; the files use (tx ty tz rx ry rz).
#include <Eigen/Dense>
#include <SimTKcommon.h>

#include <map>
#include <string>
#include <vector>

#include "src/model/superelement_spec.hpp"

namespace boresight::model {

/// Craig-Bampton reduction of an inline mesh with the reference interface as
/// the only boundary node: x = [u_F; eta], eta mass-normalised fixed-interface
/// modes (count and/or cutoff). Sparse shift-invert Lanczos (Spectra) for
/// large meshes, dense for small ones. Results are cached in the process by a
/// hash of the element's content (nodes, elements, modes, interface, outputs).
ReducedSuperelement reduceInline(const SuperelementSpec& se, const std::string& file);

struct ModelSpec;
/// Reduce (inline) or read (external HDF5) every superelement of a spec and
/// check the result; fills SuperelementSpec::reduced. Throws InputError.
void reduceSuperelements(ModelSpec& spec);

/// Mass and mass centre (in S) of a reduced superelement, from the rigid
/// block of its mass matrix.
void calcRigidMass(const ReducedSuperelement& r, double& mass, SimTK::Vec3& com_S);

/// Number of reductions computed (not taken from the cache) so far, for tests.
int inlineReductionCount();

/// Check reduced matrices (sizes, finite, symmetric, M positive definite, K
/// positive semi-definite, rigid motion of the interface elastic-force free).
/// Throws InputError naming `file`, the element and the reason.
void checkReduced(const ReducedSuperelement& r, const std::string& file, const std::string& where);

/// One internal coordinate realised as a body on a 1-DOF mobilizer: a Screw
/// (rotation theta about z of frame A, translation pitch * theta along z) or,
/// for a pure translation, a Slider along x of A. Coupled coordinates form a
/// chain from the reference link (parent kReference, then the previous mode
/// body); uncoupled ones are sliders from the ground (parent kGround, A = the
/// ground frame: site x, horizontal). The modal coordinate is zeta = scale * q.
struct ModeBody {
    static constexpr int kReference = -1, kGround = -2;
    int parent = kReference;         // kReference, kGround, or the index of the mode body it hangs from
    SimTK::Transform X_FA;           // mobilizer frame, in F at the reference configuration (kGround: in the ground)
    bool slider = false;
    double pitch = 0;                // m/rad (Screw)
    double scale = 1;                // zeta per unit q
    SimTK::MassProperties massProps_A;  // in the body frame (= A at q = 0)
};

struct SuperelementRealisation {
    /// The superelement's rigid mass left on the reference link, (1 - c_1)
    /// M_rr, about F in F axes: mass, mass centre, inertia about F.
    double shareMass = 0;
    SimTK::Vec3 shareCom_F{0};
    SimTK::Mat33 shareInertia_F{0};
    std::vector<ModeBody> modes;
    Eigen::MatrixXd K, D;            // nm x nm on zeta
    Eigen::MatrixXd outputShapes;    // (6 p) x nm: elastic displacement of each output point per zeta (tx..rz, F axes)
    std::vector<SimTK::Vec3> outputPositions_F;  // undeformed, in F
    std::vector<std::string> outputNames;
    Eigen::VectorXd frequenciesHz;   // internal (fixed-interface) modes, ascending
    double mass = 0;                 // superelement mass, kg
    SimTK::Vec3 com_F{0};            // its mass centre in F
    double participation = 0;        // s = trace(L' Mrr^-1 L)
    double couplingScale = 1;        // 1: exact (the chain realisation always is; kept for the outputs)
    int coupledModes = 0;            // coordinates coupled to the rigid motion (the chain, at most 6)
};

/// Realise a checked reduced superelement (the chain of docs/model-format.md,
/// "How a superelement becomes bodies"): exact on any reference link.
SuperelementRealisation realiseSuperelement(const ReducedSuperelement& r, double defaultDampingRatio,
                                            const std::string& file, const std::string& where);

}  // namespace boresight::model
