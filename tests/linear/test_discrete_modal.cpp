// The modal reduction and its exact per-mode discretisation on synthetic
// second-order plants: against the matrix exponential of the full continuous
// system, the static response against K^-1, the cut-off, the measure of the
// dropped damping coupling, and a stepper that allocates nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

#include "src/common/error.hpp"
#include "src/linear/discrete_modal.hpp"
#include "src/linear/modal_plant.hpp"
#include "src/lti/statespace.hpp"

#include "support/count_allocations.hpp"

namespace boresight::linear {
namespace {

constexpr double kExactTolerance = 1e-12;        // relative, per-mode vs full matrix exponential, one period
constexpr double kAccumulatedTolerance = 1e-11;  // relative, the same over 400 periods (rounding accumulates)
constexpr double kStaticTolerance = 1e-10;  // relative, DC gain vs K^-1 (conditioning of the eigenvectors)

/// Random plant: M = A A' + n I, K = s C'C (C of rank n or n - 1: one rigid
/// mode), D = alpha M + beta K (classical) or a random SPD matrix.
SecondOrderPlant syntheticPlant(int n, bool rigidMode, bool classicalDamping, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    auto random = [&](int r, int c) {
        Eigen::MatrixXd X(r, c);
        for (int i = 0; i < r; ++i)
            for (int j = 0; j < c; ++j) X(i, j) = U(rng);
        return X;
    };
    SecondOrderPlant p;
    const Eigen::MatrixXd A = random(n, n);
    p.M = A * A.transpose() + n * Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd C = random(rigidMode ? n - 1 : n, n);
    p.K = 2e4 * C.transpose() * C;  // frequencies of about 0.1-10 Hz
    if (classicalDamping) {
        p.D = 0.05 * p.M + 2e-4 * p.K;
    } else {
        const Eigen::MatrixXd R = random(n, n);
        p.D = 0.3 * (R * R.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n));
    }
    p.B = random(n, 3);
    p.Cq = random(4, n);
    p.Cv = random(4, n);
    p.y0 = Eigen::VectorXd::Zero(4);
    p.inputs = {"u0", "u1", "u2"};
    p.outputs = {"y0", "y1", "y2", "y3"};
    return p;
}

/// The whole plant as a continuous first-order system, state (p, p').
lti::StateSpace fullStateSpace(const SecondOrderPlant& p) {
    const int n = p.dofs();
    const Eigen::MatrixXd Minv = p.M.ldlt().solve(Eigen::MatrixXd::Identity(n, n));
    lti::StateSpace s;
    s.A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    s.A.topRightCorner(n, n).setIdentity();
    s.A.bottomLeftCorner(n, n) = -Minv * p.K;
    s.A.bottomRightCorner(n, n) = -Minv * p.D;
    s.B = Eigen::MatrixXd::Zero(2 * n, p.numInputs());
    s.B.bottomRows(n) = Minv * p.B;
    s.C.resize(p.numOutputs(), 2 * n);
    s.C << p.Cq, p.Cv;
    s.D = Eigen::MatrixXd::Zero(p.numOutputs(), p.numInputs());
    return s;
}

/// A deterministic, broadband input sequence held per period.
Eigen::VectorXd inputAt(int k, int inputs) {
    Eigen::VectorXd u(inputs);
    for (int j = 0; j < inputs; ++j) u(j) = std::sin(0.37 * k * (j + 1) + j) + 0.5 * std::cos(1.91 * k + 2.0 * j);
    return u;
}

TEST(DiscreteModal, PerModeUpdateEqualsTheMatrixExponentialOfTheFullSystem) {
    const double T = 0.005;
    for (bool rigid : {false, true}) {
        const SecondOrderPlant p = syntheticPlant(12, rigid, true, 7);
        ModalReductionOptions opt;
        opt.cutoffHz = std::numeric_limits<double>::infinity();
        const ModalPlant modal = reduceModal(p, opt);
        ASSERT_EQ(modal.numModes(), 12);
        EXPECT_EQ(modal.truncatedModes, 0);
        int rigidModes = 0;
        for (bool r : modal.rigidBody) rigidModes += r;
        EXPECT_EQ(rigidModes, rigid ? 1 : 0);
        EXPECT_LT(modal.maxDampingCoupling, 1e-10) << "classical damping is diagonal in the modes";

        const lti::StateSpace full = lti::discretizeZoh(fullStateSpace(p), T);
        const DiscreteModalModel discrete = discretizeModal(modal, T);
        // One period from arbitrary states (p, p') = (Phi eta, Phi eta').
        std::mt19937 rng(17);
        std::normal_distribution<double> N(0.0, 1.0);
        ModalStepper one(discrete);
        for (int trial = 0; trial < 20; ++trial) {
            Eigen::VectorXd xm(2 * modal.numModes());
            for (int i = 0; i < xm.size(); ++i) xm(i) = N(rng);
            Eigen::VectorXd x = Eigen::VectorXd::Zero(full.states());
            for (int i = 0; i < modal.numModes(); ++i) {
                x.head(p.dofs()) += modal.Phi.col(i) * xm(2 * i);
                x.tail(p.dofs()) += modal.Phi.col(i) * xm(2 * i + 1);
            }
            const Eigen::VectorXd u = inputAt(trial, 3);
            one.setState(xm);
            const Eigen::VectorXd yFull = full.C * (full.A * x + full.B * u);
            const Eigen::VectorXd y = one.step(u);
            EXPECT_LT((y - yFull).cwiseAbs().maxCoeff() / yFull.cwiseAbs().maxCoeff(), kExactTolerance)
                << "one period, trial " << trial << (rigid ? " with" : " without") << " a rigid-body mode";
        }
        // A long response from rest: rounding accumulates (measured: 2e-14
        // after one period, 2.5e-12 after 400).
        ModalStepper stepper(discrete);
        Eigen::VectorXd x = Eigen::VectorXd::Zero(full.states());
        double worst = 0, scale = 0;
        for (int k = 0; k < 400; ++k) {
            const Eigen::VectorXd u = inputAt(k, 3);
            x = full.A * x + full.B * u;
            const Eigen::VectorXd yFull = full.C * x;
            const Eigen::VectorXd& y = stepper.step(u);
            worst = std::max(worst, (y - yFull).cwiseAbs().maxCoeff());
            scale = std::max(scale, yFull.cwiseAbs().maxCoeff());
        }
        ASSERT_GT(scale, 0);
        EXPECT_LT(worst / scale, kAccumulatedTolerance) << (rigid ? "with" : "without") << " a rigid-body mode";
    }
}

TEST(DiscreteModal, RigidBodyModeIsAnExactDoubleIntegrator) {
    const SecondOrderPlant p = syntheticPlant(6, true, true, 3);
    const ModalPlant modal = reduceModal(p);
    int i = -1;
    for (int k = 0; k < modal.numModes(); ++k)
        if (modal.rigidBody[k]) i = k;
    ASSERT_GE(i, 0);
    EXPECT_EQ(modal.omega2(i), 0.0);
    const double T = 0.01;
    const DiscreteModalModel d = discretizeModal(modal, T);
    // With damping d: eta' = (1 - e^{-dT}) / d per unit force, eta = (T - eta') / d.
    const double c = modal.damping(i);
    const double g2 = c > 0 ? -std::expm1(-c * T) / c : T;
    const double g1 = c > 0 ? (T - g2) / c : T * T / 2;
    EXPECT_NEAR(d.a11(i), 1.0, 1e-15);
    EXPECT_NEAR(d.a21(i), 0.0, 1e-15);
    EXPECT_NEAR(d.a22(i), std::exp(-c * T), 1e-15);
    EXPECT_NEAR(d.g2(i) / g2, 1.0, 1e-12);
    EXPECT_NEAR(d.g1(i) / g1, 1.0, 1e-9);  // T - g2 cancels: relative rounding of ~eps T / (c T)^2
}

TEST(DiscreteModal, StaticCorrectionMakesTheStaticResponseExact) {
    const SecondOrderPlant p = syntheticPlant(16, false, true, 11);
    const Eigen::MatrixXd exact = p.Cq * p.K.ldlt().solve(p.B);  // static outputs per unit input
    const Eigen::VectorXd u = inputAt(3, 3);
    ModalReductionOptions opt;
    const ModalPlant all = reduceModal(p, {std::numeric_limits<double>::infinity(), true, 1e-3});
    opt.cutoffHz = 0.5 * (all.allFrequenciesHz(5) + all.allFrequenciesHz(6));  // keep 6 of 16 modes
    const ModalPlant corrected = reduceModal(p, opt);
    ASSERT_EQ(corrected.numModes(), 6);
    EXPECT_EQ(corrected.truncatedModes, 10);
    opt.staticCorrection = false;
    const ModalPlant plain = reduceModal(p, opt);
    const double T = 0.01;
    const Eigen::VectorXd yExact = exact * u;
    const double scale = yExact.cwiseAbs().maxCoeff();
    const Eigen::VectorXd yCorrected = discretizeModal(corrected, T).calcSteadyOutputs(u);
    const Eigen::VectorXd yPlain = discretizeModal(plain, T).calcSteadyOutputs(u);
    EXPECT_LT((yCorrected - yExact).cwiseAbs().maxCoeff() / scale, kStaticTolerance);
    EXPECT_GT((yPlain - yExact).cwiseAbs().maxCoeff() / scale, 1e-3) << "truncation alone must miss the statics";
    // The stepper held at u settles there (every mode has d_i >= 0.05 1/s:
    // its transient decays at least by e^-25 in 1000 s).
    ModalStepper stepper(discretizeModal(corrected, T));
    for (int k = 0; k < 100000; ++k) stepper.step(u);
    EXPECT_LT((stepper.getOutputs() - yExact).cwiseAbs().maxCoeff() / scale, 1e-7);
}

TEST(DiscreteModal, NonClassicalDampingCouplingIsMeasured) {
    const SecondOrderPlant p = syntheticPlant(8, false, false, 5);
    const ModalPlant modal = reduceModal(p, {std::numeric_limits<double>::infinity(), true, 1e-3});
    EXPECT_GT(modal.maxDampingCoupling, 0.01);
    EXPECT_GT(modal.maxEigenvalueShift, 0.0);
    const SecondOrderPlant q = syntheticPlant(8, false, true, 5);
    const ModalPlant classical = reduceModal(q, {std::numeric_limits<double>::infinity(), true, 1e-3});
    EXPECT_LT(classical.maxEigenvalueShift, 1e-10);
}

TEST(DiscreteModal, CutoffKeepsTheModesBelowIt) {
    const SecondOrderPlant p = syntheticPlant(10, true, true, 9);
    const ModalPlant all = reduceModal(p, {std::numeric_limits<double>::infinity(), true, 1e-3});
    for (double cutoff : {0.5, 2.0, 5.0, 40.0}) {
        int below = 0;
        for (int k = 0; k < all.allFrequenciesHz.size(); ++k) below += all.allFrequenciesHz(k) < cutoff;
        const ModalPlant r = reduceModal(p, {cutoff, true, 1e-3});
        EXPECT_EQ(r.numModes(), below) << cutoff << " Hz";
        EXPECT_EQ(r.numModes() + r.truncatedModes, 10);
        for (int i = 0; i < r.numModes(); ++i) EXPECT_LT(r.frequencyHz(i), cutoff);
    }
    for (double bad : {0.0, -1.0, std::nan("")}) EXPECT_THROW(reduceModal(p, {bad, true, 1e-3}), InputError) << bad;
}

TEST(DiscreteModal, StepAllocatesNothing) {
#ifdef BORESIGHT_TEST_ASAN
    ASSERT_NE(kAllocationHookInstalled, 0) << "the sanitizer's allocation hook could not be installed";
#endif
    const SecondOrderPlant p = syntheticPlant(20, true, true, 13);
    ModalStepper stepper(discretizeModal(reduceModal(p, {8.0, true, 1e-3}), 0.005));
    const Eigen::VectorXd u = inputAt(1, 3);
    stepper.step(u);
    gAllocations = 0;
    gCountAllocations = true;
    double sum = 0;
    for (int k = 0; k < 1000; ++k) sum += stepper.step(u)(0);
    gCountAllocations = false;
    EXPECT_EQ(gAllocations, 0);
    EXPECT_TRUE(std::isfinite(sum));
    // The counter itself works.
    gAllocations = 0;
    gCountAllocations = true;
    Eigen::VectorXd* v = new Eigen::VectorXd(100);
    gCountAllocations = false;
    delete v;
    EXPECT_GE(gAllocations, 1);
}

}  // namespace
}  // namespace boresight::linear
