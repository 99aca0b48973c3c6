#include "src/linear/modal_plant.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "src/common/error.hpp"
#include "src/linear/servo_model.hpp"
#include "src/pointing/optics.hpp"

namespace boresight::linear {

namespace {

constexpr double kLosFdStep = 1e-5;      // rad or m: the chief-ray solve converges to ~1e-13 relative
constexpr double kCommandFdStep = 1e-7;  // rad, on the closed-form pointing error

int findName(const std::vector<std::string>& names, const std::string& name, const char* what) {
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<int>(i);
    throw std::invalid_argument(std::string("linear plant has no ") + what + " '" + name + "'");
}

}  // namespace

int SecondOrderPlant::input(const std::string& name) const { return findName(inputs, name, "input"); }
int SecondOrderPlant::output(const std::string& name) const { return findName(outputs, name, "output"); }
int ModalPlant::input(const std::string& name) const { return findName(inputs, name, "input"); }
int ModalPlant::output(const std::string& name) const { return findName(outputs, name, "output"); }

double ModalPlant::frequencyHz(int i) const {
    return omega2(i) > 0 ? std::sqrt(omega2(i)) / (2 * SimTK::Pi) : 0.0;
}

void SecondOrderPlant::check() const {
    const int n = dofs();
    if (M.cols() != n || K.rows() != n || K.cols() != n || D.rows() != n || D.cols() != n || B.rows() != n ||
        Cq.cols() != n || Cv.cols() != n || Cv.rows() != Cq.rows() || y0.size() != Cq.rows() ||
        static_cast<int>(inputs.size()) != B.cols() || static_cast<int>(outputs.size()) != Cq.rows())
        throw std::invalid_argument("second-order plant: inconsistent sizes");
}

SecondOrderPlant makeSecondOrderPlant(const model::BuiltSystem& sys, const Equilibrium& eq,
                                      const MechanicalModel& mech, const PlantRequest& request) {
    SimTK::State s = eq.state;
    sys.system.realize(s, SimTK::Stage::Velocity);
    const int n = s.getNU();
    SecondOrderPlant p;
    p.M = mech.M;
    p.K = mech.K;
    p.D = mech.D;
    p.dofNames = mech.dofNames;

    // --- Inputs -------------------------------------------------------------
    std::vector<Eigen::VectorXd> cols;
    std::vector<const model::DriveInfo*> drives;
    for (const char* axis : {"az", "el"})
        if (const model::DriveInfo* d = sys.drive(axis)) {
            drives.push_back(d);
            cols.push_back(driveTorqueForce(sys, s, *d));
            p.inputs.push_back(std::string(axis) + ".torque");
        }
    for (const StationLoad& load : request.loads) {
        if (!load.body.isValid() || load.body >= sys.matter.getNumBodies())
            throw std::invalid_argument("station load '" + load.name + "': invalid body");
        static const char* comp[3] = {"x", "y", "z"};
        for (int k = 0; k < 3; ++k) {
            SimTK::Vec3 e(0);
            e[k] = 1;
            cols.push_back(generalizedForceOfStationLoad(sys, s, load.body, load.p_BS, e, SimTK::Vec3(0)));
            p.inputs.push_back(load.name + ".f" + comp[k]);
        }
        for (int k = 0; k < 3; ++k) {
            SimTK::Vec3 e(0);
            e[k] = 1;
            cols.push_back(generalizedForceOfStationLoad(sys, s, load.body, load.p_BS, SimTK::Vec3(0), e));
            p.inputs.push_back(load.name + ".m" + comp[k]);
        }
    }
    p.B.resize(n, static_cast<int>(cols.size()));
    for (std::size_t j = 0; j < cols.size(); ++j) p.B.col(j) = cols[j];

    // --- Outputs ------------------------------------------------------------
    std::vector<Eigen::RowVectorXd> cq, cv;
    std::vector<double> y0;
    auto add = [&](const std::string& name, const Eigen::RowVectorXd& q, const Eigen::RowVectorXd& v, double at) {
        p.outputs.push_back(name);
        cq.push_back(q);
        cv.push_back(v);
        y0.push_back(at);
    };
    const Eigen::RowVectorXd zero = Eigen::RowVectorXd::Zero(n);
    for (const model::DriveInfo* d : drives) {
        add(d->axis + ".encoder", encoderRow(sys, s, *d), zero, sys.encoderAngle(s, *d));
        add(d->axis + ".motor_rate", zero, motorRateRow(sys, s, *d), sys.motorRate(s, *d));
    }
    if (request.lineOfSight && sys.spec().optics.present) {
        const pointing::Optics optics = pointing::resolveOptics(sys);
        const double az = request.pose.azimuth, el = request.pose.elevation;
        auto pe = [&](const SimTK::State& st) {
            sys.system.realize(st, SimTK::Stage::Position);
            return pointing::pointingError(pointing::traceChiefRay(sys, optics, st).direction, az, el);
        };
        Eigen::RowVectorXd xel(n), elr(n);
        Perturbation perturb(sys, s);
        for (int j = 0; j < n; ++j) {
            Eigen::VectorXd dp = Eigen::VectorXd::Zero(n);
            dp(j) = kLosFdStep;
            const pointing::SkyOffset a = pe(perturb.positions(dp));
            const pointing::SkyOffset b = pe(perturb.positions(-dp));
            xel(j) = (a.xel - b.xel) / (2 * kLosFdStep);
            elr(j) = (a.el - b.el) / (2 * kLosFdStep);
        }
        const SimTK::Vec3 d0 = pointing::traceChiefRay(sys, optics, s).direction;
        const pointing::SkyOffset at = pointing::pointingError(d0, az, el);
        add("los.xel", xel, zero, at.xel);
        add("los.el", elr, zero, at.el);
        for (int k = 0; k < 2; ++k) {
            const double h = kCommandFdStep;
            const pointing::SkyOffset a = pointing::pointingError(d0, az + (k == 0 ? h : 0), el + (k == 1 ? h : 0));
            const pointing::SkyOffset b = pointing::pointingError(d0, az - (k == 0 ? h : 0), el - (k == 1 ? h : 0));
            p.losCommandJacobian(0, k) = (a.xel - b.xel) / (2 * h);
            p.losCommandJacobian(1, k) = (a.el - b.el) / (2 * h);
        }
    }
    for (const StationOutput& st : request.stations) {
        if (!st.body.isValid() || st.body >= sys.matter.getNumBodies())
            throw std::invalid_argument("station output '" + st.name + "': invalid body");
        SimTK::Matrix JS;
        sys.matter.calcStationJacobian(s, st.body, st.p_BS, JS);  // 3 x nu
        const SimTK::Vec3 p_GS = sys.matter.getMobilizedBody(st.body).findStationLocationInGround(s, st.p_BS);
        static const char* comp[3] = {"x", "y", "z"};
        for (int k = 0; k < 3; ++k) {
            Eigen::RowVectorXd row(n);
            for (int j = 0; j < n; ++j) row(j) = JS(k, j);
            add(st.name + "." + comp[k], row, zero, p_GS[k]);
        }
        if (st.withVelocity)
            for (int k = 0; k < 3; ++k) {
                Eigen::RowVectorXd row(n);
                for (int j = 0; j < n; ++j) row(j) = JS(k, j);
                add(st.name + ".v" + comp[k], zero, row, 0.0);
            }
    }
    const int m = static_cast<int>(cq.size());
    p.Cq.resize(m, n);
    p.Cv.resize(m, n);
    p.y0.resize(m);
    for (int i = 0; i < m; ++i) {
        p.Cq.row(i) = cq[i];
        p.Cv.row(i) = cv[i];
        p.y0(i) = y0[i];
    }
    p.check();
    return p;
}

LinearPlant linearizePlant(const model::BuiltSystem& sys, const PlantRequest& request) {
    LinearPlant lp;
    lp.equilibrium = findEquilibrium(sys, request.pose);
    const MechanicalModel mech = linearizeMechanics(sys, lp.equilibrium.state);
    lp.plant = makeSecondOrderPlant(sys, lp.equilibrium, mech, request);
    if (const model::DriveInfo* d = sys.drive("az")) lp.inertiaAz = axisInertia(sys, lp.equilibrium.state, *d);
    if (const model::DriveInfo* d = sys.drive("el")) lp.inertiaEl = axisInertia(sys, lp.equilibrium.state, *d);
    return lp;
}

ModalPlant reduceModal(const SecondOrderPlant& plant, const ModalReductionOptions& opt) {
    plant.check();
    if (!(opt.cutoffHz > 0)) {
        std::ostringstream ss;
        ss << "the modal cut-off must be > 0 Hz (got " << opt.cutoffHz << ")";
        throw InputError("", "modal.cutoff_hz", ss.str());
    }
    if (!(opt.rigidBodyHz >= 0)) throw std::invalid_argument("reduceModal: rigidBodyHz must be >= 0");
    const int n = plant.dofs();
    ModalPlant r;
    r.inputs = plant.inputs;
    r.outputs = plant.outputs;
    r.y0 = plant.y0;
    r.losCommandJacobian = plant.losCommandJacobian;
    r.cutoffHz = opt.cutoffHz;

    // At an equilibrium of a conservative structure K is the Hessian of the
    // potential: symmetric up to finite-difference noise (measured here).
    const Eigen::MatrixXd Ks = 0.5 * (plant.K + plant.K.transpose());
    const Eigen::MatrixXd Ms = 0.5 * (plant.M + plant.M.transpose());
    const double kMax = plant.K.cwiseAbs().maxCoeff();
    r.stiffnessAsymmetry = kMax > 0 ? (plant.K - plant.K.transpose()).cwiseAbs().maxCoeff() / kMax : 0.0;
    if (Ms.llt().info() != Eigen::Success) throw RunError("modal reduction: the mass matrix is not positive definite");
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Ks, Ms);
    if (es.info() != Eigen::Success) throw RunError("modal reduction: the generalized eigenproblem failed");
    const Eigen::VectorXd& lambda = es.eigenvalues();
    const Eigen::MatrixXd& V = es.eigenvectors();  // M-normalised columns

