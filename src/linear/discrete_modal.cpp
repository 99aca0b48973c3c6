#include "src/linear/discrete_modal.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <stdexcept>

#include "src/common/error.hpp"

namespace boresight::linear {

namespace {
int findName(const std::vector<std::string>& names, const std::string& name, const char* what) {
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<int>(i);
    throw std::invalid_argument(std::string("discrete modal model has no ") + what + " '" + name + "'");
}
}  // namespace

int DiscreteModalModel::input(const std::string& name) const { return findName(inputs, name, "input"); }
int DiscreteModalModel::output(const std::string& name) const { return findName(outputs, name, "output"); }

Eigen::Matrix3d calcModeTransition(double omega2, double damping, double h) {
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    A(0, 1) = 1.0;
    A(1, 0) = -omega2;
    A(1, 1) = -damping;
    A(1, 2) = 1.0;
    return (A * h).exp();
}

DiscreteModalModel discretizeModal(const ModalPlant& p, double T) {
    if (!(T > 0) || !std::isfinite(T)) throw std::invalid_argument("discretizeModal: sample period must be > 0");
    const int m = p.numModes();
    DiscreteModalModel d;
    d.samplePeriod = T;
    for (Eigen::VectorXd* v : {&d.a11, &d.a12, &d.a21, &d.a22, &d.g1, &d.g2}) v->resize(m);
    for (int i = 0; i < m; ++i) {
        const Eigen::Matrix3d E = calcModeTransition(p.omega2(i), p.damping(i), T);
        d.a11(i) = E(0, 0);
        d.a12(i) = E(0, 1);
        d.a21(i) = E(1, 0);
        d.a22(i) = E(1, 1);
        d.g1(i) = E(0, 2);
        d.g2(i) = E(1, 2);
    }
    d.Bm = p.Bm;
    d.Cx.resize(p.numOutputs(), 2 * m);
    for (int i = 0; i < m; ++i) {
        d.Cx.col(2 * i) = p.Cqm.col(i);
        d.Cx.col(2 * i + 1) = p.Cvm.col(i);
    }
    d.Dstatic = p.Dstatic;
    d.Phi = p.Phi;
    d.residualPositions = p.residualPositions;
    d.y0 = p.y0;
    d.inputs = p.inputs;
    d.outputs = p.outputs;
    return d;
}

Eigen::VectorXd DiscreteModalModel::calcSteadyOutputs(const Eigen::VectorXd& u) const {
    if (u.size() != numInputs()) throw std::invalid_argument("calcSteadyOutputs: input size");
    const Eigen::VectorXd g = Bm * u;
    Eigen::VectorXd x(2 * numModes());
    for (int i = 0; i < numModes(); ++i) {
        // x = Ad x + gamma g  =>  (I - Ad) x = gamma g
        Eigen::Matrix2d IA;
        IA << 1 - a11(i), -a12(i), -a21(i), 1 - a22(i);
        const double det = IA.determinant();
        if (!(std::abs(det) > 1e-14)) throw RunError("steady state: mode " + std::to_string(i) + " has no static stiffness");
        x.segment<2>(2 * i) = IA.inverse() * (Eigen::Vector2d(g1(i), g2(i)) * g(i));
    }
    return Cx * x + Dstatic * u;
}

ModalStepper::ModalStepper(DiscreteModalModel model) : model_(std::move(model)) {
    const int m = model_.numModes();
    x_ = Eigen::VectorXd::Zero(2 * m);
    g_ = Eigen::VectorXd::Zero(m);
    y_ = Eigen::VectorXd::Zero(model_.numOutputs());
    uLast_ = Eigen::VectorXd::Zero(model_.numInputs());
}

void ModalStepper::reset() {
    x_.setZero();
    y_.setZero();
    uLast_.setZero();
    steps_ = 0;
}

void ModalStepper::setState(const Eigen::VectorXd& x) {
    if (x.size() != x_.size()) throw std::invalid_argument("ModalStepper::setState: state size");
    x_ = x;
    y_.noalias() = model_.Cx * x_;
    uLast_.setZero();
}

const Eigen::VectorXd& ModalStepper::step(const Eigen::VectorXd& u) {
    const DiscreteModalModel& d = model_;
    if (u.size() != d.numInputs()) throw std::invalid_argument("ModalStepper::step: input size");
    g_.noalias() = d.Bm * u;
    const int m = d.numModes();
    double* x = x_.data();
    const double *a11 = d.a11.data(), *a12 = d.a12.data(), *a21 = d.a21.data(), *a22 = d.a22.data();
    const double *g1 = d.g1.data(), *g2 = d.g2.data(), *g = g_.data();
    for (int i = 0; i < m; ++i) {
        const double e = x[2 * i], v = x[2 * i + 1];
        x[2 * i] = a11[i] * e + a12[i] * v + g1[i] * g[i];
        x[2 * i + 1] = a21[i] * e + a22[i] * v + g2[i] * g[i];
    }
    y_.noalias() = d.Cx * x_;
    y_.noalias() += d.Dstatic * u;
    uLast_ = u;
    ++steps_;
    return y_;
}

void ModalStepper::calcPositions(Eigen::VectorXd& p) const {
    const int m = model_.numModes();
    p.resize(model_.Phi.rows());
    p.setZero();
    for (int i = 0; i < m; ++i) p += model_.Phi.col(i) * x_(2 * i);
    p.noalias() += model_.residualPositions * uLast_;
}

}  // namespace boresight::linear
