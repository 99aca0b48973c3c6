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
// Participation c_j (the fraction of a coordinate's unit modal mass that moves
// with the rigid body) below which it counts as uncoupled: its coupling is
// dropped (the modal mass is off by at most this, the gravity load by sqrt of
// it), so that no chain hinge moves its bodies more than 1/sqrt(c_j) = 1e4
// times the deformation it stands for.
constexpr double kCoupledTol = 1e-8;
constexpr double kGroundModeMass = 1e-6;  // token mass of an uncoupled coordinate's ground slider, relative to the body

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

void calcRigidMass(const ReducedSuperelement& r, double& mass, SimTK::Vec3& com_S) {
    SimTK::Vec3 c;
    SimTK::Mat33 J;
    rigidParameters(r.M.topLeftCorner<6, 6>(), mass, c, J);
    com_S = r.p_SF + c;
}

SuperelementRealisation realiseSuperelement(const ReducedSuperelement& r, double defaultDampingRatio,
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

    // The chain realisation (docs/model-format.md, "How a superelement
    // becomes bodies"). In the eigen-basis of P = L' M_rr^-1 L (eigenvalues
    // c_1 >= c_2 >= ..., in [0, 1) since the whole mass matrix is positive
    // definite; at most 6 are non-zero, L having 6 rows) the coupled
    // coordinates zeta_1..zeta_n are the hinges of a chain from the
    // reference: hinge j with the spatial axis a_j = M_rr^-1 l_j / c_j, the
    // body after hinge k carrying (c_k - c_{k+1}) M_rr (a scaled copy of the
    // rigid body; c_{n+1} = 0) and the reference keeping (1 - c_1) M_rr. The
    // bodies downstream of hinge j carry c_j M_rr and move with a_j, so the
    // coupling is c_j M_rr a_j = l_j, the modal mass a_j' c_j M_rr a_j = 1 and
    // the cross terms a_i' c_j M_rr a_j = l_i' M_rr^-1 l_j / c_i = 0: exact, with
    // positive masses, on any reference. The uncoupled coordinates (l_j = 0)
    // cannot sit below the reference at all (any body there moves with it):
    // they are sliders from the ground, horizontal so that gravity does no work
    // on them, with a token mass kGroundModeMass * m and the modal coordinate
    // scaled to unit modal mass.
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> pe(0.5 * (P + P.transpose()));
    const Eigen::VectorXd cAsc = pe.eigenvalues();
    Eigen::MatrixXd Q(nm, nm);
    Eigen::VectorXd cj(nm);
    for (int k = 0; k < nm; ++k) {   // descending
        Q.col(k) = pe.eigenvectors().col(nm - 1 - k);
        cj(k) = std::max(0.0, cAsc(nm - 1 - k));
    }
    const Eigen::MatrixXd L = Lxi * Q;
    int nc = 0;   // coupled coordinates
    while (nc < nm && nc < 6 && cj(nc) > kCoupledTol) ++nc;
    if (!(cj(0) < 1))
        throw InputError(file, w, "the mass matrix is not positive definite: the internal modes carry more than "
                                  "the whole body's rigid mass (largest participation " + std::to_string(cj(0)) + ")");
    out.couplingScale = 1;
    out.coupledModes = nc;
    out.shareMass = (1 - cj(0)) * m;
    out.shareCom_F = c;
    out.shareInertia_F = (1 - cj(0)) * J;
    const double size = std::max(1.0, (c.norm() + std::sqrt(J.trace() / m)));
    for (int j = 0; j < nm; ++j) {
        ModeBody b;
        if (j >= nc) {
            b.parent = ModeBody::kGround;
            b.slider = true;
            const double mu = kGroundModeMass * m;
            b.scale = std::sqrt(mu);
            b.X_FA = SimTK::Transform();
            b.massProps_A = SimTK::MassProperties(mu, SimTK::Vec3(0), SimTK::Inertia(0));
            out.modes.push_back(b);
            continue;
        }
        b.parent = j == 0 ? ModeBody::kReference : j - 1;
        const Eigen::Matrix<double, 6, 1> H = MrrInv * L.col(j) / cj(j);
        const double share = cj(j) - (j + 1 < nc ? cj(j + 1) : 0.0);
        const SimTK::MassProperties mp_F(share * m, c, SimTK::Inertia(SimTK::SymMat33(share * J)));
        const SimTK::Vec3 wv(H(0), H(1), H(2)), v(H(3), H(4), H(5));
        const double wn = wv.norm();
        if (wn * size < 1e-9 * v.norm()) {
            b.slider = true;
            b.scale = 1.0 / v.norm();
            b.X_FA = SimTK::Transform(SimTK::Rotation(SimTK::UnitVec3(v), SimTK::XAxis), SimTK::Vec3(0));
        } else {
            b.scale = 1.0 / wn;
            const SimTK::Vec3 axis = wv / wn;
            const SimTK::Vec3 point = SimTK::cross(wv, v) / (wn * wn);
            b.pitch = (~wv * v) / (wn * wn);
            b.X_FA = SimTK::Transform(SimTK::Rotation(SimTK::UnitVec3(axis), SimTK::ZAxis), point);
        }
        b.massProps_A = mp_F.calcTransformedMassProps(b.X_FA);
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