    r.allFrequenciesHz.resize(n);
    std::vector<int> kept, cut;
    std::vector<bool> rigid;
    for (int k = 0; k < n; ++k) {
        const double f = (lambda(k) >= 0 ? 1.0 : -1.0) * std::sqrt(std::abs(lambda(k))) / (2 * SimTK::Pi);
        r.allFrequenciesHz(k) = f;
        const bool isRigid = std::abs(f) < opt.rigidBodyHz;
        if (isRigid || f < opt.cutoffHz) {
            kept.push_back(k);
            r.rigidBody.push_back(isRigid);
        } else {
            cut.push_back(k);
        }
    }
    const int m = static_cast<int>(kept.size()), t = static_cast<int>(cut.size());
    r.truncatedModes = t;
    r.Phi.resize(n, m);
    r.omega2.resize(m);
    for (int i = 0; i < m; ++i) {
        r.Phi.col(i) = V.col(kept[i]);
        r.omega2(i) = r.rigidBody[i] ? 0.0 : lambda(kept[i]);
    }
    const Eigen::MatrixXd Dm = r.Phi.transpose() * plant.D * r.Phi;
    r.damping = Dm.diagonal();
    r.Bm = r.Phi.transpose() * plant.B;
    r.Cqm = plant.Cq * r.Phi;
    r.Cvm = plant.Cv * r.Phi;

