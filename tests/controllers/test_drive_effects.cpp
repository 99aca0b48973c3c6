// Drive and sensor non-idealities as functions: the friction law's breakaway
// torque and the stick-slip onset of a slow torque ramp against the analytic
// values, the encoder's quantisation noise q/sqrt(12) on a slow ramp, the
// noise generator's statistics and determinism, the ripple terms; bad input
// names file and key with exit code 2.
#include <gtest/gtest.h>

#include <cmath>

#include "controllers/control_config.hpp"
#include "controllers/drive_effects.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "support/control_checks.hpp"
#include "support/test_util.hpp"

namespace boresight::control {
namespace {

using boresight::testing::replaceFirst;
using boresight::testing::parseControl;
using boresight::testing::expectControlError;

constexpr double kBreakawayTolRel = 0.01;    // regularised peak vs F_s with w_e = w_s / 100
constexpr double kOnsetTolRel = 0.05;        // slip onset time of the ramp vs F_s / rate
constexpr double kQuantisationTolRel = 0.05; // brief: q / sqrt(12) within 5 %
constexpr double kNoiseRmsTolRel = 0.02;     // 1e5 samples: sampling error ~0.3 %
constexpr double kNoiseMeanTol = 0.02;

FrictionConfig bearing() {
    FrictionConfig f;
    f.coulombNm = 2.0e5;
    f.breakawayNm = 3.0e5;
    f.stribeckVelocity = 1e-3;   // rad/s
    f.smoothingVelocity = 1e-5;  // rad/s
    f.viscous = 1.0e7;           // N m s/rad
    return f;
}

TEST(DriveEffects, FrictionLawLimits) {
    const FrictionConfig f = bearing();
    EXPECT_EQ(frictionTorque(f, 0.0), 0.0);
    // Sliding well above the Stribeck velocity: -F_c sign(w) - b w.
    for (double w : {0.02, -0.05}) EXPECT_NEAR(frictionTorque(f, w), -std::copysign(f.coulombNm, w) - f.viscous * w, 1e-6);
    // Odd in w.
    EXPECT_EQ(frictionTorque(f, 3e-4), -frictionTorque(f, -3e-4));
    FrictionConfig off;
    EXPECT_FALSE(off.enabled());
    EXPECT_EQ(frictionTorque(off, 0.1), 0.0);
}

TEST(DriveEffects, BreakawayTorqueIsTheStaticFriction) {
    // With w_e << w_s the peak of the regularised curve is F_s (the analytic
    // breakaway torque): tanh saturates within a few w_e, where the Stribeck
    // term has lost only (few w_e / w_s)^2 of F_s - F_c.
    const FrictionConfig f = bearing();
    EXPECT_NEAR(peakFrictionTorque(f) / f.breakawayNm, 1.0, kBreakawayTolRel);
    EXPECT_LE(peakFrictionTorque(f), f.breakawayNm * (1 + 1e-12));
}

TEST(DriveEffects, StickSlipOnsetOfASlowRamp) {
    // J w' = rho t + tau_f(w): the axis sticks (creeps quasi-statically at
    // w = w_e atanh(tau / F_s) < 10 w_e) until the ramp reaches the
    // breakaway torque, t* = F_s / rho, then slips: the friction falls
    // towards F_c and the rate runs past w_s. RK4, step well below the time
    // constant J / (F_s / w_e) of the regularised stick.
    FrictionConfig f = bearing();
    f.viscous = 0;
    const double J = 1.0e7, rho = 1.0e4;  // kg m^2, N m/s: t* = 30 s
    const double tStar = f.breakawayNm / rho;
    const double h = 0.2 * J / (f.breakawayNm / f.smoothingVelocity);
    auto acc = [&](double t, double w) { return (rho * t + frictionTorque(f, w)) / J; };
    double t = 0, w = 0, onset = -1, sliding = -1;
    while (t < 2 * tStar && sliding < 0) {
        const double k1 = acc(t, w), k2 = acc(t + h / 2, w + h / 2 * k1), k3 = acc(t + h / 2, w + h / 2 * k2),
                     k4 = acc(t + h, w + h * k3);
        w += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        t += h;
        if (t < 0.95 * tStar && t > 1.0) {
            // Quasi-static creep.
            const double creep = f.smoothingVelocity * std::atanh(rho * t / f.breakawayNm);
            ASSERT_NEAR(w / creep, 1.0, 0.05) << "t = " << t;
        }
        if (onset < 0 && w > 10 * f.smoothingVelocity) onset = t;
        if (w > f.stribeckVelocity) sliding = t;
    }
    ASSERT_GT(onset, 0) << "never slipped";
    EXPECT_NEAR(onset / tStar, 1.0, kOnsetTolRel) << onset << " s vs " << tStar << " s";
    EXPECT_GT(onset, tStar * (1 - 1e-3));  // not before the breakaway torque is reached
    ASSERT_GT(sliding, 0);
    EXPECT_LT(sliding - onset, 0.1 * tStar);  // then slips: past w_s within a few seconds
}

TEST(DriveEffects, EncoderQuantisationNoiseOnASlowRamp) {
    for (int bits : {20, 24, 26}) {
        const double q = encoderStep(bits);
        EXPECT_DOUBLE_EQ(q, 2 * M_PI / std::pow(2.0, bits));
        // A slow ramp over 1000.37 counts, 1e5 samples: the error is uniform in [-q/2, q/2].
        const int n = 100000;
        double sum2 = 0, worst = 0;
        for (int i = 0; i < n; ++i) {
            const double angle = 0.3 + 1000.37 * q * i / n;
            const double e = quantise(angle, bits) - angle;
            sum2 += e * e;
            worst = std::max(worst, std::abs(e));
        }
        EXPECT_NEAR(std::sqrt(sum2 / n) / (q / std::sqrt(12.0)), 1.0, kQuantisationTolRel) << bits << " bits";
        EXPECT_LE(worst, 0.5 * q * (1 + 1e-9));
    }
    EXPECT_EQ(quantise(0.123, 0), 0.123);  // ideal encoder
}

TEST(DriveEffects, NoiseIsStandardNormalAndDeterministic) {
    const int n = 100000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
        const double g = gaussian(7, 3, i);
        sum += g;
        sum2 += g * g;
    }
    EXPECT_NEAR(sum / n, 0.0, kNoiseMeanTol);
    EXPECT_NEAR(std::sqrt(sum2 / n), 1.0, kNoiseRmsTolRel);
    EXPECT_EQ(gaussian(7, 3, 12345), gaussian(7, 3, 12345));
    EXPECT_NE(gaussian(7, 3, 12345), gaussian(8, 3, 12345));
    EXPECT_NE(gaussian(7, 3, 12345), gaussian(7, 4, 12345));
}

TEST(DriveEffects, RippleTerms) {
    RippleConfig cog;
    cog.amplitudeNm = 100;
    cog.perRevolution = 96;
    RippleConfig rip;
    rip.fraction = 0.01;
    rip.frequencyHz = 5;
    rip.phase = M_PI / 2;
    const double angle = 0.01, t = 0.3, tau = 1e4;
    EXPECT_NEAR(rippleTorque({cog, rip}, angle, t, tau),
                100 * std::sin(96 * angle) + 0.01 * tau * std::cos(2 * M_PI * 5 * t), 1e-9);
}

const char* kCtl = R"(sample_rate_hz: 200
axes:
  az:
    position: {kp: 3.0, ki: 1.0}
    velocity: {kp: 9.0e9, ki: 5.0}
    drive:
      lag_s: 0.003
      delay_s: 0.001
      friction: {coulomb_nm: 2.0e5, breakaway_nm: 3.0e5, stribeck_velocity_deg_s: 0.05, viscous_nm_s_per_rad: 1.0e7}
      ripple:
        - {amplitude_nm: 500, per_revolution: 96}
        - {fraction: 0.005, frequency_hz: 12.5, phase_deg: 30}
      torque_noise_nm: 100
    encoder: {bits: 26, noise_arcsec: 0.01, rate_noise_deg_s: 1.0e-5}
  el:
    position: {kp: 3.0}
    velocity: {kp: 4.0e9, ki: 5.0}
    drive: {lag_s: 0.003, delay_s: 0.001}
)";

