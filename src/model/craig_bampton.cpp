// Craig-Bampton reduction of inline meshes and the realisation of a reduced
// superelement as mode bodies (docs/model-format.md, bs:superelement).
#include "src/model/craig_bampton.hpp"
#include "src/model/fe_beam.hpp"

#include <Eigen/SparseCholesky>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <sstream>

#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/model/spec.hpp"
#include "src/model/superelement_hdf5.hpp"

namespace boresight::model {

namespace {

constexpr int kDenseLimit = 600;          // interior DOF up to which the dense eigensolver is used
constexpr double kSymmetryTol = 1e-8;     // relative to the largest entry
constexpr double kFloatingTol = 1e-6;     // |K[:, rigid]| relative to the largest entry
constexpr double kRigidMassTol = 1e-3;    // rigid-body structure of M_rr, relative
constexpr double kShareMargin = 1e-3;     // smallest mass fraction left on a free reference

std::atomic<int> gReductions{0};

std::string where(const SuperelementSpec& se) { return "line " + std::to_string(se.line) + ": <bs:superelement name=\"" + se.name + "\">"; }

/// Content key of an inline superelement: everything the reduction depends on.
std::string contentKey(const SuperelementSpec& se) {
    std::ostringstream ss;
    ss.precision(17);
    ss << se.interfaceNode << '|' << se.modeCount << '|' << se.cutoffHz << '|';
    for (const auto& n : se.nodes) ss << n.name << ' ' << n.p_S << ';';
    ss << '|';
    for (const auto& b : se.beams)
        ss << b.name << ' ' << b.from << ' ' << b.to << ' ' << b.up << ' ' << b.section.area << ' ' << b.section.iy
           << ' ' << b.section.iz << ' ' << b.section.j << ' ' << b.section.shearY << ' ' << b.section.shearZ << ' '
           << b.material.young << ' ' << b.material.shear << ' ' << b.material.density << ' '
           << b.addedMassPerLength << ';';
    ss << '|';
    for (const auto& o : se.outputs) ss << o.name << ' ' << o.node << ';';
    return ss.str();
}

struct CacheEntry {
    std::string key;
    ReducedSuperelement value;
};
std::mutex gCacheMutex;
std::map<std::string, CacheEntry>& cache() {
    static std::map<std::string, CacheEntry> c;
    return c;
}

/// Rigid displacement fields about p_F: column k of the (6 nn) x 6 matrix is
/// the nodal motion for unit (tx, ty, tz, rx, ry, rz) of F.
Eigen::MatrixXd rigidFields(const std::vector<SimTK::Vec3>& p, const SimTK::Vec3& p_F) {
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(6 * static_cast<int>(p.size()), 6);
    for (std::size_t n = 0; n < p.size(); ++n) {
        const SimTK::Vec3 d = p[n] - p_F;
        const int r = 6 * static_cast<int>(n);
        for (int k = 0; k < 3; ++k) {
            T(r + k, k) = 1;
            T(r + 3 + k, 3 + k) = 1;
            SimTK::Vec3 e(0);
            e[k] = 1;
            const SimTK::Vec3 v = SimTK::cross(e, d);
            for (int i = 0; i < 3; ++i) T(r + i, 3 + k) = v[i];
        }
    }
    return T;
}

/// Lowest `count` (or all below cutoff) eigenpairs of K x = lambda M x.
void lowestModes(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M, int count,
                 double cutoffHz, Eigen::VectorXd& lambda, Eigen::MatrixXd& phi, const std::string& file,
                 const std::string& w) {
    const int n = static_cast<int>(K.rows());
    const double lambdaCut = cutoffHz > 0 ? std::pow(2 * SimTK::Pi * cutoffHz, 2) : 0;
    if (n <= kDenseLimit) {
        const Eigen::MatrixXd Kd(K), Md(M);
        Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kd, Md);
        if (es.info() != Eigen::Success) throw InputError(file, w, "eigen-solution of the fixed-interface mesh failed");
        int keep = n;
        if (cutoffHz > 0) keep = static_cast<int>((es.eigenvalues().array() <= lambdaCut).count());
        if (count > 0) keep = std::min(keep, count);
        lambda = es.eigenvalues().head(keep);
        phi = es.eigenvectors().leftCols(keep);
        return;
    }
    using OpType = Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse>;
    using BOpType = Spectra::SparseSymMatProd<double>;
    int nev = count > 0 ? count : 20;
    for (;;) {
        nev = std::min(nev, n - 1);
        OpType op(K, M);
        BOpType bop(M);
        const int ncv = std::min(n, std::max(2 * nev + 1, nev + 20));
        Spectra::SymGEigsShiftSolver<OpType, BOpType, Spectra::GEigsMode::ShiftInvert> eigs(op, bop, nev, ncv, 0.0);
        eigs.init();
        eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10);
        if (eigs.info() != Spectra::CompInfo::Successful)
            throw InputError(file, w, "the sparse eigen-solution of the fixed-interface mesh did not converge");
        Eigen::VectorXd ev = eigs.eigenvalues();
        Eigen::MatrixXd vec = eigs.eigenvectors();
        std::vector<int> order(ev.size());
        for (int i = 0; i < ev.size(); ++i) order[i] = i;
        std::sort(order.begin(), order.end(), [&](int a, int b) { return ev(a) < ev(b); });
        const bool enough = count > 0 || ev.maxCoeff() > lambdaCut || nev >= n - 1;
        if (!enough) {
            nev *= 2;
            continue;
        }
        int keep = static_cast<int>(ev.size());
        if (cutoffHz > 0) keep = static_cast<int>((ev.array() <= lambdaCut).count());
        if (count > 0) keep = std::min(keep, count);
        lambda.resize(keep);
        phi.resize(n, keep);
        for (int i = 0; i < keep; ++i) {
            lambda(i) = ev(order[i]);
            phi.col(i) = vec.col(order[i]);
        }
        return;
    }
}

