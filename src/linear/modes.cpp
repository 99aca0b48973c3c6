#include "src/linear/modes.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "src/common/error.hpp"
#include "src/pointing/optics.hpp"

namespace boresight::linear {

using model::BodyKind;
using model::BuiltSystem;

namespace {

std::string partOf(const model::BodyInfo& b) {
    return b.kind == BodyKind::Link ? b.name : (b.kind == BodyKind::Motor ? b.name : b.link);
}

std::string axisWords(const SimTK::Vec3& dir) {
    static const char* names[3] = {"x", "y", "z"};
    int k = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(dir[i]) > std::abs(dir[k])) k = i;
    if (std::abs(dir[k]) > 0.85) return names[k];
    std::ostringstream ss;
    ss.precision(2);
    ss << "(" << std::fixed << dir[0] << ", " << dir[1] << ", " << dir[2] << ")";
    return ss.str();
}

/// The elastic motion of the superelement named `part` (its mode bodies'
/// part; velocities set to a mode shape): "bus elastic: largest at m1_3_6,
/// along x (site)", or empty if there is none or it has no output points.
std::string describeElasticMotion(const BuiltSystem& sys, const SimTK::State& sv, const std::string& part) {
    double best = 0;
    std::string where;
    SimTK::Vec3 dir(0);
    for (const model::SuperelementInfo& se : sys.superelements) {
        if (se.name != part) continue;
        const SimTK::MobilizedBody& ref = sys.matter.getMobilizedBody(se.reference);
        const SimTK::Rotation R_GF = ref.getBodyTransform(sv).R() * se.X_LF.R();
        const Eigen::VectorXd rates = model::superelementRates(sys.matter, se, sv);
        for (std::size_t k = 0; k < se.realisation.outputPositions_F.size(); ++k) {
            const Eigen::Vector3d e = se.realisation.outputShapes.middleRows(6 * static_cast<int>(k), 3) * rates;
            const SimTK::Vec3 v = R_GF * SimTK::Vec3(e(0), e(1), e(2));
            if (v.norm() > best) {
                best = v.norm();
                where = se.realisation.outputNames[k];
                dir = v / best;
            }
        }
    }
    if (where.empty()) return "";
    return part + " elastic: largest at " + where + ", along " + axisWords(dir) + " (site)";
}

/// Dominant motion of the bodies of one part: translation or rotation and its
/// axis; for a part whose kinetic energy is mostly in its superelements'
/// modal coordinates, the largest elastic motion of their output points.
std::string describeMotion(const BuiltSystem& sys, const SimTK::State& sv, const std::string& part) {
    Eigen::Matrix3d T = Eigen::Matrix3d::Zero(), R = Eigen::Matrix3d::Zero();
    double et = 0, er = 0, eModes = 0;
    for (const auto& b : sys.bodies) {
        if (partOf(b) != part) continue;
        if (b.kind == BodyKind::SuperelementMode) {
            // The chain bodies' and sliders' motion is not the structure's
            // (docs/model-format.md): count their energy, describe the outputs.
            const SimTK::MobilizedBody& mb = sys.matter.getMobilizedBody(b.mobod);
            const SimTK::MassProperties mp = mb.getBodyMassProperties(sv);
            const SimTK::Vec3 vc = mb.findStationVelocityInGround(sv, mp.getMassCenter());
            const SimTK::Rotation& R_GB = mb.getBodyTransform(sv).R();
            const SimTK::Vec3 w = mb.getBodyAngularVelocity(sv);
            eModes += 0.5 * mp.getMass() * (~vc * vc) + 0.5 * (~w * (R_GB * (mp.calcCentralInertia() * (~R_GB * w))));
            continue;
        }
        const SimTK::MobilizedBody& mb = sys.matter.getMobilizedBody(b.mobod);
        const SimTK::MassProperties mp = mb.getBodyMassProperties(sv);
        const SimTK::Rotation& R_GB = mb.getBodyTransform(sv).R();
        const SimTK::Vec3 w = mb.getBodyAngularVelocity(sv);
        const SimTK::Vec3 vc = mb.findStationVelocityInGround(sv, mp.getMassCenter());
        const SimTK::Inertia Ic_B = mp.calcCentralInertia();
        const SimTK::Vec3 Iw = R_GB * (Ic_B * (~R_GB * w));
        et += 0.5 * mp.getMass() * (~vc * vc);
        er += 0.5 * (~w * Iw);
        Eigen::Vector3d v(vc[0], vc[1], vc[2]), ww(w[0], w[1], w[2]);
        T += mp.getMass() * v * v.transpose();
        R += ww * ww.transpose() * std::max(1e-30, (~w * Iw) / std::max(1e-300, ~w * w));
    }
    // Elastic kinetic energy of the superelement of this part (its mode
    // bodies' part is its name): 1/2 |zeta'|^2 (unit modal masses); the chain
    // bodies' energy (eModes) holds their rigid motion too.
    double eElastic = 0;
    for (const model::SuperelementInfo& se : sys.superelements)
        if (se.name == part) eElastic += 0.5 * model::superelementRates(sys.matter, se, sv).squaredNorm();
    if (eElastic > 0.5 * (et + er + eModes)) {
        const std::string elastic = describeElasticMotion(sys, sv, part);
        if (!elastic.empty()) return elastic;
    }
    const bool rotation = er > et;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(rotation ? R : T);
    Eigen::Vector3d d = es.eigenvectors().col(2);
    SimTK::Vec3 dir(d(0), d(1), d(2));
    return part + (rotation ? " rotation about " : " translation along ") + axisWords(dir) + " (site)";
}

/// Set the velocities u = shape and realize to Velocity (in place: a copied
/// State has no cache): body and station velocities are then a mode shape's
/// motion per unit coordinate.
void setMoving(const BuiltSystem& sys, SimTK::State& s, const Eigen::VectorXd& shape) {
    for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = shape(i);
    sys.system.realize(s, SimTK::Stage::Velocity);
}

}  // namespace