TEST(DriveEffects, ControllerFileKeysParseAndRoundTrip) {
    const ControlConfig c = parseControl(kCtl);
    EXPECT_EQ(c.az.friction.coulombNm, 2.0e5);
    EXPECT_EQ(c.az.friction.breakawayNm, 3.0e5);
    EXPECT_NEAR(c.az.friction.stribeckVelocity, units::degToRad(0.05), 1e-18);
    EXPECT_NEAR(c.az.friction.smoothingVelocity, units::degToRad(1e-4), 1e-18);  // the documented default
    ASSERT_EQ(c.az.ripple.size(), 2u);
    EXPECT_EQ(c.az.ripple[0].perRevolution, 96);
    EXPECT_EQ(c.az.torqueNoiseNm, 100);
    EXPECT_EQ(c.az.encoder.bits, 26);
    // Everything off by default.
    EXPECT_FALSE(c.el.friction.enabled());
    EXPECT_TRUE(c.el.ripple.empty());
    EXPECT_EQ(c.el.torqueNoiseNm, 0);
    EXPECT_EQ(c.el.encoder.bits, 0);
    EXPECT_EQ(c.el.encoder.noise, 0);
    const ControlConfig r = parseControl(toYaml(c));
    EXPECT_EQ(r.az.friction.breakawayNm, 3.0e5);
    EXPECT_NEAR(r.az.friction.stribeckVelocity, c.az.friction.stribeckVelocity, 1e-12);
    ASSERT_EQ(r.az.ripple.size(), 2u);
    EXPECT_NEAR(r.az.ripple[1].phase, c.az.ripple[1].phase, 1e-12);
    EXPECT_EQ(r.az.encoder.bits, 26);
    EXPECT_NEAR(r.az.encoder.noise, c.az.encoder.noise, 1e-15);
}

