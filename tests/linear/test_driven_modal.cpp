// The drive stage in the exact modal discretisation (src/linear/driven_modal):
// every mode with a first-order lag per drive and a command switching inside
// the period, against the matrix exponential of the whole continuous system
// (modes, lag states, held inputs as constant states), piece by piece.
#include <gtest/gtest.h>

#include <unsupported/Eigen/MatrixFunctions>

#include <random>

#include "src/linear/driven_modal.hpp"

using namespace boresight;
using linear::DriveStage;

namespace {

constexpr double kExact = 1e-11;   // relative, over 300 periods (rounding accumulates)

/// A modal plant with m modes (one rigid-body mode), inputs: drive az, a held
/// load, drive el; outputs 3.
linear::ModalPlant randomPlant(int m, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uni(-1, 1);
    linear::ModalPlant p;
    p.omega2.resize(m);
    p.damping.resize(m);
    p.rigidBody.assign(static_cast<std::size_t>(m), false);
    for (int i = 0; i < m; ++i) {
        const double w = i == 0 ? 0.0 : 2 * M_PI * (0.5 + 7.0 * i);
        p.omega2(i) = w * w;
        p.damping(i) = i == 0 ? 0.0 : 2 * 0.02 * w;
        p.rigidBody[static_cast<std::size_t>(i)] = i == 0;
    }
    const int nIn = 3, nOut = 3, nu = m + 2;
    p.Bm = Eigen::MatrixXd::NullaryExpr(m, nIn, [&]() { return uni(rng); });
    p.Cqm = Eigen::MatrixXd::NullaryExpr(nOut, m, [&]() { return uni(rng); });
    p.Cvm = Eigen::MatrixXd::NullaryExpr(nOut, m, [&]() { return 0.1 * uni(rng); });
    p.Dstatic = Eigen::MatrixXd::NullaryExpr(nOut, nIn, [&]() { return 1e-3 * uni(rng); });
    p.Phi = Eigen::MatrixXd::NullaryExpr(nu, m, [&]() { return uni(rng); });
    p.residualPositions = Eigen::MatrixXd::Zero(nu, nIn);
    p.y0 = Eigen::VectorXd::Zero(nOut);
    p.inputs = {"az.torque", "load", "el.torque"};
    p.outputs = {"y0", "y1", "y2"};
    return p;
}

/// Reference: z = (eta, eta', tau_az, tau_el, r_az, r_el, u_load), one
/// exponential per piece of the period.
struct Reference {
    Eigen::MatrixXd A;
    int m;
    std::vector<DriveStage> drives;
    Eigen::VectorXd z;
    Reference(const linear::ModalPlant& p, const std::vector<DriveStage>& d) : m(p.numModes()), drives(d) {
        const int n = 2 * m + 5;
        A = Eigen::MatrixXd::Zero(n, n);
        for (int i = 0; i < m; ++i) {
            A(i, m + i) = 1;
            A(m + i, i) = -p.omega2(i);
            A(m + i, m + i) = -p.damping(i);
            A(m + i, 2 * m) = p.Bm(i, 0);       // tau_az
            A(m + i, 2 * m + 1) = p.Bm(i, 2);   // tau_el
            A(m + i, 2 * m + 4) = p.Bm(i, 1);   // load
        }
        for (int j = 0; j < 2; ++j) {
            const double lag = d[static_cast<std::size_t>(j)].lagS;
            A(2 * m + j, 2 * m + j) = -1 / lag;
            A(2 * m + j, 2 * m + 2 + j) = 1 / lag;
        }
        z = Eigen::VectorXd::Zero(n);
    }
    void step(double T, double load, const Eigen::Vector2d& cmd) {
        z(2 * m + 4) = load;
        std::vector<std::pair<double, int>> events;
        for (int j = 0; j < 2; ++j) events.push_back({drives[static_cast<std::size_t>(j)].switchFraction, j});
        std::sort(events.begin(), events.end());
        double t = 0;
        for (auto [f, j] : events) {
            if (f > t) {
                z = (A * ((f - t) * T)).exp() * z;
                t = f;
            }
            z(2 * m + 2 + j) = cmd(j);
        }
        z = (A * ((1 - t) * T)).exp() * z;
    }
};

}  // namespace

