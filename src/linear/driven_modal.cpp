#include "src/linear/driven_modal.hpp"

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
        Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
        A(0, 1) = 1.0;
        A(1, 0) = -p.omega2(i);
        A(1, 1) = -p.damping(i);
        A(1, 2) = 1.0;
        const Eigen::Matrix3d E = (A * h).exp();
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
            B.topLeftCorner<2, 2>() = A.topLeftCorner<2, 2>();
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
            double xe = a11[i] * e + a12[i] * v + g1[i] * g[i];
            double xv = a21[i] * e + a22[i] * v + g2[i] * g[i];
            for (int j = 0; j < nd; ++j) {
                const double b = d.Bdrive(i, j);
                xe += b * (pc.rf1[j](i) * tau_(j) + pc.ri1[j](i) * r_(j));
                xv += b * (pc.rf2[j](i) * tau_(j) + pc.ri2[j](i) * r_(j));
            }
            x[2 * i] = xe;
            x[2 * i + 1] = xv;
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