/// Rigid-body parameters from a 6x6 rigid mass matrix in file order (t, r)
/// about F: mass, mass centre, inertia about F. Returns the relative residual
/// of the rigid structure.
double rigidParameters(const Eigen::Matrix<double, 6, 6>& Mrr, double& m, SimTK::Vec3& c, SimTK::Mat33& J) {
    m = Mrr.topLeftCorner<3, 3>().trace() / 3.0;
    const Eigen::Matrix3d Mtr = Mrr.topRightCorner<3, 3>();  // = m [c]x^T = -m [c]x
    const Eigen::Matrix3d cx = -0.5 * (Mtr - Mtr.transpose()) / m;
    c = SimTK::Vec3(cx(2, 1), cx(0, 2), cx(1, 0));
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) J(i, j) = 0.5 * (Mrr(3 + i, 3 + j) + Mrr(3 + j, 3 + i));
    Eigen::Matrix<double, 6, 6> R = Eigen::Matrix<double, 6, 6>::Zero();
    R.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
    R.topRightCorner<3, 3>() = -m * cx;
    R.bottomLeftCorner<3, 3>() = m * cx;
    R.bottomRightCorner<3, 3>() = Mrr.bottomRightCorner<3, 3>();
    return (R - Mrr).cwiseAbs().maxCoeff() / std::max(1e-300, Mrr.cwiseAbs().maxCoeff());
}

/// File order (t, r) -> Simbody order (r, t) for 6-row blocks.
Eigen::MatrixXd toSpatial(const Eigen::MatrixXd& A) {
    Eigen::MatrixXd B(A.rows(), A.cols());
    B.topRows(3) = A.middleRows(3, 3);
    B.middleRows(3, 3) = A.topRows(3);
    return B;
}

/// Inertia of a point mass m at p about the origin: m (|p|^2 1 - p p').
SimTK::Mat33 pointMassInertia(double m, const SimTK::Vec3& p) {
    return m * ((~p * p) * SimTK::Mat33(1) - p * ~p);
}

/// Inertia of a thin disc about its axis `axis` (unit): j about it, j/2 about diameters.
SimTK::Mat33 discInertia(double j, const SimTK::Vec3& axis) { return j * (0.5 * SimTK::Mat33(1) + 0.5 * axis * ~axis); }