TEST(DrivenModal, MatchesTheContinuousSystemWithLagAndSwitchingInsideThePeriod) {
    const linear::ModalPlant p = randomPlant(6, 7);
    const double T = 0.005;
    const std::vector<DriveStage> drives = {{0, 0.003, 0.2}, {2, 0.0011, 0.55}};
    linear::DrivenModalStepper stepper(linear::discretizeDriven(p, T, drives));
    Reference ref(p, drives);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> uni(-1, 1);
    double worst = 0, scale = 0;
    for (int k = 0; k < 300; ++k) {
        const double load = uni(rng);
        const Eigen::Vector2d cmd(uni(rng), uni(rng));
        Eigen::VectorXd held(1);
        held << load;
        stepper.step(held, cmd);
        ref.step(T, load, cmd);
        const int m = p.numModes();
        for (int i = 0; i < m; ++i) {
            worst = std::max({worst, std::abs(stepper.getState()(2 * i) - ref.z(i)),
                              std::abs(stepper.getState()(2 * i + 1) - ref.z(m + i)) * T});
            scale = std::max({scale, std::abs(ref.z(i)), std::abs(ref.z(m + i)) * T});
        }
        for (int j = 0; j < 2; ++j) {
            EXPECT_NEAR(stepper.getDriveTorques()(j), ref.z(2 * m + j), kExact);
        }
    }
    ASSERT_GT(scale, 0);
    EXPECT_LT(worst / scale, kExact);
    RecordProperty("relative_error", std::to_string(worst / scale));
}

TEST(DrivenModal, WithoutLagOrDelayItIsTheZeroOrderHold) {
    // lag 0 and fraction 0: the drive torque is the command held over the
    // period, so the driven stepper equals ModalStepper-like ZOH of all inputs.
    const linear::ModalPlant p = randomPlant(5, 11);
    const double T = 0.004;
    linear::DrivenModalStepper driven(linear::discretizeDriven(p, T, {{0, 0.0, 0.0}, {2, 0.0, 0.0}}));
    const linear::DrivenModalModel none = linear::discretizeDriven(p, T, {});
    linear::DrivenModalStepper held(none);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> uni(-1, 1);
    for (int k = 0; k < 200; ++k) {
        const double a = uni(rng), b = uni(rng), c = uni(rng);
        Eigen::VectorXd h1(1), h3(3), cmd(2), none0(0);
        h1 << b;
        h3 << a, b, c;
        cmd << a, c;
        const Eigen::VectorXd y1 = driven.step(h1, cmd);
        const Eigen::VectorXd y2 = held.step(h3, none0);
        EXPECT_LT((y1 - y2).norm(), 1e-13 * (1 + y2.norm())) << "period " << k;
    }
}

TEST(DrivenModal, RefusesBadDriveStages) {
    const linear::ModalPlant p = randomPlant(3, 1);
    EXPECT_THROW(linear::discretizeDriven(p, 0.005, {{5, 0, 0}}), std::invalid_argument);
    EXPECT_THROW(linear::discretizeDriven(p, 0.005, {{0, 0, 0}, {0, 0, 0}}), std::invalid_argument);
    EXPECT_THROW(linear::discretizeDriven(p, 0.005, {{0, -1, 0}}), std::invalid_argument);
    EXPECT_THROW(linear::discretizeDriven(p, 0.005, {{0, 0, 1.0}}), std::invalid_argument);
    EXPECT_THROW(linear::discretizeDriven(p, 0.0, {}), std::invalid_argument);
}
