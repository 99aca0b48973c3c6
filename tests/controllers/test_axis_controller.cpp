// The axis controller's difference equations against its own linear model,
// its filters against their analog prototypes, limits and anti-windup.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>

#include "controllers/axis_controller.hpp"
#include "support/control_checks.hpp"

namespace boresight::control {
namespace {

constexpr double kStateSpaceTolRel = 1e-9;  // controller step vs its own state-space form
constexpr double kDcGainTol = 1e-12;        // filter gain near DC
constexpr double kResonanceGainTol = 1e-9;  // low-pass gain 1/(2 zeta) at its natural frequency (prewarped)
constexpr double kNotchDepthTolDb = 1e-6;   // notch depth at its centre (prewarped)
constexpr double kFarFromNotchTol = 0.05;   // gain well above the notch
constexpr double kHeldOutputTol = 1e-6;     // output of a held or proportional step

AxisConfig configWithFilters() {
    AxisConfig c;
    c.axis = "az";
    c.positionKp = 3.0;
    c.positionKi = 1.5;
    c.velocityKp = 2.0e6;
    c.velocityKi = 4.0;
    c.ffVelocity = 0.8;
    c.ffAcceleration = 0.5;
    c.filters.push_back({FilterType::LowPass, 20.0, 0.6, 0, 0});
    c.filters.push_back({FilterType::Notch, 7.0, 0, 2.0, 18.0});
    return c;
}

TEST(AxisController, StepEqualsLinearModelWhenUnsaturated) {
    const double T = 0.005;
    AxisController ctl(configWithFilters(), T, 0.0, 1.0e5);
    testing::expectStepsMatchLinearModel(ctl, 7, 500, kStateSpaceTolRel);
}

TEST(AxisController, FiltersMatchPrototypesAtTheirFrequency) {
    const double T = 0.005;
    auto response = [&](const Biquad& b, double f) {
        const std::complex<double> z1 = std::exp(std::complex<double>(0, -2 * M_PI * f * T));
        return (b.b0 + b.b1 * z1 + b.b2 * z1 * z1) / (1.0 + b.a1 * z1 + b.a2 * z1 * z1);
    };
    // Low-pass: unit DC gain, |H| = 1/(2 zeta) at the (prewarped) corner.
    Biquad lp = designFilter({FilterType::LowPass, 20.0, 0.6, 0, 0}, T);
    EXPECT_NEAR(std::abs(response(lp, 1e-6)), 1.0, kDcGainTol);
    EXPECT_NEAR(std::abs(response(lp, 20.0)), 1.0 / (2 * 0.6), kResonanceGainTol);
    // Notch: unit DC gain, depth at the centre, -3 dB near centre +- width/2.
    Biquad n = designFilter({FilterType::Notch, 7.0, 0, 2.0, 18.0}, T);
    EXPECT_NEAR(std::abs(response(n, 1e-6)), 1.0, kDcGainTol);
    EXPECT_NEAR(20 * std::log10(std::abs(response(n, 7.0))), -18.0, kNotchDepthTolDb);
    EXPECT_NEAR(std::abs(response(n, 40.0)), 1.0, kFarFromNotchTol);
}

TEST(AxisController, PreloadHoldsTheTorqueWithoutTransient) {
    AxisController ctl(configWithFilters(), 0.005, 0.0, 0.0);
    ctl.preloadTorque(12345.0);
    for (int k = 0; k < 200; ++k) EXPECT_NEAR(ctl.step(AxisInputs{}), 12345.0, kHeldOutputTol);
}

TEST(AxisController, TorqueLimitAndAntiWindup) {
    AxisConfig c = configWithFilters();
    c.filters.clear();
    c.ffAcceleration = 0;
    c.ffVelocity = 0;
    AxisController ctl(c, 0.005, 1000.0, 0.0);
    AxisInputs big;
    big.command = 0.01;  // large error: saturates
    for (int k = 0; k < 100; ++k) {
        EXPECT_LE(std::abs(ctl.step(big)), 1000.0);
        EXPECT_TRUE(ctl.saturated());
    }
    // The velocity integrator did not wind up while saturated.
    EXPECT_EQ(ctl.state()(1), 0.0);
    // Back inside the limits the controller leaves saturation at once.
    AxisInputs small;
    small.command = 1e-9;
    ctl.step(small);
    EXPECT_FALSE(ctl.saturated());
}

TEST(AxisController, RateLimitClampsTheVelocityDemand) {
    AxisConfig c = configWithFilters();
    c.filters.clear();
    c.ffAcceleration = 0;
    c.ffVelocity = 0;
    c.positionKi = 0;
    c.velocityKi = 0;
    c.rateLimit = 0.01;
    AxisController ctl(c, 0.005, 0.0, 0.0);
    AxisInputs in;
    in.command = 1.0;  // kp * e = 3 rad/s, clamped to 0.01 rad/s
    EXPECT_NEAR(ctl.step(in), c.velocityKp * 0.01, kHeldOutputTol);
}

}  // namespace
}  // namespace boresight::control
