#pragma once
// The structure as a linear second-order plant with named inputs and outputs,
// and its modal reduction (docs/modal.md).
//
// About the static equilibrium at a pose (findEquilibrium: gravity, drives
// holding the commanded encoder angles), with p the position perturbation in
// u-space (mechanics.hpp):
//
//     M p'' + D p' + K p = B u,        y = Cq p + Cv p'
//
// Inputs u are perturbations about the equilibrium loads: the drive torques
// on top of the holding torques, and forces/moments at named body stations.
// Outputs y are perturbations about their equilibrium values y0.
//
// The modal reduction keeps the modes below a cut-off frequency, including
// the zero-frequency rigid-body axis modes (drives open: motor and axis turn
// together) as exact double integrators, and adds the static response of the
// truncated modes (residual flexibility) as a feedthrough, so that statics
// stay exact.
#include <Eigen/Dense>
#include <Simbody.h>

#include <limits>
#include <string>
#include <vector>

#include "src/linear/mechanics.hpp"

namespace boresight::linear {

/// A load entry point: the station S fixed on a body. Gives six inputs
/// `<name>.fx .fy .fz` (force at S, N, site frame G) and `<name>.mx .my .mz`
/// (moment, N m, site frame G). The forces are dead loads: their direction is
/// fixed in G, their point of application moves with the body.
struct StationLoad {
    std::string name;
    SimTK::MobilizedBodyIndex body;
    SimTK::Vec3 p_BS{0};
};

/// A station whose motion is an output: `<name>.x .y .z` (displacement of S
/// from its equilibrium position, m, site frame G) and, if withVelocity,
/// `<name>.vx .vy .vz` (m/s).
struct StationOutput {
    std::string name;
    SimTK::MobilizedBodyIndex body;
    SimTK::Vec3 p_BS{0};
    bool withVelocity = false;
};

struct PlantRequest {
    AxisPose pose;
    std::vector<StationLoad> loads;
    std::vector<StationOutput> stations;
    /// Line of sight outputs los.xel, los.el (rad) if the model has optics.
    bool lineOfSight = true;
};

/// M p'' + D p' + K p = B u, y = Cq p + Cv p'. Sizes: nu = dofs, nIn inputs,
/// nOut outputs.
///
/// Inputs, in this order: az.torque, el.torque (drive torque, N m load side,
/// applied by the motor on top of the holding torque; only for drives that
/// exist), then per StationLoad its six components.
/// Outputs, in this order: az.encoder, az.motor_rate, el.encoder,
/// el.motor_rate (rad, rad/s load side; per existing drive), los.xel, los.el
/// (pointing error against the command of the pose, rad; if requested and
/// the model has optics), then the station outputs.
struct SecondOrderPlant {
    Eigen::MatrixXd M, D, K;        // nu x nu
    Eigen::MatrixXd B;              // nu x nIn
    Eigen::MatrixXd Cq, Cv;         // nOut x nu
    Eigen::VectorXd y0;             // outputs at the equilibrium (encoder angles, static PE, station positions)
    std::vector<std::string> inputs, outputs, dofNames;
    /// d(los.xel, los.el)/d(az, el command) at the equilibrium structure
    /// (rows xel, el; columns az, el), to subtract command changes from the
    /// pointing error: pe = y_los + losCommandJacobian * (cmd - pose).
    Eigen::Matrix2d losCommandJacobian = Eigen::Matrix2d::Zero();