    // What the diagonal damping drops: the coupling of the retained elastic
    // modes (rigid-body modes carry only finite-difference noise here).
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j)
            if (i != j && !r.rigidBody[i] && !r.rigidBody[j] && r.damping(i) > 0 && r.damping(j) > 0)
                r.maxDampingCoupling =
                    std::max(r.maxDampingCoupling, std::abs(Dm(i, j)) / std::sqrt(r.damping(i) * r.damping(j)));
    if (m > 0) {
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * m, 2 * m);
        A.topRightCorner(m, m).setIdentity();
        A.bottomLeftCorner(m, m) = (-r.omega2).asDiagonal();
        A.bottomRightCorner(m, m) = -Dm;
        Eigen::EigenSolver<Eigen::MatrixXd> full(A, false);
        if (full.info() == Eigen::Success) {
            const Eigen::VectorXcd& ev = full.eigenvalues();
            for (int i = 0; i < m; ++i) {
                if (r.rigidBody[i]) continue;
                // Roots of s^2 + d s + w^2 of the decoupled mode.
                const std::complex<double> disc = std::sqrt(std::complex<double>(
                    r.damping(i) * r.damping(i) - 4 * r.omega2(i), 0.0));
                for (const std::complex<double> root : {(-r.damping(i) + disc) / 2.0, (-r.damping(i) - disc) / 2.0}) {
                    if (std::abs(root) == 0) continue;
                    double best = std::numeric_limits<double>::infinity();
                    for (int k = 0; k < ev.size(); ++k) best = std::min(best, std::abs(ev(k) - root));
                    r.maxEigenvalueShift = std::max(r.maxEigenvalueShift, best / std::abs(root));
                }
            }
        }
    }

    // Residual flexibility of the truncated modes, restricted to the inputs
    // and outputs: sum over truncated phi phi' / omega^2 (equal to
    // K^-1 - sum over retained modes when K is invertible; also defined with
    // rigid-body modes, which are always retained).
    r.Dstatic = Eigen::MatrixXd::Zero(plant.numOutputs(), plant.numInputs());
    r.residualPositions = Eigen::MatrixXd::Zero(n, plant.numInputs());
    if (opt.staticCorrection && t > 0) {
        Eigen::MatrixXd Pt(n, t);
        Eigen::VectorXd inv(t);
        for (int i = 0; i < t; ++i) {
            Pt.col(i) = V.col(cut[i]);
            inv(i) = 1.0 / lambda(cut[i]);
        }
        const Eigen::MatrixXd Ft = inv.asDiagonal() * (Pt.transpose() * plant.B);  // t x nIn
        r.residualPositions = Pt * Ft;
        r.Dstatic = (plant.Cq * Pt) * Ft;
    }
    return r;
}

}  // namespace boresight::linear
