// Inline FE meshes of <bs:superelement>: 3-D two-node Timoshenko frame
// elements (Przemieniecki stiffness with shear parameter phi = 12 EI /
// (kappa G A l^2)) and consistent mass (cubic Hermite translation, linear
// axial and torsion; rotary inertia of bending neglected).
#include <cmath>
#include <functional>
#include <numeric>
#include <set>
#include <sstream>

#include "src/common/error.hpp"
#include "src/model/craig_bampton.hpp"
#include "src/model/fe_beam.hpp"

namespace boresight::model {

namespace {

std::string where(const SuperelementSpec& se, const std::string& what, int line) {
    return "line " + std::to_string(line) + ": <bs:superelement name=\"" + se.name + "\"> " + what;
}

/// Local 12x12 matrices in element axes, DOF (ux uy uz rx ry rz) x 2 nodes.
void elementMatrices(const SeBeamSpec& b, double l, Eigen::Matrix<double, 12, 12>& k,
                     Eigen::Matrix<double, 12, 12>& m) {
    const SectionSpec& sec = b.section;
    const MaterialSpec& mat = b.material;
    k.setZero();
    m.setZero();
    auto put = [](Eigen::Matrix<double, 12, 12>& A, const std::vector<int>& idx, const Eigen::MatrixXd& sub) {
        for (std::size_t a = 0; a < idx.size(); ++a)
            for (std::size_t c = 0; c < idx.size(); ++c) A(idx[a], idx[c]) += sub(a, c);
    };
    Eigen::Matrix2d bar;
    bar << 1, -1, -1, 1;
    put(k, {0, 6}, mat.young * sec.area / l * bar);
    put(k, {3, 9}, mat.shear * sec.j / l * bar);
    auto bend = [&](double EI, double kappa) {
        const double phi = kappa > 0 ? 12.0 * EI / (kappa * mat.shear * sec.area * l * l) : 0.0;
        Eigen::Matrix4d s;
        s << 12, 6 * l, -12, 6 * l, 6 * l, (4 + phi) * l * l, -6 * l, (2 - phi) * l * l, -12, -6 * l, 12, -6 * l,
            6 * l, (2 - phi) * l * l, -6 * l, (4 + phi) * l * l;
        return Eigen::Matrix4d(EI / (l * l * l * (1 + phi)) * s);
    };
    const Eigen::Vector4d flip(1, -1, 1, -1);  // x-z plane: w' = -ry
    put(k, {1, 5, 7, 11}, bend(mat.young * sec.iz, sec.shearY));
    put(k, {2, 4, 8, 10}, flip.asDiagonal() * bend(mat.young * sec.iy, sec.shearZ) * flip.asDiagonal());

    const double mu = mat.density * sec.area + b.addedMassPerLength;
    Eigen::Matrix2d lin;
    lin << 2, 1, 1, 2;
    put(m, {0, 6}, mu * l / 6.0 * lin);
    put(m, {3, 9}, mat.density * (sec.iy + sec.iz) * l / 6.0 * lin);
    Eigen::Matrix4d h;
    h << 156, 22 * l, 54, -13 * l, 22 * l, 4 * l * l, 13 * l, -3 * l * l, 54, 13 * l, 156, -22 * l, -13 * l,
        -3 * l * l, -22 * l, 4 * l * l;
    h *= mu * l / 420.0;
    put(m, {1, 5, 7, 11}, h);
    put(m, {2, 4, 8, 10}, flip.asDiagonal() * h * flip.asDiagonal());
}

}  // namespace

FeBeamModel assembleBeamMesh(const SuperelementSpec& se, const std::string& file) {
    FeBeamModel fe;
    for (const auto& n : se.nodes) {
        if (fe.nodeIndex.count(n.name))
            throw InputError(file, where(se, "node '" + n.name + "'", n.line), "duplicate node name");
        fe.nodeIndex[n.name] = static_cast<int>(fe.nodeNames.size());
        fe.nodeNames.push_back(n.name);
    }
    const int nn = static_cast<int>(fe.nodeNames.size());
    if (se.beams.empty()) throw InputError(file, where(se, "", se.line), "the mesh has no <beam> elements");
    if (!fe.nodeIndex.count(se.interfaceNode))
        throw InputError(file, where(se, "<interface>", se.interfaceLine),
                         "unknown interface node '" + se.interfaceNode + "'");

    std::vector<int> parent(nn);
    std::iota(parent.begin(), parent.end(), 0);
    std::function<int(int)> root = [&](int a) { return parent[a] == a ? a : parent[a] = root(parent[a]); };
    std::vector<bool> used(nn, false);

    std::vector<Eigen::Triplet<double>> tk, tm;
    std::set<std::string> beamNames;
    for (const auto& b : se.beams) {
        const std::string w = where(se, "beam '" + b.name + "'", b.line);
        if (!beamNames.insert(b.name).second) throw InputError(file, w, "duplicate beam name");
        for (const std::string* n : {&b.from, &b.to})
            if (!fe.nodeIndex.count(*n)) throw InputError(file, w, "unknown node '" + *n + "'");
        const int a = fe.nodeIndex[b.from], c = fe.nodeIndex[b.to];
        if (a == c) throw InputError(file, w, "connects node '" + b.from + "' to itself");
        const struct {
            const char* name;
            double v;
        } positive[] = {{"area", b.section.area},    {"iy", b.section.iy},       {"iz", b.section.iz},
                        {"j", b.section.j},          {"young", b.material.young}, {"shear", b.material.shear},
                        {"density", b.material.density}};
        for (const auto& p : positive)
            if (!(p.v > 0) || !std::isfinite(p.v))
                throw InputError(file, w, std::string(p.name) + " must be positive and finite");
        if (!(b.section.shearY >= 0) || !(b.section.shearZ >= 0) || !(b.addedMassPerLength >= 0))
            throw InputError(file, w, "shear factors and added mass must be >= 0");
        const SimTK::Vec3 d = se.nodes[c].p_S - se.nodes[a].p_S;
        const double l = d.norm();
        if (!(l > 0)) throw InputError(file, w, "nodes '" + b.from + "' and '" + b.to + "' coincide (zero length)");
        const SimTK::Vec3 x = d / l;
        SimTK::Vec3 zc = b.up - (~b.up * x) * x;
        if (zc.norm() < 1e-9 * std::max(1.0, b.up.norm())) zc = SimTK::UnitVec3(x).perp().asVec3();
        const SimTK::Vec3 z = zc / zc.norm();
        const SimTK::Vec3 y = SimTK::cross(z, x);
        Eigen::Matrix3d R;  // columns: local axes in S
        R << x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2];
        Eigen::Matrix<double, 12, 12> T = Eigen::Matrix<double, 12, 12>::Zero();
        for (int blk = 0; blk < 4; ++blk) T.block<3, 3>(3 * blk, 3 * blk) = R.transpose();  // local = R' global
        Eigen::Matrix<double, 12, 12> k, m;
        elementMatrices(b, l, k, m);
        const Eigen::Matrix<double, 12, 12> kg = T.transpose() * k * T, mg = T.transpose() * m * T;
        const int dof[2] = {6 * a, 6 * c};
        for (int i = 0; i < 12; ++i)
            for (int j = 0; j < 12; ++j) {
                const int gi = dof[i / 6] + i % 6, gj = dof[j / 6] + j % 6;
                if (kg(i, j) != 0) tk.emplace_back(gi, gj, kg(i, j));
                if (mg(i, j) != 0) tm.emplace_back(gi, gj, mg(i, j));
            }
        used[a] = used[c] = true;
        parent[root(a)] = root(c);
    }
    for (int i = 0; i < nn; ++i) {
        const SeNodeSpec& n = se.nodes[i];
        if (!used[i])
            throw InputError(file, where(se, "node '" + n.name + "'", n.line),
                             "free node: no <beam> element uses it (its stiffness matrix would be singular)");
        if (root(i) != root(fe.nodeIndex[se.interfaceNode]))
            throw InputError(file, where(se, "node '" + n.name + "'", n.line),
                             "not connected to the interface node '" + se.interfaceNode +
                                 "' through beam elements (a free sub-mesh)");
    }
    fe.K.resize(6 * nn, 6 * nn);
    fe.M.resize(6 * nn, 6 * nn);
    fe.K.setFromTriplets(tk.begin(), tk.end());
    fe.M.setFromTriplets(tm.begin(), tm.end());
    return fe;
}

}  // namespace boresight::model