TEST(DriveEffects, BadValuesNameFileAndKey) {
    expectControlError(replaceFirst(kCtl, "coulomb_nm: 2.0e5", "coulomb_nm: -2.0e5"),
                       "axes.az.drive.friction.coulomb_nm", "must be");
    expectControlError(replaceFirst(kCtl, "viscous_nm_s_per_rad: 1.0e7", "viscous_nm_s_per_rad: -1"),
                       "axes.az.drive.friction.viscous_nm_s_per_rad", "must be");
    expectControlError(replaceFirst(kCtl, "breakaway_nm: 3.0e5", "breakaway_nm: 1.0e5"),
                       "axes.az.drive.friction.breakaway_nm", ">= coulomb_nm");
    expectControlError(replaceFirst(kCtl, "bits: 26", "bits: 0"), "axes.az.encoder.bits", "bits per turn");
    expectControlError(replaceFirst(kCtl, "bits: 26", "bits: 25.5"), "axes.az.encoder.bits", "integer");
    expectControlError(replaceFirst(kCtl, "torque_noise_nm: 100", "torque_noise_nm: -1"),
                       "axes.az.drive.torque_noise_nm", "must be");
    expectControlError(replaceFirst(kCtl, "per_revolution: 96", "per_revolution: 96, frequency_hz: 3"),
                       "axes.az.drive.ripple[0]", "exactly one");
}

TEST(DriveEffects, CliReportsNegativeFrictionAndZeroBitsWithExitCode2) {
    testing::TempDir dir;
    const std::string model = testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf");
    const std::pair<std::string, std::string> cases[] = {
        {replaceFirst(kCtl, "coulomb_nm: 2.0e5", "coulomb_nm: -2.0e5"), "axes.az.drive.friction.coulomb_nm"},
        {replaceFirst(kCtl, "bits: 26", "bits: 0"), "axes.az.encoder.bits"}};
    for (const auto& [text, key] : cases) {
        const std::string bad = dir.write("ctl.yaml", text).string();
        testing::CliResult r = testing::runCli({"margins", model, "--control", bad});
        EXPECT_EQ(r.exitCode, 2) << r.err;
        EXPECT_NE(r.err.find("ctl.yaml"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
    }
}

}  // namespace
}  // namespace boresight::control
