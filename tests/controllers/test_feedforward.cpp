// Feedforward as implemented on real mounts: the steady-state position error
// of a constant-acceleration segment with an inertia estimate error and with
// velocity-only feedforward against the analytic values, on a rigid axis
// integrated exactly between samples; the command prefilter in the linear
// model and its preload.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "controllers/axis_controller.hpp"
#include "support/control_checks.hpp"

namespace boresight::control {
namespace {

constexpr double kSteadyStateTolRel = 0.05;  // brief: analytic steady state within 5 %
constexpr double kStateSpaceTolRel = 1e-9;   // step() vs its own state-space form
constexpr double kPreloadTol = 1e-9;         // relative change of a preloaded output

// A rigid axis of inertia J with P position and P velocity loops (no
// integrators, so that a constant torque error leaves a steady position
// error): velocity loop kv/J = 30 1/s, position loop kp = 3 1/s.
constexpr double kJ = 1.0e6;      // kg m^2
constexpr double kKp = 3.0;       // 1/s
constexpr double kKv = 3.0e7;     // N m s/rad
constexpr double kT = 0.005;      // s
constexpr double kAcc = 0.01;     // rad/s^2, the constant commanded acceleration

AxisConfig proportionalAxis() {
    AxisConfig c;
    c.axis = "el";
    c.positionKp = kKp;
    c.velocityKp = kKv;
    c.ffVelocity = 1;
    c.ffAcceleration = 1;
    return c;
}

/// r = a t^2 / 2 on a rigid axis (torque held over each sample, motion
/// integrated exactly); returns the position error r - y at the end.
double steadyErrorOfConstantAcceleration(const AxisConfig& cfg, double duration = 12.0) {
    AxisController ctl(cfg, kT, 0.0, kJ);
    double y = 0, w = 0;
    const long n = std::lround(duration / kT);
    double err = 0;
    for (long k = 0; k <= n; ++k) {
        const double t = k * kT;
        AxisInputs in;
        in.command = 0.5 * kAcc * t * t;
        in.commandRate = kAcc * t;
        in.commandAcc = kAcc;
        in.encoder = y;
        in.motorRate = w;
        err = in.command - y;
        const double tau = ctl.step(in);
        y += w * kT + 0.5 * tau / kJ * kT * kT;
        w += tau / kJ * kT;
    }
    return err;
}

TEST(Feedforward, ExactFeedforwardLeavesNoSteadyError) {
    // tau = kv (kp e + r' - w) + J r'' = J r'' with w = r' => e = 0.
    EXPECT_NEAR(steadyErrorOfConstantAcceleration(proportionalAxis()), 0.0, 1e-12);
}

TEST(Feedforward, InertiaErrorGivesTheAnalyticSteadyError) {
    // tau = kv kp e + (1 + eJ) J a must equal J a: e = -eJ J a / (kv kp).
    for (double eJ : {0.05, 0.1, -0.1}) {
        AxisConfig c = proportionalAxis();
        c.ffInertiaError = eJ;
        const double expected = -eJ * kJ * kAcc / (kKv * kKp);
        const double got = steadyErrorOfConstantAcceleration(c);
        EXPECT_NEAR(got / expected, 1.0, kSteadyStateTolRel) << "inertia error " << eJ << ": " << got << " vs " << expected;
    }
}

TEST(Feedforward, VelocityOnlyFeedforwardGivesTheAnalyticSteadyError) {
    // No acceleration term: kv kp e = J a. velocity_only overrides ff_a = 1.
    AxisConfig c = proportionalAxis();
    c.ffVelocityOnly = true;
    const double expected = kJ * kAcc / (kKv * kKp);
    const double got = steadyErrorOfConstantAcceleration(c);
    EXPECT_NEAR(got / expected, 1.0, kSteadyStateTolRel) << got << " vs " << expected;
    EXPECT_EQ(AxisController(c, kT, 0, kJ).accelerationGain(), 0.0);
}

TEST(Feedforward, PerSampleInertiaReplacesTheControllersOwn) {
    // AxisInputs::ffInertia (the azimuth inertia at the commanded elevation)
    // scales the acceleration term; the inertia error applies on top.
    AxisConfig c = proportionalAxis();
    c.ffInertiaError = 0.1;
    AxisController ctl(c, kT, 0.0, kJ);
    AxisInputs in;
    in.commandAcc = kAcc;
    in.ffInertia = 2 * kJ;
    double x[2] = {0, 0};
    EXPECT_NEAR(ctl.step(in, x), 1.1 * 2 * kJ * kAcc, 1e-9);
    in.ffInertia = 0;
    x[0] = x[1] = 0;
    EXPECT_NEAR(ctl.step(in, x), 1.1 * kJ * kAcc, 1e-9);
}

AxisConfig configWithPrefilter() {
    AxisConfig c;
    c.axis = "el";
    c.positionKp = 3.0;
    c.positionKi = 1.5;
    c.velocityKp = 2.0e6;
    c.velocityKi = 4.0;
    c.ffVelocity = 1.0;
    c.ffAcceleration = 1.0;
    c.ffInertiaError = -0.07;
    c.filters.push_back({FilterType::LowPass, 20.0, 0.6, 0, 0});
    c.prefilter.push_back({FilterType::Notch, 2.5, 0, 1.0, 30.0});
    c.prefilter.push_back({FilterType::LowPass, 15.0, 0.8, 0, 0});
    return c;
}

TEST(Feedforward, PrefilterIsInTheLinearModel) {
    AxisController ctl(configWithPrefilter(), kT, 0.0, 1.0e5);
    EXPECT_EQ(ctl.numStates(), 2 + 2 + 6 * 2);
    testing::expectStepsMatchLinearModel(ctl, 11, 400, kStateSpaceTolRel);
}

TEST(Feedforward, PreloadedPrefilterStartsWithoutTransient) {
    // At rest at a command far from zero, with the holding torque preloaded:
    // the first samples give the holding torque and leave the states alone.
    AxisController ctl(configWithPrefilter(), kT, 0.0, 1.0e5);
    Eigen::VectorXd x(ctl.numStates());
    const double hold = 3.0e5, r0 = 0.7;
    ASSERT_TRUE(ctl.preloadTorque(hold, x.data()));
    AxisInputs in;
    in.command = r0;
    in.encoder = r0;
    ctl.preloadReference(in, x.data());
    const Eigen::VectorXd x0 = x;
    for (int k = 0; k < 50; ++k) EXPECT_NEAR(ctl.step(in, x.data()), hold, kPreloadTol * hold) << "sample " << k;
    EXPECT_LT((x - x0).norm(), kPreloadTol * x0.norm());
}

TEST(Feedforward, NotchPrefilterRemovesItsFrequencyFromTheReference) {
    // A reference at the notch frequency: the shaped reference (what the
    // position loop follows, seen through the position error with a frozen
    // encoder and kp only) is attenuated by the notch depth.
    AxisConfig c;
    c.axis = "el";
    c.positionKp = 1.0;
    c.velocityKp = 1.0;
    c.prefilter.push_back({FilterType::Notch, 2.5, 0, 1.0, 40.0});
    AxisController ctl(c, kT, 0.0, 1.0);
    double peak = 0;
    for (int k = 0; k < 4000; ++k) {
        AxisInputs in;
        in.command = std::sin(2 * M_PI * 2.5 * k * kT);
        const double tau = ctl.step(in);  // = kv kp (P r) with y = w = 0
        if (k > 3000) peak = std::max(peak, std::abs(tau));
    }
    EXPECT_LT(peak, 2 * std::pow(10.0, -40.0 / 20));
}

}  // namespace
}  // namespace boresight::control
