// Margins and bandwidth of textbook loops against closed-form values,
// including the no-crossover and multiple-crossover cases.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "src/linear/margins.hpp"

namespace boresight::linear {
namespace {

using cd = std::complex<double>;
constexpr double kDeg = 180.0 / M_PI;
constexpr double kPmTolDeg = 1e-6;
constexpr double kFreqTolRel = 1e-7;

constexpr double kPhaseCrossoverTolHz = 1e-6;
constexpr double kGmTolDb = 1e-6;
constexpr double kBandwidthTolRel = 2e-6;

cd jw(double fHz) { return cd(0, 2 * M_PI * fHz); }

TEST(Margins, IntegratorWithDelay) {
    // L = K e^{-s tau} / s: |L| = 1 at w = K; PM = 90 deg - K tau; phase -180 at w = pi/(2 tau).
    const double K = 5.0, tau = 0.05;
    auto L = [&](double f) { return K * std::exp(-jw(f) * tau) / jw(f); };
    Margins m = computeMargins(L, 1e-3, 100);
    EXPECT_NEAR(m.gainCrossoverHz, K / (2 * M_PI), kFreqTolRel * K);
    EXPECT_NEAR(m.phaseMarginDeg, 90.0 - K * tau * kDeg, kPmTolDeg);
    const double wpc = M_PI / (2 * tau);
    EXPECT_NEAR(m.phaseCrossoverHz, wpc / (2 * M_PI), kPhaseCrossoverTolHz);
    EXPECT_NEAR(m.gainMarginDb, 20 * std::log10(wpc / K), kGmTolDb);
}

TEST(Margins, SecondOrderWithoutPhaseCrossoverHasInfiniteGainMargin) {
    // L = K / (s (s + 1)): phase tends to -180 without crossing it.
    const double K = 4.0;
    auto L = [&](double f) { return K / (jw(f) * (jw(f) + 1.0)); };
    Margins m = computeMargins(L, 1e-3, 1e3);
    const double wc = std::sqrt((-1 + std::sqrt(1 + 4 * K * K)) / 2);
    EXPECT_NEAR(m.gainCrossoverHz, wc / (2 * M_PI), kFreqTolRel);
    EXPECT_NEAR(m.phaseMarginDeg, 90.0 - std::atan(wc) * kDeg, kPmTolDeg);
    EXPECT_TRUE(std::isinf(m.gainMarginDb));
    EXPECT_TRUE(std::isnan(m.phaseCrossoverHz));
    EXPECT_TRUE(m.phaseCrossovers.empty());
}

TEST(Margins, PiControlOfSecondOrderPlant) {
    // L = kp (1 + 1/(Ti s)) / (s + 1)^3 has one gain and one phase crossover;
    // the reference values come from the analytic expression solved by plain
    // bisection here (independent of the library's search).
    const double kp = 1.2, Ti = 2.5;
    auto L = [&](double w) { return kp * (1.0 + 1.0 / (Ti * cd(0, w))) / std::pow(cd(0, w) + 1.0, 3); };
    auto bisect = [](auto g, double a, double b) {
        for (int i = 0; i < 200; ++i) {
            const double m = 0.5 * (a + b);
            ((g(m) > 0) == (g(a) > 0) ? a : b) = m;
        }
        return 0.5 * (a + b);
    };
    const double wc = bisect([&](double w) { return std::abs(L(w)) - 1; }, 0.05, 1.5);
    const double wpc = bisect([&](double w) { return L(w).imag(); }, 0.9, 5);  // phase -180: Im L = 0, Re L < 0
    ASSERT_GT(std::abs(L(0.9).imag()) * std::abs(L(5).imag()), 0);
    ASSERT_LT(L(wpc).real(), 0);
    Margins m = computeMargins([&](double f) { return L(2 * M_PI * f); }, 1e-3, 1e3);
    EXPECT_NEAR(m.gainCrossoverHz, wc / (2 * M_PI), kFreqTolRel);
    EXPECT_NEAR(m.phaseMarginDeg, 180 + std::arg(L(wc)) * kDeg, kPmTolDeg);
    EXPECT_NEAR(m.phaseCrossoverHz, wpc / (2 * M_PI), kFreqTolRel);
    EXPECT_NEAR(m.gainMarginDb, -20 * std::log10(std::abs(L(wpc))), kGmTolDb);
}

TEST(Margins, NoGainCrossoverMeansInfinitePhaseMargin) {
    auto L = [&](double f) { return 0.5 / (jw(f) + 1.0); };
    Margins m = computeMargins(L, 1e-3, 1e3);
    EXPECT_TRUE(std::isinf(m.phaseMarginDeg));
    EXPECT_TRUE(std::isinf(m.gainMarginDb));
    EXPECT_TRUE(m.gainCrossovers.empty());
}

TEST(Margins, MultipleCrossoversReportTheWorst) {
    // An integrator loop with a lightly damped resonance above crossover that
    // pokes above 0 dB: three gain crossovers; the worst phase margin is the
    // one near the resonance.
    const double K = 2.0, wr = 20.0, zr = 0.01;
    auto L = [&](double f) {
        const cd s = jw(f);
        return K / s * (wr * wr) / (s * s + 2 * zr * wr * s + wr * wr) * std::exp(-s * 0.001);
    };
    Margins m = computeMargins(L, 1e-3, 1e3);
    ASSERT_GE(m.gainCrossovers.size(), 3u);
    double worst = 1e9;
    for (const auto& c : m.gainCrossovers) worst = std::min(worst, c.value);
    EXPECT_DOUBLE_EQ(m.phaseMarginDeg, worst);
    EXPECT_LT(m.phaseMarginDeg, 80.0);  // the low-frequency crossover alone would give ~89 deg
}

TEST(Bandwidth, FirstOrderClosedLoop) {
    // T = a / (s + a): -3 dB (down 3 dB, not exactly 1/sqrt2) at w = a sqrt(10^0.3 - 1).
    // The reference gain is |T| at the lowest frequency searched (1e-3 Hz),
    // 4e-7 below the DC gain here: hence the tolerance.
    const double a = 7.0;
    auto T = [&](double f) { return a / (jw(f) + a); };
    const double expected = a * std::sqrt(std::pow(10.0, 0.3) - 1) / (2 * M_PI);
    EXPECT_NEAR(bandwidthHz(T, 1e-3, 1e3), expected, kBandwidthTolRel * expected);
}

TEST(Bandwidth, NeverDropsIsInfinite) {
    auto T = [&](double) { return cd(1.0, 0.0); };
    EXPECT_TRUE(std::isinf(bandwidthHz(T, 1e-3, 1e3)));
}

}  // namespace
}  // namespace boresight::linear
