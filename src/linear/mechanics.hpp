#pragma once
// Static equilibrium and linearisation of the structure.
//
// Coordinates: the linear model uses a position perturbation p in the space of
// the generalized speeds (one entry per mobility, nu in all), mapped to q by
// q = q0 + N(q0) p, so that pdot = u to first order and quaternion mobilizers
// need no special case. The linear equations of motion about an equilibrium
// are   M p'' + D p' + K p = f,   with f the generalized forces of the inputs.
#include <Eigen/Dense>
#include <Simbody.h>

#include <string>
#include <vector>

#include "src/model/builder.hpp"

namespace boresight::linear {

/// Commanded axis angles (radians). Elevation 0 = horizon, pi/2 = zenith.
struct AxisPose {
    double azimuth = 0;
    double elevation = 0;
};

struct EquilibriumOptions {
    /// State to start from (a run's, whose discrete variables carry its
    /// per-run data); default: the system's default state.
    const SimTK::State* initial = nullptr;
    int maxIterations = 30;
    double tolerance = 1e-11;   // on the Newton step (rad or m)
};

struct Equilibrium {
    SimTK::State state;         // realized to Velocity, u = 0
    double holdingTorqueAz = 0; // drive torque (N m, load side) that holds the pose
    double holdingTorqueEl = 0;
    int iterations = 0;
    double stepNorm = 0;        // last Newton step
};

/// Static equilibrium under gravity with each drive's encoder at the commanded
/// angle (drives hold the pose by their motor torque). Models without drives:
/// plain static equilibrium. Throws RunError if Newton does not converge.
Equilibrium findEquilibrium(const model::BuiltSystem& sys, const AxisPose& pose,
                            const EquilibriumOptions& options = {});

/// Initial state with the axis coordinates set (motor angle = command, all
/// other coordinates 0), before equilibrium; from `from` (default: the
/// system's default state).
SimTK::State poseState(const model::BuiltSystem& sys, const AxisPose& pose, const SimTK::State* from = nullptr);

/// Generalized force F(q,u) = applied - inertial bias, with `extraMobility`
/// added to the applied mobility forces (e.g. holding torques).
Eigen::VectorXd generalizedForce(const model::BuiltSystem& sys, const SimTK::State& s,
                                 const SimTK::Vector& extraMobility);

/// Linearised structure about state s (u should be 0 for modal analysis).
struct MechanicalModel {
    Eigen::MatrixXd M, K, D;    // nu x nu
    std::vector<std::string> dofNames;  // "body/rx", ... one per mobility
};

MechanicalModel linearizeMechanics(const model::BuiltSystem& sys, const SimTK::State& s);

/// Apply a perturbation p (length nu) to the positions of a copy of s.
SimTK::State perturbPositions(const model::BuiltSystem& sys, const SimTK::State& s, const Eigen::VectorXd& p);

/// Many perturbations of one state on one reused copy of it: copying a
/// State costs more than evaluating its forces, so finite differences over
/// every mobility use this instead of perturbPositions. `s` must outlive it
/// and be realized to Position (N(q) is taken there).
class Perturbation {
public:
    Perturbation(const model::BuiltSystem& sys, const SimTK::State& s);
    /// The state with q = q(s) + N(q(s)) p and u = u(s); valid until the next call.
    const SimTK::State& positions(const Eigen::VectorXd& p);
    /// The state with q = q(s) and u = u(s) + du; valid until the next call.
    const SimTK::State& velocities(const Eigen::VectorXd& du);

private:
    const model::BuiltSystem& sys_;
    const SimTK::State& base_;
    SimTK::State work_;
    SimTK::Vector pu_, dq_;
};

/// Index (into u) of the rotor mobility (rotor side: u = N * motor rate) and
/// of the axis (load-side) mobility of a drive.
int motorDof(const model::BuiltSystem& sys, const SimTK::State& s, const model::DriveInfo& d);
int axisDof(const model::BuiltSystem& sys, const SimTK::State& s, const model::DriveInfo& d);

/// Generalized force (u-space) of a drive torque of 1 N m (load side) applied
/// by the motor: 1/N on the rotor mobility (gear ratio N).
Eigen::VectorXd driveTorqueForce(const model::BuiltSystem& sys, const SimTK::State& s, const model::DriveInfo& d);

/// Linearised encoder reading of a drive: encoder angle change (rad, load
/// side) = row . p for a position perturbation p (motor- or load-side encoder
/// per the drive spec).
Eigen::RowVectorXd encoderRow(const model::BuiltSystem& sys, const SimTK::State& s, const model::DriveInfo& d);

/// Motor rate (rad/s, load side) = row . u.
Eigen::RowVectorXd motorRateRow(const model::BuiltSystem& sys, const SimTK::State& s, const model::DriveInfo& d);

/// Names of the mobilities of every body ("bus/rx", "az/motor", ...).
std::vector<std::string> dofNames(const model::BuiltSystem& sys, const SimTK::State& s);

}  // namespace boresight::linear