bool validRigid(double m, const SimTK::Vec3& firstMoment, const SimTK::Mat33& J_F) {
    if (!(m > 0)) return false;
    const SimTK::Vec3 c = firstMoment / m;
    const SimTK::Mat33 Jc = J_F - pointMassInertia(m, c);
    Eigen::Matrix3d E;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) E(i, j) = 0.5 * (Jc(i, j) + Jc(j, i));
    Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(E).eigenvalues();
    const double tol = 1e-9 * std::max(1e-300, p.cwiseAbs().maxCoeff());
    return p.minCoeff() >= -tol && p(0) + p(1) >= p(2) - tol;
}

}  // namespace

int inlineReductionCount() { return gReductions.load(); }

void reduceSuperelements(ModelSpec& spec) {
    for (SuperelementSpec& se : spec.superelements) {
        const std::string w = where(se);
        ReducedSuperelement r;
        if (se.external) {
            r = readSuperelementHdf5(se.dataPath, w);
            if (se.dampingGiven && r.dampingRatio.size() == 0) r.dampingRatio = Eigen::VectorXd::Constant(std::max(0, r.nm()), se.dampingRatio);
            checkReduced(r, se.dataPath, w);
            // Select the requested output points by name.
            if (!se.outputs.empty() || !r.outputNames.empty()) {
                ReducedSuperelement sel = r;
                sel.outputNames.clear();
                sel.outputPositions.clear();
                sel.outputT.resize(6 * static_cast<int>(se.outputs.size()), r.M.rows());
                for (std::size_t k = 0; k < se.outputs.size(); ++k) {
                    const auto& o = se.outputs[k];
                    auto it = std::find(r.outputNames.begin(), r.outputNames.end(), o.node);
                    if (it == r.outputNames.end())
                        throw InputError(se.dataPath, "line " + std::to_string(o.line) + ": output '" + o.name + "'",
                                         "no output point '" + o.node + "' in the file (superelement '" + se.name + "')");
                    const int i = static_cast<int>(it - r.outputNames.begin());
                    sel.outputNames.push_back(o.name);
                    sel.outputPositions.push_back(r.outputPositions[i]);
                    sel.outputT.middleRows(6 * static_cast<int>(k), 6) = r.outputT.middleRows(6 * i, 6);
                }
                r = sel;
            }
        } else {
            r = reduceInline(se, spec.file);
            checkReduced(r, spec.file, w);
        }
        se.reduced = std::make_shared<const ReducedSuperelement>(std::move(r));
    }
}

