#include "src/linear/mechanics.hpp"

#include <cmath>
#include <sstream>

#include "src/common/error.hpp"
#include "src/common/units.hpp"

namespace boresight::linear {

using model::BuiltSystem;
using model::DriveInfo;

namespace {
constexpr double kFdStep = 1e-6;  // rad or m; forces are close to linear at this scale

Eigen::VectorXd toEigen(const SimTK::Vector& v) {
    Eigen::VectorXd e(v.size());
    for (int i = 0; i < v.size(); ++i) e(i) = v[i];
    return e;
}
}  // namespace

int motorDof(const BuiltSystem& sys, const SimTK::State& s, const DriveInfo& d) {
    return sys.matter.getMobilizedBody(d.rotor).getFirstUIndex(s);
}
int axisDof(const BuiltSystem& sys, const SimTK::State& s, const DriveInfo& d) {
    return sys.matter.getMobilizedBody(d.load).getFirstUIndex(s);
}

Eigen::VectorXd driveTorqueForce(const BuiltSystem& sys, const SimTK::State& s, const DriveInfo& d) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(s.getNU());
    f(motorDof(sys, s, d)) = 1.0 / d.spec.gearRatio;
    return f;
}

Eigen::RowVectorXd encoderRow(const BuiltSystem& sys, const SimTK::State& s, const DriveInfo& d) {
    Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(s.getNU());
    if (d.spec.encoderSide == model::EncoderSide::Load) r(axisDof(sys, s, d)) = 1.0;
    else r(motorDof(sys, s, d)) = 1.0 / d.spec.gearRatio;
    return r;
}

Eigen::RowVectorXd motorRateRow(const BuiltSystem& sys, const SimTK::State& s, const DriveInfo& d) {
    Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(s.getNU());
    r(motorDof(sys, s, d)) = 1.0 / d.spec.gearRatio;
    return r;
}

std::vector<std::string> dofNames(const BuiltSystem& sys, const SimTK::State& s) {
    std::vector<std::string> names(s.getNU());
    for (const auto& b : sys.bodies) {
        const SimTK::MobilizedBody& mb = sys.matter.getMobilizedBody(b.mobod);
        const int u0 = mb.getFirstUIndex(s), n = mb.getNumU(s);
        static const char* six[6] = {"rx", "ry", "rz", "tx", "ty", "tz"};
        for (int i = 0; i < n; ++i) {
            std::string suffix = n == 6 ? six[i] : (n == 1 ? "q" : std::to_string(i));
            if (b.kind == model::BodyKind::Motor) suffix = "motor";
            names[u0 + i] = b.name + "/" + suffix;
        }
    }
    for (const auto& d : sys.drives) names[axisDof(sys, s, d)] = d.joint + "/axis";
    return names;
}

SimTK::State poseState(const BuiltSystem& sys, const AxisPose& pose, const SimTK::State* from) {
    SimTK::State s = from ? *from : sys.defaultState();
    for (const auto& d : sys.drives) {
        const double angle = d.axis == "az" ? pose.azimuth : pose.elevation;
        const model::JointSpec* j = sys.spec().findJoint(d.joint);
        if (j && j->hasLimits && (angle < j->lower - 1e-12 || angle > j->upper + 1e-12)) {
            std::ostringstream ss;
            ss << d.axis << " angle " << units::radToDeg(angle) << " deg is outside the limits of joint '" << d.joint
               << "' [" << units::radToDeg(j->lower) << ", " << units::radToDeg(j->upper) << "] deg";
            throw InputError(sys.spec().file, "line " + std::to_string(j->line), ss.str());
        }
        sys.matter.getMobilizedBody(d.rotor).setOneQ(s, 0, d.spec.gearRatio * angle);
        sys.matter.getMobilizedBody(d.load).setOneQ(s, 0, angle);
    }
    sys.system.realize(s, SimTK::Stage::Velocity);
    return s;
}

SimTK::State perturbPositions(const BuiltSystem& sys, const SimTK::State& s, const Eigen::VectorXd& p) {
    SimTK::State t = s;
    SimTK::Vector pu(static_cast<int>(p.size()));
    for (int i = 0; i < pu.size(); ++i) pu[i] = p(i);
    SimTK::Vector dq;
    sys.matter.multiplyByN(s, false, pu, dq);
    t.updQ() += dq;
    return t;
}

Perturbation::Perturbation(const BuiltSystem& sys, const SimTK::State& s)
    : sys_(sys), base_(s), work_(s), pu_(s.getNU(), 0.0) {}

const SimTK::State& Perturbation::positions(const Eigen::VectorXd& p) {
    for (int i = 0; i < pu_.size(); ++i) pu_[i] = p(i);
    sys_.matter.multiplyByN(base_, false, pu_, dq_);
    work_.updU() = base_.getU();
    work_.updQ() = base_.getQ();
    work_.updQ() += dq_;
    return work_;
}

const SimTK::State& Perturbation::velocities(const Eigen::VectorXd& du) {
    work_.updQ() = base_.getQ();
    SimTK::Vector& u = work_.updU();
    u = base_.getU();
    for (int i = 0; i < u.size(); ++i) u[i] += du(i);
    return work_;
}

Eigen::VectorXd generalizedForce(const BuiltSystem& sys, const SimTK::State& s0, const SimTK::Vector& extra) {
    SimTK::State& s = const_cast<SimTK::State&>(s0);  // realize only fills caches
    sys.system.realize(s, SimTK::Stage::Dynamics);
    SimTK::Vector mob = sys.system.getMobilityForces(s, SimTK::Stage::Dynamics);
    if (extra.size() == mob.size()) mob += extra;
    const SimTK::Vector_<SimTK::SpatialVec>& body = sys.system.getRigidBodyForces(s, SimTK::Stage::Dynamics);
    SimTK::Vector residual;
    sys.matter.calcResidualForceIgnoringConstraints(s, mob, body, SimTK::Vector(), residual);
    return -toEigen(residual);
}

