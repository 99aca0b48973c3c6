#pragma once
// Modal analysis about a static equilibrium: natural frequencies, modal
// damping ratios, mode shapes and the kinetic-energy share of every part.
#include <Eigen/Dense>

#include <map>
#include <string>
#include <vector>

#include "src/linear/mechanics.hpp"

namespace boresight::linear {

enum class DriveCondition {
    Locked,  // motor rotors held (locked-rotor modes, as structural tables quote)
    Free     // motor rotors free (rigid-body rotation about each axis appears at 0 Hz)
};

struct ModalOptions {
    AxisPose pose;
    DriveCondition drives = DriveCondition::Locked;
    bool gravity = true;
};

struct Mode {
    double frequencyHz = 0;     // undamped natural frequency
    double dampingRatio = 0;    // modal damping phi' D phi / (2 w phi' M phi)
    std::string dominantPart;   // link or beam holding the largest kinetic-energy share
    std::string label;          // e.g. "m2_hub rotation about z (site)"
    std::map<std::string, double> energyShare;  // part -> share of modal kinetic energy (sum 1)
    Eigen::VectorXd shape;      // in the full u-space (nu), mass-normalised; locked dofs 0
    /// Static line-of-sight change per metre of the largest displacement
    /// of the shape (rad/m; addPointingGains; `modes` prints arcsec per mm).
    bool hasPointingGain = false;
    double pointingGainXel = 0, pointingGainEl = 0;
};

struct ModalResult {
    std::vector<Mode> modes;    // ascending frequency
    Equilibrium equilibrium;
    MechanicalModel mechanics;
    std::vector<int> activeDofs;   // dofs kept (locked motors removed)
};

/// Modes of a built system. The system must have been built with gravity
/// matching options.gravity.
ModalResult computeModes(const model::BuiltSystem& sys, const ModalOptions& options);

/// The same from an equilibrium and its linearised mechanics that the caller
/// already has (a run's start; no second linearisation). RunError if the
/// eigenproblem fails.
ModalResult calcModes(const model::BuiltSystem& sys, Equilibrium equilibrium, MechanicalModel mechanics,
                      DriveCondition drives);

/// What a mode shape (u-space, nu) moves: the kinetic-energy share of every
/// part, the part with the largest share and its dominant motion, e.g.
/// "m2_hub rotation about z (site)" (`boresight modes` column "part and motion").
struct ModeShapeDescription {
    std::map<std::string, double> energyShare;
    std::string dominantPart, label;
};
ModeShapeDescription describeModeShape(const model::BuiltSystem& sys, const SimTK::State& s,
                                       const Eigen::VectorXd& shape);

/// Motion of one body in a mode shape: displacement of its mass centre and its
/// rotation, in the site frame, for the shape scaled so that the largest of
/// the mass-centre displacements and 10 m x the rotations over all bodies is
/// 1 (m and rad per unit).
struct BodyMotion {
    std::string body;
    SimTK::Vec3 translation{0}, rotation{0};
};
std::vector<BodyMotion> modeShapeMotions(const model::BuiltSystem& sys, const SimTK::State& s,
                                         const Eigen::VectorXd& shape);

/// Largest displacement in a mode shape (u-space, per unit coordinate): over
/// link and beam-node bodies, the RMS displacement of the body's material,
/// sqrt(|v_c|^2 + w' I_c w / m) (mass centre and rotation about it), and the
/// (deformed) output points of superelements; `where` names it. m.
double largestPointDisplacement(const model::BuiltSystem& sys, const SimTK::State& s, const Eigen::VectorXd& shape,
                                std::string* where = nullptr);

/// Pointing gain of every mode: the static line-of-sight change (pointing
/// error XEL and EL at the result's pose) for the mode shape scaled so that
/// its largest displacement (largestPointDisplacement) is 1 m (central differences of the chief
/// ray over +-1 um). No-op for a model without optics.
void addPointingGains(const model::BuiltSystem& sys, ModalResult& result, const AxisPose& pose);

/// Mass-weighted correlation (modal assurance criterion with M weighting)
/// between two velocity patterns: (a'Mb)^2 / ((a'Ma)(b'Mb)), in [0, 1].
double massWeightedMac(const Eigen::MatrixXd& M, const Eigen::VectorXd& a, const Eigen::VectorXd& b);

/// Kinetic-energy share per part for a velocity pattern u (full nu vector).
std::map<std::string, double> kineticEnergyShares(const model::BuiltSystem& sys, const SimTK::State& s,
                                                  const Eigen::VectorXd& u);

}  // namespace boresight::linear