    int dofs() const { return static_cast<int>(M.rows()); }
    int numInputs() const { return static_cast<int>(B.cols()); }
    int numOutputs() const { return static_cast<int>(Cq.rows()); }
    /// Index of a named input/output; throws std::invalid_argument if absent.
    int input(const std::string& name) const;
    int output(const std::string& name) const;
    /// Throws std::invalid_argument on inconsistent sizes.
    void check() const;
};

/// A plant at a pose with what the servo needs from the equilibrium.
struct LinearPlant {
    Equilibrium equilibrium;
    SecondOrderPlant plant;
    double inertiaAz = 0, inertiaEl = 0;  // rigid-axis inertia incl. motor (kg m^2), 0 without the drive
};

/// Linearise a built system (with the gravity of the case) at the static
/// equilibrium of request.pose (expensive: Newton equilibrium, 2 nu force
/// evaluations per finite-difference column, 2 nu chief-ray traces for the
/// line of sight).
LinearPlant linearizePlant(const model::BuiltSystem& sys, const PlantRequest& request);

/// The same from an equilibrium and its linearised mechanics.
SecondOrderPlant makeSecondOrderPlant(const model::BuiltSystem& sys, const Equilibrium& eq,
                                      const MechanicalModel& mech, const PlantRequest& request);

struct ModalReductionOptions {
    /// Modes with an undamped frequency below this are kept (Hz). Infinity
    /// keeps every mode (no reduction).
    double cutoffHz = 40.0;
    /// Add the residual flexibility of the truncated modes as a static
    /// feedthrough (statics exact). Off only to measure its effect.
    bool staticCorrection = true;
    /// Modes with |frequency| below this are rigid-body modes: their
    /// finite-difference stiffness (noise) is set to exactly zero and they are
    /// kept as double integrators (Hz). On the reference model at EL 20 the
    /// azimuth mode comes out at 6e-7 Hz (noise: zeroed); the elevation axis
    /// has a gravity stiffness of 1.1e-3 Hz (docs/modal.md), kept as it is.
    double rigidBodyHz = 1e-4;
};

/// Retained modes q = Phi eta (Phi M-normalised, nu x m) with
///   eta_i'' + d_i eta_i' + omega2_i eta_i = (Bm u)_i,
///   y = Cqm eta + Cvm eta' + Dstatic u.
/// The modal damping d_i = phi_i' D phi_i is the diagonal of Phi' D Phi; the
/// off-diagonal part is dropped (measured in maxDampingCoupling and
/// maxEigenvalueShift).
struct ModalPlant {
    Eigen::VectorXd omega2;         // m: omega_i^2 (rad^2/s^2); 0 for rigid-body modes, < 0 if unstable
    Eigen::VectorXd damping;        // m: d_i = 2 zeta_i omega_i (1/s)
    std::vector<bool> rigidBody;    // m
    Eigen::MatrixXd Phi;            // nu x m
    Eigen::MatrixXd Bm;             // m x nIn = Phi' B
    Eigen::MatrixXd Cqm, Cvm;       // nOut x m = Cq Phi, Cv Phi
    Eigen::MatrixXd Dstatic;        // nOut x nIn = Cq G_res B (zero without static correction)
    Eigen::MatrixXd residualPositions;  // nu x nIn = G_res B: positions of the truncated modes per unit input
    Eigen::VectorXd y0;
    std::vector<std::string> inputs, outputs;
    Eigen::Matrix2d losCommandJacobian = Eigen::Matrix2d::Zero();

    // Diagnostics of the reduction.
    Eigen::VectorXd allFrequenciesHz;   // every mode of (K, M), ascending (negative: unstable, -sqrt(-lambda))
    double cutoffHz = 0;
    int truncatedModes = 0;
    double stiffnessAsymmetry = 0;   // max |K - K'| / max |K| (symmetrised before the eigenproblem)
    double maxDampingCoupling = 0;   // max_{i != j} |(Phi'D Phi)_ij| / sqrt(d_i d_j) over retained elastic modes
    double maxEigenvalueShift = 0;   // max relative change of a retained eigenvalue from dropping that coupling

    int numModes() const { return static_cast<int>(omega2.size()); }
    int numInputs() const { return static_cast<int>(Bm.cols()); }
    int numOutputs() const { return static_cast<int>(Cqm.rows()); }
    int input(const std::string& name) const;
    int output(const std::string& name) const;
    /// Undamped frequency of retained mode i (Hz), 0 for rigid-body modes.
    double frequencyHz(int i) const;
};

/// Modal reduction of a plant. Throws InputError (key modal.cutoff_hz) for a
/// cut-off that is not > 0, RunError if the eigenproblem fails or M is not
/// positive definite.
ModalPlant reduceModal(const SecondOrderPlant& plant, const ModalReductionOptions& options = {});

}  // namespace boresight::linear