std::vector<BodyMotion> modeShapeMotions(const BuiltSystem& sys, const SimTK::State& s0,
                                         const Eigen::VectorXd& shape) {
    SimTK::State s = s0;
    setMoving(sys, s, shape);
    std::vector<BodyMotion> out;
    double maxT = 0;
    for (const auto& b : sys.bodies) {
        const SimTK::MobilizedBody& mb = sys.matter.getMobilizedBody(b.mobod);
        BodyMotion m;
        m.body = b.name;
        m.translation = mb.findStationVelocityInGround(s, mb.getBodyMassProperties(s).getMassCenter());
        m.rotation = mb.getBodyAngularVelocity(s);
        maxT = std::max(maxT, std::max(m.translation.norm(), 10.0 * m.rotation.norm()));
        out.push_back(m);
    }
    if (maxT > 0)
        for (auto& m : out) {
            m.translation /= maxT;
            m.rotation /= maxT;
        }
    return out;
}

ModeShapeDescription describeModeShape(const BuiltSystem& sys, const SimTK::State& s,
                                       const Eigen::VectorXd& shape) {
    ModeShapeDescription d;
    d.energyShare = kineticEnergyShares(sys, s, shape);
    auto best = std::max_element(d.energyShare.begin(), d.energyShare.end(),
                                 [](const auto& a, const auto& b) { return a.second < b.second; });
    if (best == d.energyShare.end()) return d;
    d.dominantPart = best->first;
    SimTK::State sv = s;
    setMoving(sys, sv, shape);
    d.label = describeMotion(sys, sv, best->first);
    return d;
}

