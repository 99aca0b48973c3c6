#include "src/linear/driven_modal.hpp"

#include "src/linear/discrete_modal.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace boresight::linear {

namespace {

DrivenModalModel::Piece makePiece(const ModalPlant& p, const std::vector<DriveStage>& drives, double h) {
    const int m = p.numModes();
    const std::size_t nd = drives.size();
    DrivenModalModel::Piece pc;
    pc.duration = h;
    for (Eigen::VectorXd* v : {&pc.a11, &pc.a12, &pc.a21, &pc.a22, &pc.g1, &pc.g2}) v->resize(m);
    pc.rf1.assign(nd, Eigen::VectorXd::Zero(m));
    pc.rf2 = pc.ri1 = pc.ri2 = pc.rf1;
    pc.decay.assign(nd, 0.0);
    for (std::size_t j = 0; j < nd; ++j)
        pc.decay[j] = drives[j].lagS > 0 ? std::exp(-h / drives[j].lagS) : 0.0;
    for (int i = 0; i < m; ++i) {
        const Eigen::Matrix3d E = calcModeTransition(p.omega2(i), p.damping(i), h);
        pc.a11(i) = E(0, 0);
        pc.a12(i) = E(0, 1);
        pc.a21(i) = E(1, 0);
        pc.a22(i) = E(1, 1);
        pc.g1(i) = E(0, 2);
        pc.g2(i) = E(1, 2);
        for (std::size_t j = 0; j < nd; ++j) {
            if (!(drives[j].lagS > 0)) {
                // No lag: the torque is the input, held over the piece.
                pc.ri1[j](i) = E(0, 2);
                pc.ri2[j](i) = E(1, 2);
                continue;
            }
            Eigen::Matrix4d B = Eigen::Matrix4d::Zero();
            B(0, 1) = 1.0;
            B(1, 0) = -p.omega2(i);
            B(1, 1) = -p.damping(i);
            B(1, 2) = 1.0;
            B(2, 2) = -1.0 / drives[j].lagS;
            B(2, 3) = 1.0 / drives[j].lagS;
            const Eigen::Matrix4d F = (B * h).exp();
            pc.rf1[j](i) = F(0, 2);
            pc.rf2[j](i) = F(1, 2);
            pc.ri1[j](i) = F(0, 3);
            pc.ri2[j](i) = F(1, 3);
        }
    }
    return pc;
}

}  // namespace

DrivenModalModel discretizeDriven(const ModalPlant& p, double T, const std::vector<DriveStage>& drives) {
    if (!(T > 0) || !std::isfinite(T)) throw std::invalid_argument("discretizeDriven: sample period must be > 0");
    const int nIn = p.numInputs();
    std::vector<bool> isDrive(static_cast<std::size_t>(nIn), false);
    for (const DriveStage& d : drives) {
        if (d.input < 0 || d.input >= nIn || isDrive[static_cast<std::size_t>(d.input)])
            throw std::invalid_argument("discretizeDriven: drive input out of range or given twice");
        if (!(d.lagS >= 0) || !std::isfinite(d.lagS)) throw std::invalid_argument("discretizeDriven: lag must be >= 0");
        if (!(d.switchFraction >= 0 && d.switchFraction < 1))
            throw std::invalid_argument("discretizeDriven: switching fraction must be in [0, 1)");
        isDrive[static_cast<std::size_t>(d.input)] = true;
    }
    DrivenModalModel dm;
    dm.samplePeriod = T;
    dm.modes = p.numModes();
    dm.drives = drives;
    for (int k = 0; k < nIn; ++k)
        if (!isDrive[static_cast<std::size_t>(k)]) dm.heldInputs.push_back(k);
    // Cut the period at the switching instants.
    std::vector<double> cuts{0.0};
    for (const DriveStage& d : drives) cuts.push_back(d.switchFraction);
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    cuts.push_back(1.0);
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
        DrivenModalModel::Piece pc = makePiece(p, drives, (cuts[c + 1] - cuts[c]) * T);
        for (std::size_t j = 0; j < drives.size(); ++j)
            if (drives[j].switchFraction == cuts[c]) pc.switching.push_back(static_cast<int>(j));
        dm.pieces.push_back(std::move(pc));
    }
    const int nh = static_cast<int>(dm.heldInputs.size()), nd = static_cast<int>(drives.size());
    dm.Bheld.resize(dm.modes, nh);
    dm.Dheld.resize(p.numOutputs(), nh);
    dm.Rheld.resize(p.Phi.rows(), nh);
    for (int k = 0; k < nh; ++k) {
        dm.Bheld.col(k) = p.Bm.col(dm.heldInputs[k]);
        dm.Dheld.col(k) = p.Dstatic.col(dm.heldInputs[k]);
        dm.Rheld.col(k) = p.residualPositions.col(dm.heldInputs[k]);
    }
    dm.Bdrive.resize(dm.modes, nd);
    dm.Ddrive.resize(p.numOutputs(), nd);
    dm.Rdrive.resize(p.Phi.rows(), nd);
    for (int j = 0; j < nd; ++j) {
        dm.Bdrive.col(j) = p.Bm.col(drives[j].input);
        dm.Ddrive.col(j) = p.Dstatic.col(drives[j].input);
        dm.Rdrive.col(j) = p.residualPositions.col(drives[j].input);
    }
    for (DrivenModalModel::Piece& pc : dm.pieces) {
        const std::size_t n = static_cast<std::size_t>(nd * dm.modes);
        pc.bf1.assign(n, 0.0);
        pc.bf2 = pc.bi1 = pc.bi2 = pc.bf1;
        for (int j = 0; j < nd; ++j)
            for (int i = 0; i < dm.modes; ++i) {
                const std::size_t k = static_cast<std::size_t>(j * dm.modes + i);
                const double b = dm.Bdrive(i, j);
                pc.bf1[k] = b * pc.rf1[static_cast<std::size_t>(j)](i);
                pc.bf2[k] = b * pc.rf2[static_cast<std::size_t>(j)](i);
                pc.bi1[k] = b * pc.ri1[static_cast<std::size_t>(j)](i);
                pc.bi2[k] = b * pc.ri2[static_cast<std::size_t>(j)](i);
            }
    }
    dm.Cx.resize(p.numOutputs(), 2 * dm.modes);
    for (int i = 0; i < dm.modes; ++i) {
        dm.Cx.col(2 * i) = p.Cqm.col(i);
        dm.Cx.col(2 * i + 1) = p.Cvm.col(i);
    }
    dm.Phi = p.Phi;
    dm.y0 = p.y0;
    dm.outputs = p.outputs;
    return dm;
}