/// Equilibrium, linearisation, modes and runs need something that moves.
static void requireDegreesOfFreedom(const BuiltSystem& sys, const SimTK::State& s) {
    if (s.getNU() == 0)
        throw InputError(sys.spec().file, "",
                         "the model has no degrees of freedom (every joint is fixed and there are no beams, "
                         "compliances or superelements): nothing can move");
}

MechanicalModel linearizeMechanics(const BuiltSystem& sys, const SimTK::State& s0) {
    SimTK::State s = s0;
    sys.system.realize(s, SimTK::Stage::Velocity);
    requireDegreesOfFreedom(sys, s);
    const int n = s.getNU();
    MechanicalModel m;
    SimTK::Matrix Ms;
    sys.matter.calcM(s, Ms);
    m.M.resize(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) m.M(i, j) = Ms(i, j);
    m.K.resize(n, n);
    m.D.resize(n, n);
    const SimTK::Vector none;
    Perturbation perturb(sys, s);
    for (int j = 0; j < n; ++j) {
        Eigen::VectorXd dp = Eigen::VectorXd::Zero(n);
        dp(j) = kFdStep;
        const Eigen::VectorXd fp = generalizedForce(sys, perturb.positions(dp), none);
        m.K.col(j) = -(fp - generalizedForce(sys, perturb.positions(-dp), none)) / (2 * kFdStep);
        const Eigen::VectorXd up = generalizedForce(sys, perturb.velocities(dp), none);
        m.D.col(j) = -(up - generalizedForce(sys, perturb.velocities(-dp), none)) / (2 * kFdStep);
    }
    m.dofNames = dofNames(sys, s);
    return m;
}

Equilibrium findEquilibrium(const BuiltSystem& sys, const AxisPose& pose, const EquilibriumOptions& opt) {
    SimTK::State s = poseState(sys, pose, opt.initial);
    requireDegreesOfFreedom(sys, s);
    const int n = s.getNU();
    // Motor dofs are replaced by the encoder condition; their force residual
    // is carried by the holding torque.
    std::vector<int> motor(sys.drives.size());
    std::vector<double> target(sys.drives.size());
    for (std::size_t k = 0; k < sys.drives.size(); ++k) {
        motor[k] = motorDof(sys, s, sys.drives[k]);
        target[k] = sys.drives[k].axis == "az" ? pose.azimuth : pose.elevation;
    }
    auto residual = [&](const SimTK::State& st) {
        Eigen::VectorXd r = generalizedForce(sys, st, SimTK::Vector());
        for (std::size_t k = 0; k < sys.drives.size(); ++k) {
            // Scale the encoder condition like a stiffness so the Jacobian is balanced.
            const double scale = sys.drives[k].spec.stiffness;
            r(motor[k]) = scale * (sys.encoderAngle(st, sys.drives[k]) - target[k]);
        }
        return r;
    };

    Equilibrium eq;
    auto finish = [&]() {
        Eigen::VectorXd f = generalizedForce(sys, s, SimTK::Vector());
        for (std::size_t k = 0; k < sys.drives.size(); ++k) {
            const double hold = -f(motor[k]) * sys.drives[k].spec.gearRatio;  // load-side N m
            (sys.drives[k].axis == "az" ? eq.holdingTorqueAz : eq.holdingTorqueEl) = hold;
        }
        eq.state = s;
        return eq;
    };
    for (int it = 0; it < opt.maxIterations; ++it) {
        Eigen::VectorXd r0 = residual(s);
        Eigen::MatrixXd J(n, n);
        Perturbation perturb(sys, s);
        for (int j = 0; j < n; ++j) {
            Eigen::VectorXd dp = Eigen::VectorXd::Zero(n);
            dp(j) = kFdStep;
            const Eigen::VectorXd rp = residual(perturb.positions(dp));
            J.col(j) = (rp - residual(perturb.positions(-dp))) / (2 * kFdStep);
        }
        // Minimum-norm step: a mechanism (unrestrained dofs, e.g. a robot arm
        // without gravity) is in equilibrium if no force acts along its free
        // directions; the step then leaves those directions alone.
        Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(J);
        const double jScale = std::max(1.0, J.cwiseAbs().maxCoeff());
        cod.setThreshold(1e-10);
        Eigen::VectorXd step = -cod.solve(r0);
        if (cod.rank() < n) {
            const Eigen::VectorXd unbalanced = r0 + J * step;
            const double forceScale = std::max(1.0, r0.cwiseAbs().maxCoeff());
            if (unbalanced.cwiseAbs().maxCoeff() > 1e-8 * std::max(forceScale, jScale * 1e-6))
                throw RunError(sys.spec().file + ": no static equilibrium: the structure has " +
                               std::to_string(n - cod.rank()) +
                               " unrestrained degree(s) of freedom (a mechanism) loaded along them at this "
                               "pose; check compliances, beams and drives");
        }
        s = perturbPositions(sys, s, step);
        sys.system.realize(s, SimTK::Stage::Velocity);
        eq.iterations = it + 1;
        eq.stepNorm = step.cwiseAbs().maxCoeff();
        if (!std::isfinite(eq.stepNorm)) break;
        if (eq.stepNorm < opt.tolerance) return finish();
    }
    std::ostringstream ss;
    ss << sys.spec().file << ": static equilibrium not found after " << eq.iterations
       << " Newton iterations (last step " << eq.stepNorm << "); the structure may be unstable under gravity";
    throw RunError(ss.str());
}

}  // namespace boresight::linear