ReducedSuperelement reduceInline(const SuperelementSpec& se, const std::string& file) {
    const std::string key = contentKey(se);
    const std::string h = sha256String(key);
    {
        std::lock_guard<std::mutex> lock(gCacheMutex);
        auto it = cache().find(h);
        if (it != cache().end() && it->second.key == key) return it->second.value;
    }
    const std::string w = where(se);
    if (se.modeCount <= 0 && !(se.cutoffHz > 0))
        throw InputError(file, w, "<modes> needs count > 0 or cutoff > 0");
    FeBeamModel fe = assembleBeamMesh(se, file);
    const int nn = static_cast<int>(fe.nodeNames.size());
    const int N = 6 * nn;
    const int ib = fe.nodeIndex.at(se.interfaceNode);
    // Interior numbering: all DOF except the interface node's.
    std::vector<int> interior;
    for (int d = 0; d < N; ++d)
        if (d / 6 != ib) interior.push_back(d);
    const int ni = static_cast<int>(interior.size());
    if (ni == 0) throw InputError(file, w, "the mesh has no node besides the interface node");
    std::vector<int> pos(N, -1);
    for (int k = 0; k < ni; ++k) pos[interior[k]] = k;
    std::vector<Eigen::Triplet<double>> tk, tm, tkb;
    for (int col = 0; col < N; ++col)
        for (Eigen::SparseMatrix<double>::InnerIterator it(fe.K, col); it; ++it) {
            const int r = static_cast<int>(it.row());
            if (pos[r] >= 0 && pos[col] >= 0) tk.emplace_back(pos[r], pos[col], it.value());
            if (pos[r] >= 0 && col / 6 == ib) tkb.emplace_back(pos[r], col % 6, it.value());
        }
    for (int col = 0; col < N; ++col)
        for (Eigen::SparseMatrix<double>::InnerIterator it(fe.M, col); it; ++it) {
            const int r = static_cast<int>(it.row());
            if (pos[r] >= 0 && pos[col] >= 0) tm.emplace_back(pos[r], pos[col], it.value());
        }
    Eigen::SparseMatrix<double> Kii(ni, ni), Mii(ni, ni), Kib(ni, 6);
    Kii.setFromTriplets(tk.begin(), tk.end());
    Mii.setFromTriplets(tm.begin(), tm.end());
    Kib.setFromTriplets(tkb.begin(), tkb.end());

    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(Kii);
    if (ldlt.info() != Eigen::Success || (ldlt.vectorD().array() <= 0).any())
        throw InputError(file, w, "the mesh clamped at the interface node is not stiff in every direction "
                                  "(singular stiffness: a mechanism or a node held only by collinear elements)");
    const Eigen::MatrixXd Psi = -ldlt.solve(Eigen::MatrixXd(Kib));

    Eigen::VectorXd lambda;
    Eigen::MatrixXd Phi;
    lowestModes(Kii, Mii, se.modeCount, se.cutoffHz, lambda, Phi, file, w);
    const int nm = static_cast<int>(lambda.size());
    if (nm == 0) throw InputError(file, w, "no internal mode below the cutoff frequency");
    for (int j = 0; j < nm; ++j) Phi.col(j) /= std::sqrt(Phi.col(j).dot(Mii * Phi.col(j)));

    // Full-length transformation T: x = [u_F; eta] -> all nodal DOF.
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(N, 6 + nm);
    for (int k = 0; k < 6; ++k) T(6 * ib + k, k) = 1;
    for (int r = 0; r < ni; ++r) {
        T.row(interior[r]).head(6) = Psi.row(r);
        T.row(interior[r]).tail(nm) = Phi.row(r);
    }
    ReducedSuperelement red;
    red.source = "inline";
    red.p_SF = se.nodes[ib].p_S;
    red.M = T.transpose() * (fe.M * T);
    red.M = 0.5 * (red.M + red.M.transpose());
    red.K = Eigen::MatrixXd::Zero(6 + nm, 6 + nm);
    red.K.bottomRightCorner(nm, nm) = lambda.asDiagonal();
    red.dampingRatio = Eigen::VectorXd::Constant(nm, se.dampingRatio);
    for (const auto& o : se.outputs) {
        auto it = fe.nodeIndex.find(o.node);
        if (it == fe.nodeIndex.end())
            throw InputError(file, "line " + std::to_string(o.line) + ": output '" + o.name + "'",
                             "unknown node '" + o.node + "' in superelement '" + se.name + "'");
        red.outputNames.push_back(o.name);
        red.outputPositions.push_back(se.nodes[it->second].p_S);
    }
    red.outputT.resize(6 * static_cast<int>(se.outputs.size()), 6 + nm);
    for (std::size_t k = 0; k < se.outputs.size(); ++k)
        red.outputT.middleRows(6 * static_cast<int>(k), 6) = T.middleRows(6 * fe.nodeIndex.at(se.outputs[k].node), 6);
    std::vector<SimTK::Vec3> p;
    for (const auto& n : se.nodes) p.push_back(n.p_S);
    const Eigen::MatrixXd Tr = rigidFields(p, red.p_SF);
    const Eigen::Matrix<double, 6, 6> Mrr = Tr.transpose() * (fe.M * Tr);
    double m;
    SimTK::Vec3 c;
    SimTK::Mat33 J;
    rigidParameters(Mrr, m, c, J);
    red.feNodes = nn;
    red.feDofs = N;
    red.feMass = m;
    red.feCom_S = red.p_SF + c;
    red.fixedInterfaceHz = lambda.cwiseSqrt() / (2 * SimTK::Pi);
    ++gReductions;
    std::lock_guard<std::mutex> lock(gCacheMutex);
    cache()[h] = {key, red};
    return red;
}