double largestPointDisplacement(const BuiltSystem& sys, const SimTK::State& s0, const Eigen::VectorXd& shape,
                                std::string* where) {
    SimTK::State s = s0;
    setMoving(sys, s, shape);
    double best = 0;
    auto consider = [&](double v, const std::string& name) {
        if (v > best) {
            best = v;
            if (where) *where = name;
        }
    };
    for (const auto& b : sys.bodies) {
        if (b.kind != BodyKind::Link && b.kind != BodyKind::BeamNode) continue;
        // RMS displacement of the body's material: sqrt(|v_c|^2 + w' I_c w / m)
        // (a body turning about its own mass centre moves too).
        const SimTK::MobilizedBody& mb = sys.matter.getMobilizedBody(b.mobod);
        const SimTK::MassProperties mp = mb.getBodyMassProperties(s);
        if (!(mp.getMass() > 0)) continue;
        const SimTK::Vec3 vc = mb.findStationVelocityInGround(s, mp.getMassCenter());
        const SimTK::Vec3 w_B = ~mb.getBodyTransform(s).R() * mb.getBodyAngularVelocity(s);
        const double rotational = ~w_B * (mp.calcCentralInertia() * w_B) / mp.getMass();
        consider(std::sqrt(~vc * vc + std::max(0.0, rotational)), b.name);
    }
    for (const model::SuperelementInfo& se : sys.superelements) {
        const SimTK::MobilizedBody& ref = sys.matter.getMobilizedBody(se.reference);
        const SimTK::Rotation R_GF = ref.getBodyTransform(s).R() * se.X_LF.R();
        const Eigen::VectorXd rates = model::superelementRates(sys.matter, se, s);
        for (std::size_t k = 0; k < se.realisation.outputPositions_F.size(); ++k) {
            const Eigen::Vector3d e = se.realisation.outputShapes.middleRows(6 * static_cast<int>(k), 3) * rates;
            const SimTK::Vec3 v = ref.findStationVelocityInGround(s, se.X_LF * se.realisation.outputPositions_F[k]) +
                                  R_GF * SimTK::Vec3(e(0), e(1), e(2));
            consider(v.norm(), se.name + "/" + se.realisation.outputNames[k]);
        }
    }
    return best;
}

void addPointingGains(const BuiltSystem& sys, ModalResult& r, const AxisPose& pose) {
    if (!sys.spec().optics.present) return;
    const pointing::Optics optics = pointing::resolveOptics(sys);
    SimTK::State s = r.equilibrium.state;
    sys.system.realize(s, SimTK::Stage::Position);  // a copied State has no cache (Perturbation needs N)
    constexpr double kProbe = 1e-6;  // m of the largest point displacement: linear, far above round-off
    Perturbation perturb(sys, s);
    auto pe = [&](const Eigen::VectorXd& p) {
        const SimTK::State& t = perturb.positions(p);
        sys.system.realize(t, SimTK::Stage::Position);
        return pointing::pointingError(pointing::traceChiefRay(sys, optics, t).direction, pose.azimuth,
                                       pose.elevation);
    };
    for (Mode& m : r.modes) {
        const double largest = largestPointDisplacement(sys, s, m.shape);
        if (!(largest > 0)) continue;
        const Eigen::VectorXd step = m.shape * (kProbe / largest);
        const pointing::SkyOffset a = pe(step), b = pe(-step);
        m.pointingGainXel = (a.xel - b.xel) / (2 * kProbe);
        m.pointingGainEl = (a.el - b.el) / (2 * kProbe);
        m.hasPointingGain = true;
    }
}

double massWeightedMac(const Eigen::MatrixXd& M, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    const double ab = a.dot(M * b), aa = a.dot(M * a), bb = b.dot(M * b);
    if (aa <= 0 || bb <= 0) return 0.0;
    return ab * ab / (aa * bb);
}