void DrivenModalModel::keepHeldInputs(const std::vector<int>& positions) {
    const int n = static_cast<int>(heldInputs.size());
    std::vector<int> kept;
    Eigen::MatrixXd B(Bheld.rows(), static_cast<Eigen::Index>(positions.size()));
    Eigen::MatrixXd D(Dheld.rows(), B.cols()), R(Rheld.rows(), B.cols());
    for (std::size_t k = 0; k < positions.size(); ++k) {
        const int j = positions[k];
        if (j < 0 || j >= n) throw std::invalid_argument("keepHeldInputs: position out of range");
        kept.push_back(heldInputs[static_cast<std::size_t>(j)]);
        B.col(static_cast<Eigen::Index>(k)) = Bheld.col(j);
        D.col(static_cast<Eigen::Index>(k)) = Dheld.col(j);
        R.col(static_cast<Eigen::Index>(k)) = Rheld.col(j);
    }
    heldInputs = std::move(kept);
    Bheld = std::move(B);
    Dheld = std::move(D);
    Rheld = std::move(R);
}

DrivenModalStepper::DrivenModalStepper(DrivenModalModel model) : model_(std::move(model)) {
    x_ = Eigen::VectorXd::Zero(2 * model_.modes);
    g_ = Eigen::VectorXd::Zero(model_.modes);
    y_ = Eigen::VectorXd::Zero(model_.Cx.rows());
    tau_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model_.drives.size()));
    r_ = tau_;
    heldLast_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model_.heldInputs.size()));
}

void DrivenModalStepper::reset() {
    x_.setZero();
    y_.setZero();
    tau_.setZero();
    r_.setZero();
    heldLast_.setZero();
}

const Eigen::VectorXd& DrivenModalStepper::step(const Eigen::VectorXd& held, const Eigen::VectorXd& command) {
    const DrivenModalModel& d = model_;
    if (held.size() != heldLast_.size() || command.size() != tau_.size())
        throw std::invalid_argument("DrivenModalStepper::step: input size");
    g_.noalias() = d.Bheld * held;
    const int m = d.modes;
    const int nd = static_cast<int>(d.drives.size());
    double* x = x_.data();
    const double* g = g_.data();
    for (const DrivenModalModel::Piece& pc : d.pieces) {
        for (int j : pc.switching) {
            r_(j) = command(j);
            if (!(d.drives[static_cast<std::size_t>(j)].lagS > 0)) tau_(j) = r_(j);
        }
        const double *a11 = pc.a11.data(), *a12 = pc.a12.data(), *a21 = pc.a21.data(), *a22 = pc.a22.data();
        const double *g1 = pc.g1.data(), *g2 = pc.g2.data();
        for (int i = 0; i < m; ++i) {
            const double e = x[2 * i], v = x[2 * i + 1];
            x[2 * i] = a11[i] * e + a12[i] * v + g1[i] * g[i];
            x[2 * i + 1] = a21[i] * e + a22[i] * v + g2[i] * g[i];
        }
        for (int j = 0; j < nd; ++j) {
            const double tj = tau_(j), rj = r_(j);
            const std::size_t o = static_cast<std::size_t>(j * m);
            const double *f1 = pc.bf1.data() + o, *f2 = pc.bf2.data() + o, *i1 = pc.bi1.data() + o,
                         *i2 = pc.bi2.data() + o;
            for (int i = 0; i < m; ++i) {
                x[2 * i] += f1[i] * tj + i1[i] * rj;
                x[2 * i + 1] += f2[i] * tj + i2[i] * rj;
            }
        }
        for (int j = 0; j < nd; ++j)
            if (d.drives[static_cast<std::size_t>(j)].lagS > 0)
                tau_(j) = pc.decay[j] * tau_(j) + (1 - pc.decay[j]) * r_(j);
    }
    y_.noalias() = d.Cx * x_;
    y_.noalias() += d.Dheld * held;
    y_.noalias() += d.Ddrive * tau_;
    heldLast_ = held;
    return y_;
}

void DrivenModalStepper::calcPositions(Eigen::VectorXd& p) const {
    p.resize(model_.Phi.rows());
    p.setZero();
    for (int i = 0; i < model_.modes; ++i) p += model_.Phi.col(i) * x_(2 * i);
    p.noalias() += model_.Rheld * heldLast_;
    p.noalias() += model_.Rdrive * tau_;
}

}  // namespace boresight::linear