void checkReduced(const ReducedSuperelement& r, const std::string& file, const std::string& w) {
    const long n = r.M.rows();
    if (r.M.cols() != n || r.K.rows() != r.K.cols() || r.K.rows() != n)
        throw InputError(file, w, "size mismatch: M is " + std::to_string(r.M.rows()) + "x" +
                                      std::to_string(r.M.cols()) + ", K is " + std::to_string(r.K.rows()) + "x" +
                                      std::to_string(r.K.cols()) + " (both must be (6 + modes) square)");
    if (n < 7) throw InputError(file, w, "the matrices have no internal modal coordinate (size " + std::to_string(n) + " < 7)");
    if (!r.M.allFinite()) throw InputError(file, w, "M contains NaN or infinite entries");
    if (!r.K.allFinite()) throw InputError(file, w, "K contains NaN or infinite entries");
    const double mMax = r.M.cwiseAbs().maxCoeff(), kMax = r.K.cwiseAbs().maxCoeff();
    if ((r.M - r.M.transpose()).cwiseAbs().maxCoeff() > kSymmetryTol * mMax)
        throw InputError(file, w, "M is not symmetric");
    if ((r.K - r.K.transpose()).cwiseAbs().maxCoeff() > kSymmetryTol * kMax)
        throw InputError(file, w, "K is not symmetric");
    Eigen::LLT<Eigen::MatrixXd> llt(r.M);
    if (llt.info() != Eigen::Success) throw InputError(file, w, "M is not positive definite");
    if (r.K.leftCols(6).cwiseAbs().maxCoeff() > kFloatingTol * kMax)
        throw InputError(file, w, "rigid motion of the reference interface produces elastic forces "
                                  "(K[:, 0:6] must vanish for a one-interface Craig-Bampton model)");
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ks(r.K.bottomRightCorner(n - 6, n - 6));
    if (ks.eigenvalues().minCoeff() <= 0)
        throw InputError(file, w, "the modal stiffness is not positive definite (an internal mode without stiffness)");
    if (r.dampingRatio.size() != 0 && r.dampingRatio.size() != n - 6)
        throw InputError(file, w, "size mismatch: " + std::to_string(r.dampingRatio.size()) +
                                      " damping ratios for " + std::to_string(n - 6) + " modes");
    if (r.dampingRatio.size() && (!r.dampingRatio.allFinite() || (r.dampingRatio.array() < 0).any()))
        throw InputError(file, w, "damping ratios must be finite and >= 0");
    const long p = static_cast<long>(r.outputNames.size());
    if (r.outputT.rows() != 6 * p || (p > 0 && r.outputT.cols() != n) || r.outputPositions.size() != r.outputNames.size())
        throw InputError(file, w, "size mismatch: the output transformation must be (6 x points) x (6 + modes)");
    if (p > 0 && !r.outputT.allFinite()) throw InputError(file, w, "the output transformation contains NaN");
    double m;
    SimTK::Vec3 c;
    SimTK::Mat33 J;
    const double res = rigidParameters(r.M.topLeftCorner<6, 6>(), m, c, J);
    if (!(m > 0) || res > kRigidMassTol)
        throw InputError(file, w, "M[0:6, 0:6] is not the mass matrix of a rigid body about the interface");
}

Eigen::MatrixXd equalisingRotation(const Eigen::MatrixXd& P0) {
    const int n = static_cast<int>(P0.rows());
    Eigen::MatrixXd P = P0, Q = Eigen::MatrixXd::Identity(n, n);
    const double t = P.trace() / n;
    const double tol = 1e-14 * std::max(1e-300, std::abs(t)) ;
    std::vector<bool> done(n, false);
    for (int step = 0; step < n - 1; ++step) {
        int i = -1, j = -1;
        for (int k = 0; k < n; ++k) {
            if (done[k]) continue;
            if (P(k, k) > t + tol && (i < 0 || P(k, k) > P(i, i))) i = k;
            if (P(k, k) < t - tol && (j < 0 || P(k, k) < P(j, j))) j = k;
        }
        if (i < 0 || j < 0) break;
        // Rotation in the (i, j) plane making P(i, i) = t: with x = tan(theta),
        // (d - t) x^2 + 2 b x + (a - t) = 0 has a real root since (a - t)(d - t) < 0.
        const double a = P(i, i), d = P(j, j), b = P(i, j);
        const double x = (-b - std::sqrt(b * b - (a - t) * (d - t))) / (d - t);
        const double cs = 1.0 / std::sqrt(1 + x * x), sn = x * cs;
        Eigen::MatrixXd G = Eigen::MatrixXd::Identity(n, n);
        G(i, i) = cs;
        G(j, i) = sn;
        G(i, j) = -sn;
        G(j, j) = cs;
        P = G.transpose() * P * G;
        Q = Q * G;
        done[i] = true;
    }
    return Q;
}

