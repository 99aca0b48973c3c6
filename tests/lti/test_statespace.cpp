// Discretisation and frequency response against closed forms and each other.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>

#include "src/lti/statespace.hpp"

namespace boresight::lti {
namespace {

using cd = std::complex<double>;

constexpr double kZohTolRel = 1e-10;          // zero-order-hold discretisation vs closed form
constexpr double kExactTol = 1e-12;           // responses that are exact up to rounding
constexpr double kModalVsDenseTolRel = 1e-8;  // modal frequency responder vs dense solve

StateSpace firstOrder(double a) {
    StateSpace s;
    s.A = Eigen::MatrixXd::Constant(1, 1, -a);
    s.B = Eigen::MatrixXd::Constant(1, 1, 1.0);
    s.C = Eigen::MatrixXd::Constant(1, 1, 1.0);
    s.D = Eigen::MatrixXd::Zero(1, 1);
    return s;
}

TEST(Discretize, ZohOfFirstOrderWithFractionalDelayMatchesModifiedZTransform) {
    // G(s) = e^{-s tau}/(s + a), tau = (d + m') T with 0 < m' < 1. The
    // modified z-transform of the ZOH equivalent (Franklin & Powell) is
    //   G(z) = z^{-d} (b1 z + b2) / (a z (z - e^{-aT})),
    //   b1 = 1 - e^{-a(1-m')T},  b2 = e^{-a(1-m')T} - e^{-aT}.
    const double a = 3.0, T = 0.01;
    for (double tau : {0.0, 0.004, 0.01, 0.0237}) {
        StateSpace d = discretizeZoh(firstOrder(a), T, tau);
        const int whole = static_cast<int>(std::floor(tau / T + 1e-12));
        const double frac = tau / T - whole;
        for (double f : {0.1, 1.0, 10.0, 40.0}) {
            const cd z = std::exp(cd(0, 2 * M_PI * f * T));
            cd expected;
            if (frac < 1e-12) {
                expected = std::pow(z, -whole) * (1 - std::exp(-a * T)) / (a * (z - std::exp(-a * T)));
            } else {
                const double e1 = std::exp(-a * (1 - frac) * T), e = std::exp(-a * T);
                expected = std::pow(z, -whole) * ((1 - e1) * z + (e1 - e)) / (a * z * (z - e));
            }
            const cd got = frequencyResponse(d, f)(0, 0);
            EXPECT_NEAR(std::abs(got - expected) / std::abs(expected), 0, kZohTolRel) << "tau " << tau << " f " << f;
        }
    }
}

TEST(Discretize, ZohOfIntegratorIsTOverZMinusOne) {
    StateSpace c;
    c.A = Eigen::MatrixXd::Zero(1, 1);
    c.B = Eigen::MatrixXd::Ones(1, 1);
    c.C = Eigen::MatrixXd::Ones(1, 1);
    c.D = Eigen::MatrixXd::Zero(1, 1);
    const double T = 0.005;
    StateSpace d = discretizeZoh(c, T);
    for (double f : {0.01, 1.0, 50.0}) {
        const cd z = std::exp(cd(0, 2 * M_PI * f * T));
        EXPECT_NEAR(std::abs(frequencyResponse(d, f)(0, 0) - T / (z - 1.0)), 0, kExactTol / std::abs(z - 1.0));
    }
}

StateSpace randomStable(int n, int seed, double dt) {
    std::mt19937_64 g(seed);
    std::normal_distribution<double> N(0, 1);
    StateSpace s;
    s.dt = dt;
    s.A = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) s.A(i, j) = N(g);
    // Scale into the unit circle (discrete) and give it badly scaled states.
    Eigen::EigenSolver<Eigen::MatrixXd> es(s.A);
    double rho = 0;
    for (int i = 0; i < n; ++i) rho = std::max(rho, std::abs(es.eigenvalues()(i)));
    s.A *= 0.9 / rho;
    Eigen::VectorXd scale(n);
    for (int i = 0; i < n; ++i) scale(i) = std::pow(10.0, (i % 5) * 2.0);
    s.A = scale.asDiagonal() * s.A * scale.cwiseInverse().asDiagonal();
    s.B = Eigen::MatrixXd::Zero(n, 2);
    s.C = Eigen::MatrixXd::Zero(2, n);
    for (int i = 0; i < n; ++i) {
        s.B(i, 0) = N(g) * scale(i);
        s.B(i, 1) = N(g) * scale(i);
        s.C(0, i) = N(g) / scale(i);
        s.C(1, i) = N(g) / scale(i);
    }
    s.D = Eigen::MatrixXd::Zero(2, 2);
    return s;
}

TEST(FrequencyResponder, MatchesDenseSolveOnBadlyScaledModels) {
    for (int seed : {1, 2, 3}) {
        StateSpace s = randomStable(40, seed, 0.005);
        FrequencyResponder fr(s);
        for (double f : {0.01, 0.3, 7.0, 60.0}) {
            const cd dense = frequencyResponse(s, f)(1, 0);
            EXPECT_NEAR(std::abs(fr(0, 1, f) - dense) / std::abs(dense), 0, kModalVsDenseTolRel) << "seed " << seed << " f " << f;
        }
    }
}

TEST(FrequencyResponder, HessenbergPathForDefectiveMatrices) {
    // A Jordan block (double pole, not diagonalisable): the responder must
    // fall back to the Hessenberg solve and stay exact.
    StateSpace s;
    s.dt = 0.01;
    s.A = Eigen::MatrixXd::Zero(2, 2);
    s.A << 0.5, 1.0, 0.0, 0.5;
    s.B = Eigen::MatrixXd::Zero(2, 1);
    s.B(1, 0) = 1;
    s.C = Eigen::MatrixXd::Zero(1, 2);
    s.C(0, 0) = 1;
    s.D = Eigen::MatrixXd::Zero(1, 1);
    FrequencyResponder fr(s);
    EXPECT_FALSE(fr.diagonal());
    for (double f : {0.5, 10.0, 40.0}) {
        const cd z = std::exp(cd(0, 2 * M_PI * f * 0.01));
        EXPECT_NEAR(std::abs(fr(0, 0, f) - 1.0 / ((z - 0.5) * (z - 0.5))), 0, kExactTol);
    }
}

TEST(Stability, ZeroGainIntegratorIsIgnored) {
    StateSpace s;
    s.dt = 0.01;
    s.A = Eigen::MatrixXd::Zero(2, 2);
    s.A << 0.5, 0.0, 0.0, 1.0;  // second state: integrator that drives nothing
    s.B = Eigen::MatrixXd::Ones(2, 1);
    s.C = Eigen::MatrixXd::Zero(1, 2);
    s.C(0, 0) = 1;
    s.D = Eigen::MatrixXd::Zero(1, 1);
    EXPECT_TRUE(isStable(s));
    s.C(0, 1) = 1e-3;  // now it is observed: marginally stable, not stable
    EXPECT_FALSE(isStable(s));
}

}  // namespace
}  // namespace boresight::lti