std::map<std::string, double> kineticEnergyShares(const BuiltSystem& sys, const SimTK::State& s0,
                                                  const Eigen::VectorXd& u) {
    SimTK::State s = s0;
    setMoving(sys, s, u);
    std::map<std::string, double> share;
    double total = 0;
    for (const auto& b : sys.bodies) {
        const SimTK::MobilizedBody& mb = sys.matter.getMobilizedBody(b.mobod);
        const SimTK::MassProperties mp = mb.getBodyMassProperties(s);
        const SimTK::Rotation& R_GB = mb.getBodyTransform(s).R();
        const SimTK::Vec3 w = mb.getBodyAngularVelocity(s);
        const SimTK::Vec3 vc = mb.findStationVelocityInGround(s, mp.getMassCenter());
        const SimTK::Vec3 w_B = ~R_GB * w;
        const double ke = 0.5 * mp.getMass() * (~vc * vc) + 0.5 * (~w_B * (mp.calcCentralInertia() * w_B));
        share[partOf(b)] += ke;
        total += ke;
    }
    if (total > 0)
        for (auto& kv : share) kv.second /= total;
    return share;
}

ModalResult computeModes(const BuiltSystem& sys, const ModalOptions& opt) {
    Equilibrium eq = findEquilibrium(sys, opt.pose);
    MechanicalModel mech = linearizeMechanics(sys, eq.state);
    return calcModes(sys, std::move(eq), std::move(mech), opt.drives);
}

ModalResult calcModes(const BuiltSystem& sys, Equilibrium equilibrium, MechanicalModel mechanics,
                      DriveCondition drives) {
    ModalResult r;
    r.equilibrium = std::move(equilibrium);
    r.mechanics = std::move(mechanics);
    const int n = static_cast<int>(r.mechanics.M.rows());
    std::vector<bool> locked(n, false);
    if (drives == DriveCondition::Locked)
        for (const auto& d : sys.drives) locked[motorDof(sys, r.equilibrium.state, d)] = true;
    for (int i = 0; i < n; ++i)
        if (!locked[i]) r.activeDofs.push_back(i);
    const int m = static_cast<int>(r.activeDofs.size());
    if (m == 0) return r;

    Eigen::MatrixXd M(m, m), K(m, m), D(m, m);
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j) {
            M(i, j) = r.mechanics.M(r.activeDofs[i], r.activeDofs[j]);
            K(i, j) = r.mechanics.K(r.activeDofs[i], r.activeDofs[j]);
            D(i, j) = r.mechanics.D(r.activeDofs[i], r.activeDofs[j]);
        }
    // At an equilibrium of a conservative structure K is the Hessian of the
    // potential, symmetric up to finite-difference noise.
    const Eigen::MatrixXd Ks = 0.5 * (K + K.transpose());
    const Eigen::MatrixXd Ms = 0.5 * (M + M.transpose());
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Ks, Ms);
    if (es.info() != Eigen::Success) throw RunError("modal analysis: the generalized eigenproblem failed");

    for (int k = 0; k < m; ++k) {
        Mode mode;
        const double lambda = es.eigenvalues()(k);
        const double w = lambda > 0 ? std::sqrt(lambda) : 0.0;
        mode.frequencyHz = w / (2 * SimTK::Pi);
        Eigen::VectorXd phi = es.eigenvectors().col(k);  // M-normalised
        const double modalMass = phi.dot(Ms * phi);
        mode.dampingRatio = w > 0 ? phi.dot(D * phi) / (2 * w * modalMass) : 0.0;
        mode.shape = Eigen::VectorXd::Zero(n);
        for (int i = 0; i < m; ++i) mode.shape(r.activeDofs[i]) = phi(i);
        ModeShapeDescription d = describeModeShape(sys, r.equilibrium.state, mode.shape);
        mode.energyShare = std::move(d.energyShare);
        mode.dominantPart = std::move(d.dominantPart);
        mode.label = std::move(d.label);
        r.modes.push_back(std::move(mode));
    }
    return r;
}

}  // namespace boresight::linear