void calcRigidMass(const ReducedSuperelement& r, double& mass, SimTK::Vec3& com_S) {
    SimTK::Vec3 c;
    SimTK::Mat33 J;
    rigidParameters(r.M.topLeftCorner<6, 6>(), mass, c, J);
    com_S = r.p_SF + c;
}

SuperelementRealisation realiseSuperelement(const ReducedSuperelement& r, double defaultDampingRatio,
                                            const SimTK::MassProperties& own, bool referenceFixed,
                                            const std::string& file, const std::string& w) {
    checkReduced(r, file, w);
    const int nm = r.nm();
    SuperelementRealisation out;
    const Eigen::Matrix<double, 6, 6> MrrFile = r.M.topLeftCorner<6, 6>();
    double m;
    SimTK::Vec3 c;
    SimTK::Mat33 J;
    rigidParameters(MrrFile, m, c, J);
    out.mass = m;
    out.com_F = c;

    // Internal coordinates: mass-normalised eigen-coordinates xi of (K_ee, M_ee).
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(r.K.bottomRightCorner(nm, nm),
                                                                 r.M.bottomRightCorner(nm, nm));
    const Eigen::VectorXd lambda = es.eigenvalues();
    const Eigen::MatrixXd Phi = es.eigenvectors();  // eta = Phi xi
    out.frequenciesHz = lambda.cwiseSqrt() / (2 * SimTK::Pi);
    Eigen::VectorXd zeta = Eigen::VectorXd::Constant(nm, defaultDampingRatio);
    if (r.dampingRatio.size() == nm) {
        // Ratios are given per file mode; the eigen-coordinates are the file's
        // modes when M_ee = I and K_ee diagonal (Craig-Bampton); otherwise
        // take each ratio from the file mode with the largest share.
        for (int k = 0; k < nm; ++k) {
            Eigen::Index imax;
            Phi.col(k).cwiseAbs().maxCoeff(&imax);
            zeta(k) = r.dampingRatio(imax);
        }
    }
    const Eigen::MatrixXd Lxi = toSpatial(r.M.topRightCorner(6, nm) * Phi);  // 6 x nm, spatial order
    const Eigen::Matrix<double, 6, 6> Mrr = toSpatial(toSpatial(MrrFile).transpose()).transpose();
    const Eigen::Matrix<double, 6, 6> MrrInv = Mrr.inverse();
    const Eigen::MatrixXd P = Lxi.transpose() * MrrInv * Lxi;
    out.participation = P.trace();
    if (!(out.participation > 1e-12))
        throw InputError(file, w, "the internal modes do not couple to the rigid motion of the body "
                                  "(M[0:6, 6:] = 0): no mass is attached to the modes");
    const Eigen::MatrixXd Q = equalisingRotation(P);
    const Eigen::MatrixXd L = Lxi * Q;
    const double s = out.participation;
    const double cj = s / nm;

    // Two realisations of the mode bodies (docs/model-format.md, "How a
    // superelement becomes bodies"): each needs I_j H_j = L_j and
    // H_j' I_j H_j = 1, and leaves M_rr - sum I_j on the reference.
    //  - proportional: I_j = c_j M_rr (scaled copies of the whole body);
    //    sum = s M_rr.
    //  - lean: I_j a point mass between the mass centre and the central
    //    axis of the momentum L_j plus a disc for the angular momentum about
    //    it, the two sharing the modal mass, placed and split to take the
    //    least; a translation-like coordinate costs about its translational
    //    effective mass.
    // The proportional one is used when it is exact (kappa = 1); otherwise
    // the one that stays exact, or is least scaled, on this reference.
    const SimTK::Vec3 ownFirst = own.getMass() * own.getMassCenter();
    const SimTK::Mat33 ownJ(own.getUnitInertia().asSymMat33() * own.getMass());
    struct Lean {
        double m = 0;
        SimTK::Vec3 p{0};
        SimTK::Mat33 Jp{0};     // about p
        SimTK::Vec3 w{0}, v0{0};  // hinge at kappa = 1: angular velocity, velocity of the point at F's origin
    };
    std::vector<Lean> lean(nm);
    bool leanPossible = true;
    double leanMass = 0;
    SimTK::Vec3 leanFirst(0);
    SimTK::Mat33 leanJ(0);    // about F
    {
        const SimTK::Mat33 Jc = J - pointMassInertia(m, c);
        const double T = std::max(1e-300, Jc(0, 0) + Jc(1, 1) + Jc(2, 2));
        constexpr int kPlacements = 20;   // mass-centre positions tried between c and the central axis
        for (int j = 0; j < nm && leanPossible; ++j) {
            const SimTK::Vec3 a(L(0, j), L(1, j), L(2, j)), b(L(3, j), L(4, j), L(5, j));
            const double bn = b.norm();
            Lean& l = lean[j];
            if (!(a.norm() > 0) && !(bn > 0)) {
                leanPossible = false;   // not coupled (the equalising rotation prevents it)
                break;
            }
            if (a.norm() * std::sqrt(m / T) > 1e6 * bn) {
                // (Nearly) pure angular momentum: a disc spinning about the axis
                // of a through c, holding the whole modal mass (j = |a|^2), with
                // a token mass at c that does not move.
                const double an = a.norm();
                const double jd = an * an;
                const SimTK::Vec3 ah = a / an;
                l.p = c;
                l.m = 1e-9 * m;
                l.Jp = discInertia(jd, ah);
                l.w = a / jd;
                l.v0 = -SimTK::cross(l.w, l.p);
            } else {
                // The body: mass m_j at p plus a disc about the angular momentum
                // about p, a_p = a - p x b (principal moments j, j/2, j/2), sharing
                // the unit modal mass: |b|^2 / m_j + |a_p|^2 / j = 1. Its cost, the
                // mass and the inertia about c it takes, relative to the body's,
                // m_j (1/m + 2 |p - c|^2 / T) + 2 j / T = A / (1 - beta) + B / beta,
                // is least at beta = sqrt(B) / (sqrt(A) + sqrt(B)): cost
                // (sqrt(A) + sqrt(B))^2. p is chosen on the segment from c to the
                // central axis of the momentum (p* = b x a / |b|^2, where a_p is
                // only the pitch part).
                const SimTK::Vec3 pStar = SimTK::cross(b, a) / (bn * bn);
                double best = std::numeric_limits<double>::infinity();
                for (int k = 0; k <= kPlacements; ++k) {
                    const double t = double(k) / kPlacements;
                    const SimTK::Vec3 p = c + t * (pStar - c);
                    const SimTK::Vec3 ap = a - SimTK::cross(p, b);
                    const double d2 = (p - c).normSqr();
                    const double A = bn * bn * (1 / m + 2 * d2 / T), B = 2 * ap.normSqr() / T;
                    const double cost = std::pow(std::sqrt(A) + std::sqrt(B), 2);
                    if (!(cost < best)) continue;
                    best = cost;
                    const double beta = std::sqrt(B) / (std::sqrt(A) + std::sqrt(B));
                    l = Lean();
                    l.p = p;
                    l.m = bn * bn / (1 - beta);
                    const SimTK::Vec3 vc = b / l.m;
                    if (beta > 0) {
                        const double apn = ap.norm();
                        const double jd = apn * apn / beta;
                        const SimTK::Vec3 ah = ap / apn;
                        l.Jp = discInertia(jd, ah);
                        l.w = ap / jd;   // J_p w = a_p for the disc about a_p
                    }
                    l.v0 = vc - SimTK::cross(l.w, l.p);
                }
            }
            leanMass += l.m;
            leanFirst += l.m * l.p;
            leanJ += l.Jp + pointMassInertia(l.m, l.p);
        }
    }
    auto proportionalValid = [&](double kappa) {
        const double f = 1 - kappa * s;
        return validRigid(own.getMass() + f * m, ownFirst + f * m * c, ownJ + f * J);
    };
    auto leanValid = [&](double kappa) {
        return validRigid(own.getMass() + m - kappa * leanMass, ownFirst + m * c - kappa * leanFirst,
                          ownJ + J - kappa * leanJ);
    };
    // Largest kappa in (0, 1] leaving a valid rigid inertia on the reference.
    auto largestKappa = [&](const auto& valid) {
        if (valid(1.0)) return 1.0;
        double lo = 0, hi = 1;
        for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            (valid(mid) ? lo : hi) = mid;
        }
        return lo * (1 - kShareMargin);
    };
    double kappa = 1;
    bool useLean = false;
    if (!referenceFixed && !proportionalValid(1.0)) {
        kappa = largestKappa(proportionalValid);
        if (leanPossible) {
            const double kLean = largestKappa(leanValid);
            if (kLean > kappa) {
                kappa = kLean;
                useLean = true;
            }
        }
    }
    out.couplingScale = std::sqrt(kappa);
    if (referenceFixed && !proportionalValid(1.0)) {
        out.shareMass = 0;  // irrelevant on a site-fixed reference
    } else if (useLean) {
        out.shareMass = m - kappa * leanMass;
        const SimTK::Vec3 first = m * c - kappa * leanFirst;
        out.shareCom_F = std::abs(out.shareMass) > 1e-12 * m ? first / out.shareMass : c;
        out.shareInertia_F = J - kappa * leanJ;
    } else {
        const double f = 1 - kappa * s;
        out.shareMass = f * m;
        out.shareCom_F = c;
        out.shareInertia_F = f * J;
    }

    for (int j = 0; j < nm; ++j) {
        ModeBody b;
        SimTK::MassProperties mp_F;
        Eigen::Matrix<double, 6, 1> H;
        if (useLean) {
            const Lean& l = lean[j];
            const SimTK::Mat33 J_F = kappa * (l.Jp + pointMassInertia(l.m, l.p));
            mp_F = SimTK::MassProperties(kappa * l.m, l.p, SimTK::Inertia(SimTK::SymMat33(J_F)));
            // H = I^-1 (sqrt(kappa) L_j) for the body's spatial inertia I = kappa I_j.
            const double sc = std::sqrt(kappa) / kappa;
            for (int k = 0; k < 3; ++k) {
                H(k) = sc * l.w[k];
                H(3 + k) = sc * l.v0[k];
            }
        } else {
            const double mj = kappa * cj * m;
            H = MrrInv * L.col(j) * (std::sqrt(kappa) / (kappa * cj));
            mp_F = SimTK::MassProperties(mj, c, SimTK::Inertia(SimTK::SymMat33(kappa * cj * J)));
        }
        const SimTK::Vec3 wv(H(0), H(1), H(2)), v(H(3), H(4), H(5));
        const double wn = wv.norm();
        const double size = std::max(1.0, (c.norm() + std::sqrt(J.trace() / m)));
        SimTK::Transform X_FA;
        if (wn * size < 1e-9 * v.norm()) {
            b.slider = true;
            b.scale = 1.0 / v.norm();
            X_FA = SimTK::Transform(SimTK::Rotation(SimTK::UnitVec3(v), SimTK::XAxis), SimTK::Vec3(0));
        } else {
            b.scale = 1.0 / wn;
            const SimTK::Vec3 axis = wv / wn;
            const SimTK::Vec3 point = SimTK::cross(wv, v) / (wn * wn);
            b.pitch = (~wv * v) / (wn * wn);
            X_FA = SimTK::Transform(SimTK::Rotation(SimTK::UnitVec3(axis), SimTK::ZAxis), point);
        }
        b.X_FA = X_FA;
        b.massProps_A = mp_F.calcTransformedMassProps(X_FA);
        out.modes.push_back(b);
    }
    out.K = Q.transpose() * lambda.asDiagonal() * Q;
    Eigen::VectorXd d(nm);
    for (int k = 0; k < nm; ++k) d(k) = 2 * zeta(k) * std::sqrt(lambda(k));
    out.D = Q.transpose() * d.asDiagonal() * Q;
    const int p = static_cast<int>(r.outputNames.size());
    out.outputShapes = p ? Eigen::MatrixXd(r.outputT.rightCols(nm) * Phi * Q) : Eigen::MatrixXd(0, nm);
    for (int k = 0; k < p; ++k) out.outputPositions_F.push_back(r.outputPositions[k] - r.p_SF);
    out.outputNames = r.outputNames;
    return out;
}

}  // namespace boresight::model
