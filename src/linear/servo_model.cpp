#include "src/linear/servo_model.hpp"

#include <cmath>
#include <stdexcept>

#include "src/common/error.hpp"

namespace boresight::linear {

using Eigen::MatrixXd;

int ServoModel::input(const std::string& name) const {
    for (std::size_t i = 0; i < closedLoop.inputs.size(); ++i)
        if (closedLoop.inputs[i] == name) return static_cast<int>(i);
    throw std::invalid_argument("servo model has no input '" + name + "'");
}

int ServoModel::output(const std::string& name) const {
    for (std::size_t i = 0; i < closedLoop.outputs.size(); ++i)
        if (closedLoop.outputs[i] == name) return static_cast<int>(i);
    throw std::invalid_argument("servo model has no output '" + name + "'");
}

double axisInertia(const model::BuiltSystem& sys, const SimTK::State& s0, const model::DriveInfo& d) {
    SimTK::State s = s0;
    s.updU() = 0;
    sys.matter.getMobilizedBody(d.load).setOneU(s, 0, 1.0);
    sys.matter.getMobilizedBody(d.rotor).setOneU(s, 0, d.spec.gearRatio);
    sys.system.realize(s, SimTK::Stage::Velocity);
    return 2.0 * sys.matter.calcKineticEnergy(s);
}

Eigen::VectorXd generalizedForceOfTorque(const model::BuiltSystem& sys, const SimTK::State& s,
                                         SimTK::MobilizedBodyIndex body, const SimTK::Vec3& torque_G) {
    return generalizedForceOfStationLoad(sys, s, body, SimTK::Vec3(0), SimTK::Vec3(0), torque_G);
}

Eigen::VectorXd generalizedForceOfStationLoad(const model::BuiltSystem& sys, const SimTK::State& s0,
                                              SimTK::MobilizedBodyIndex body, const SimTK::Vec3& p_BS,
                                              const SimTK::Vec3& force_G, const SimTK::Vec3& moment_G) {
    SimTK::State s = s0;
    sys.system.realize(s, SimTK::Stage::Position);
    SimTK::Vector_<SimTK::SpatialVec> F(sys.matter.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    // Simbody body forces act at the body origin: shift the station force there.
    const SimTK::Vec3 r_G = sys.matter.getMobilizedBody(body).getBodyRotation(s) * p_BS;
    F[body] = SimTK::SpatialVec(moment_G + SimTK::cross(r_G, force_G), force_G);
    SimTK::Vector f;
    sys.matter.multiplyBySystemJacobianTranspose(s, F, f);
    Eigen::VectorXd out(f.size());
    for (int i = 0; i < f.size(); ++i) out(i) = f[i];
    return out;
}

lti::StateSpace plantModel(const model::BuiltSystem& sys, const Equilibrium& eq, const MechanicalModel& mech,
                      const control::ControlConfig& control, const PlantExtras& extras) {
    const std::vector<PositionOutput>& extra = extras.outputs;
    const int n = static_cast<int>(mech.M.rows());
    const model::DriveInfo& daz = sys.requireDrive("az");
    const model::DriveInfo& del = sys.requireDrive("el");
    const model::DriveInfo* drives[2] = {&daz, &del};
    const control::AxisConfig* axes[2] = {&control.az, &control.el};

    const MatrixXd Minv = mech.M.ldlt().solve(MatrixXd::Identity(n, n));
    int lagStates = 0;
    for (const auto* a : axes)
        if (a->lagS > 0) ++lagStates;
    const int N = 2 * n + lagStates;
    const int nIn = 2 + static_cast<int>(extras.inputs.size());
    lti::StateSpace p;
    p.A = MatrixXd::Zero(N, N);
    p.B = MatrixXd::Zero(N, nIn);
    for (std::size_t i = 0; i < extras.inputs.size(); ++i) {
        if (extras.inputs[i].force.size() != n) throw std::invalid_argument("force input '" + extras.inputs[i].name + "' has wrong size");
        p.B.block(n, 2 + i, n, 1) = Minv * extras.inputs[i].force;
    }
    p.A.block(0, n, n, n) = MatrixXd::Identity(n, n);
    p.A.block(n, 0, n, n) = -Minv * mech.K;
    p.A.block(n, n, n, n) = -Minv * mech.D;
    int lag = 2 * n;
    for (int k = 0; k < 2; ++k) {
        const Eigen::VectorXd acc = Minv * driveTorqueForce(sys, eq.state, *drives[k]);
        if (axes[k]->lagS > 0) {
            // tau' = (u - tau) / T_lag; the structure sees tau.
            p.A.block(n, lag, n, 1) = acc;
            p.A(lag, lag) = -1.0 / axes[k]->lagS;
            p.B(lag, k) = 1.0 / axes[k]->lagS;
            ++lag;
        } else {
            p.B.block(n, k, n, 1) = acc;
        }
    }
    const int outs = 4 + static_cast<int>(extra.size());
    p.C = MatrixXd::Zero(outs, N);
    p.D = MatrixXd::Zero(outs, nIn);
    for (int k = 0; k < 2; ++k) {
        p.C.block(2 * k, 0, 1, n) = encoderRow(sys, eq.state, *drives[k]);
        p.C.block(2 * k + 1, n, 1, n) = motorRateRow(sys, eq.state, *drives[k]);
    }
    for (std::size_t i = 0; i < extra.size(); ++i) {
        if (extra[i].row.size() != n) throw std::invalid_argument("position output '" + extra[i].name + "' has wrong size");
        p.C.block(4 + i, 0, 1, n) = extra[i].row;
    }
    p.inputs = {"az.torque_command", "el.torque_command"};
    for (const auto& in : extras.inputs) p.inputs.push_back(in.name);
    p.outputs = {"az.encoder", "az.motor_rate", "el.encoder", "el.motor_rate"};
    for (const auto& e : extra) p.outputs.push_back(e.name);
    return p;
}

control::AxisController makeController(const model::BuiltSystem& sys, const control::ControlConfig& control,
                                       const std::string& axis, double inertia) {
    const control::AxisConfig& cfg = control.axis(axis);
    const model::DriveInfo& d = sys.requireDrive(axis);
    const double limit = cfg.torqueLimit ? *cfg.torqueLimit : d.spec.torqueLimit;
    return control::AxisController(cfg, control.samplePeriod(), limit, cfg.inertia ? *cfg.inertia : inertia);
}

lti::StateSpace closeLoops(const lti::StateSpace& P, const control::AxisController& caz, const control::AxisController& cel,
                      const std::string& openAxis) {
    P.check();
    if (P.numInputs() < 2 || P.numOutputs() < 4) throw std::invalid_argument("closeLoops: plant shape");
    const int nd = P.numInputs() - 2;  // disturbance inputs, passed through
    if (P.D.norm() != 0) throw std::invalid_argument("closeLoops: sampled plant must have no feedthrough");
    const lti::StateSpace K[2] = {caz.linearModel(), cel.linearModel()};
    const int np = P.states(), n1 = K[0].states(), n2 = K[1].states();
    const int N = np + n1 + n2;
    const int po = P.numOutputs();
    const bool open[2] = {openAxis == "az", openAxis == "el"};
    const int extIn = 6 + (openAxis.empty() ? 0 : 1) + nd;
    const int dist0 = extIn - nd;
    lti::StateSpace s;
    s.dt = P.dt;
    s.A = MatrixXd::Zero(N, N);
    s.B = MatrixXd::Zero(N, extIn);
    s.C = MatrixXd::Zero(po + 2, N);
    s.D = MatrixXd::Zero(po + 2, extIn);
    s.A.topLeftCorner(np, np) = P.A;
    s.C.topLeftCorner(po, np) = P.C;
    const int offset[2] = {np, np + n1};
    for (int k = 0; k < 2; ++k) {
        // Controller inputs [r, r', r'', encoder, motor_rate] in terms of (x, ext).
        MatrixXd Cin = MatrixXd::Zero(5, N), Din = MatrixXd::Zero(5, extIn);
        Din(0, 3 * k) = 1;
        Din(1, 3 * k + 1) = 1;
        Din(2, 3 * k + 2) = 1;
        if (open[k]) Din(3, 6) = 1;
        else Cin.block(3, 0, 1, np) = P.C.row(2 * k);
        Cin.block(4, 0, 1, np) = P.C.row(2 * k + 1);
        const lti::StateSpace& c = K[k];
        const int nc = c.states();
        // Controller state update and output.
        s.A.block(offset[k], 0, nc, N) += c.B * Cin;
        s.A.block(offset[k], offset[k], nc, nc) += c.A;
        s.B.block(offset[k], 0, nc, extIn) += c.B * Din;
        Eigen::RowVectorXd uC = c.D * Cin, uD = c.D * Din;
        uC.segment(offset[k], nc) += c.C;
        // Plant input k = u.
        s.A.block(0, 0, np, N) += P.B.col(k) * uC;
        s.B.block(0, 0, np, extIn) += P.B.col(k) * uD;
        s.C.row(po + k) = uC;
        s.D.row(po + k) = uD;
    }
    // Disturbance inputs act on the plant directly.
    for (int i = 0; i < nd; ++i) s.B.block(0, dist0 + i, np, 1) += P.B.col(2 + i);
    s.inputs = {"az.command", "az.command_rate", "az.command_acc", "el.command", "el.command_rate", "el.command_acc"};
    if (!openAxis.empty()) s.inputs.push_back(openAxis + ".loop_input");
    for (int i = 0; i < nd; ++i) s.inputs.push_back(P.inputs.size() > std::size_t(2 + i) ? P.inputs[2 + i] : "disturbance");
    s.outputs = P.outputs;
    s.outputs.push_back("az.torque_command");
    s.outputs.push_back("el.torque_command");
    return s;
}

ServoPlant buildServoPlant(const model::BuiltSystem& sys, const control::ControlConfig& control,
                           const AxisPose& pose, const PlantExtras& extra) {
    ServoPlant p;
    p.equilibrium = findEquilibrium(sys, pose);
    p.mechanics = linearizeMechanics(sys, p.equilibrium.state);
    // The viscous part of the bearing friction, linearised exactly (Coulomb,
    // Stribeck and ripple are not linear: docs/control.md).
    for (const char* axis : {"az", "el"})
        if (const double b = control.axis(axis).friction.viscous; b > 0) {
            const int i = axisDof(sys, p.equilibrium.state, sys.requireDrive(axis));
            p.mechanics.D(i, i) += b;
        }
    PlantExtras ex = extra;
    for (auto& in : ex.inputs)
        if (in.force.size() == 0 && in.body.isValid()) {
            SimTK::State s = p.equilibrium.state;
            sys.system.realize(s, SimTK::Stage::Position);
            const SimTK::Vec3 t_G = sys.matter.getMobilizedBody(in.body).getBodyRotation(s) * in.torque_B;
            in.force = generalizedForceOfTorque(sys, s, in.body, t_G);
        }
    p.plant = plantModel(sys, p.equilibrium, p.mechanics, control, ex);
    p.samplePeriod = control.samplePeriod();
    std::vector<double> delays(p.plant.numInputs(), 0.0);  // disturbances: no delay
    delays[0] = control.az.delayS;
    delays[1] = control.el.delayS;
    p.plantDiscrete = lti::discretizeZoh(p.plant, p.samplePeriod, delays);
    p.inertiaAz = axisInertia(sys, p.equilibrium.state, sys.requireDrive("az"));
    p.inertiaEl = axisInertia(sys, p.equilibrium.state, sys.requireDrive("el"));
    return p;
}

ServoModel closeServo(const model::BuiltSystem& sys, const ServoPlant& plant, const control::ControlConfig& control,
                      const std::string& openAxis) {
    if (!openAxis.empty() && openAxis != "az" && openAxis != "el")
        throw InputError("", "axis", "unknown axis '" + openAxis + "' (az or el)");
    if (std::abs(plant.samplePeriod - control.samplePeriod()) > 1e-15)
        throw InputError(control.file, "sample_rate_hz", "the servo plant was built for another sample rate");
    ServoModel m;
    m.openAxis = openAxis;
    m.inertiaAz = plant.inertiaAz;
    m.inertiaEl = plant.inertiaEl;
    const control::AxisController caz = makeController(sys, control, "az", plant.inertiaAz);
    const control::AxisController cel = makeController(sys, control, "el", plant.inertiaEl);
    m.closedLoop = closeLoops(plant.plantDiscrete, caz, cel, openAxis);
    return m;
}

}  // namespace boresight::linear
