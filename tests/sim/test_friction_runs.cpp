// Bearing friction in the nonlinear run, on the reference telescope's
// azimuth axis with its controller switched off (all gains zero) and a
// torque step on the azimuth structure: the viscous term gives the analytic
// exponential approach to tau/b; below the breakaway torque the axis creeps
// at the regularised rate, above it it slips with the acceleration
// (tau - F_c)/J; the linear analysis sees the viscous part.
#include <gtest/gtest.h>

#include <cmath>

#include "controllers/control_config.hpp"
#include "src/common/units.hpp"
#include "src/linear/loop_analysis.hpp"
#include "src/linear/mechanics.hpp"
#include "src/linear/servo_model.hpp"
#include "src/model/parser.hpp"
#include "src/sim/simulation.hpp"
#include "support/reference_model.hpp"
#include "support/test_util.hpp"

namespace boresight::sim {
namespace {

constexpr double kViscousTolRel = 0.01;  // angle travelled vs the analytic decay
constexpr double kCreepTolRel = 0.05;    // creep rate below breakaway vs w_e atanh(tau/F_s)
constexpr double kSlipAccTolRel = 0.02;  // sliding acceleration vs (tau - F_c)/J

/// The azimuth controller off: no torque from the drive.
control::ControlConfig freeAzimuth(const control::FrictionConfig& f) {
    control::ControlConfig c = testing::referenceModel().control;
    c.az.positionKp = c.az.positionKi = c.az.velocityKp = c.az.velocityKi = 0;
    c.az.friction = f;
    return c;
}

double azimuthInertia() {
    const testing::ReferenceModel& ref = testing::referenceModel();
    auto sys = model::buildSystem(ref.spec);
    linear::ServoPlant p = linear::buildServoPlant(*sys, ref.control, {0.0, units::degToRad(45)});
    return linear::axisInertia(*sys, p.equilibrium.state, sys->requireDrive("az"));
}

constexpr double kStepTime = 0.5;  // s, at a sample

struct Trace {
    std::vector<double> t, az;
    /// Encoder angle at time t (nearest sample), relative to the start.
    double at(double time) const {
        std::size_t i = 0;
        while (i + 1 < t.size() && t[i + 1] <= time + 1e-9) ++i;
        return az[i] - az[0];
    }
};

Trace runTorqueStep(const control::ControlConfig& control, double torque, double duration) {
    CaseSpec c;
    c.name = "friction";
    c.file = "inline";
    c.modelPath = testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf");
    c.controlPath = "inline-control.yaml";
    c.elevation = units::degToRad(45);
    c.durationS = duration;
    c.output.framesHz = 0;
    c.integrator.method = "rk3";
    c.integrator.accuracy = 1e-6;
    Excitation e;
    e.kind = Excitation::Kind::TorqueStep;
    e.link = "az_structure";
    e.amplitude = torque;
    e.timeS = kStepTime;
    c.excitations.push_back(e);  // about the link's z, the azimuth axis
    RunResult r = simulate(c, testing::referenceModel().spec, control);
    EXPECT_TRUE(r.ok()) << r.error;
    return {r.recording.channel("t"), r.recording.channel("az_enc")};
}

TEST(FrictionRuns, ViscousFrictionGivesTheAnalyticDecay) {
    // J w' = tau - b w: w = (tau/b)(1 - exp(-t/tc)), tc = J/b, and the angle
    // (tau/b)(t - tc (1 - exp(-t/tc))).
    const double J = azimuthInertia(), tc = 2.0, b = J / tc, tau = 1.0e6;
    control::FrictionConfig f;
    f.viscous = b;
    const Trace tr = runTorqueStep(freeAzimuth(f), tau, kStepTime + 6.0);
    for (double dt : {1.0, 3.0, 6.0}) {
        const double expected = tau / b * (dt - tc * (1 - std::exp(-dt / tc)));
        EXPECT_NEAR(tr.at(kStepTime + dt) / expected, 1.0, kViscousTolRel) << "after " << dt << " s";
    }
    // The linear analysis has the viscous term: the velocity loop's plant
    // (here with the azimuth loops at the reference gains) is changed by it.
    const testing::ReferenceModel& ref = testing::referenceModel();
    auto sys = model::buildSystem(ref.spec);
    control::ControlConfig withB = ref.control;
    withB.az.friction = f;
    const linear::ServoPlant p0 = linear::buildServoPlant(*sys, ref.control, {0.0, units::degToRad(45)});
    const linear::ServoPlant p1 = linear::buildServoPlant(*sys, withB, {0.0, units::degToRad(45)});
    const int i = linear::axisDof(*sys, p0.equilibrium.state, sys->requireDrive("az"));
    EXPECT_NEAR(p1.mechanics.D(i, i) - p0.mechanics.D(i, i), b, 1e-9 * b);
}

control::FrictionConfig coulombStribeck() {
    control::FrictionConfig f;
    f.coulombNm = 2.0e5;
    f.breakawayNm = 3.0e5;
    f.stribeckVelocity = units::degToRad(0.005);
    f.smoothingVelocity = units::degToRad(1e-4);
    return f;
}

TEST(FrictionRuns, BelowBreakawayTheAxisCreepsAtTheRegularisedRate) {
    // tau = 0.8 F_s: the regularised friction F_s tanh(w / w_e) (w << w_s)
    // balances it at w = w_e atanh(0.8), about 0.4 arcsec/s: stuck.
    const control::FrictionConfig f = coulombStribeck();
    const double tau = 0.8 * f.breakawayNm;
    const Trace tr = runTorqueStep(freeAzimuth(f), tau, kStepTime + 4.0);
    const double rate = (tr.at(kStepTime + 4.0) - tr.at(kStepTime + 2.0)) / 2.0;
    const double expected = f.smoothingVelocity * std::atanh(tau / f.breakawayNm);
    EXPECT_NEAR(rate / expected, 1.0, kCreepTolRel) << units::radToArcsec(rate) << " arcsec/s";
}

TEST(FrictionRuns, AboveBreakawayTheAxisSlipsWithCoulombFriction) {
    // tau = 1.5 F_s: breaks away at once, passes w_s within a fraction of a
    // second; well above w_s the friction is F_c and the acceleration
    // (tau - F_c)/J.
    const control::FrictionConfig f = coulombStribeck();
    const double J = azimuthInertia(), tau = 1.5 * f.breakawayNm;
    const Trace tr = runTorqueStep(freeAzimuth(f), tau, kStepTime + 4.0);
    const double h = 1.0, t2 = kStepTime + 3.0;
    const double acc = (tr.at(t2 + h) - 2 * tr.at(t2) + tr.at(t2 - h)) / (h * h);
    const double expected = (tau - f.coulombNm) / J;
    EXPECT_NEAR(acc / expected, 1.0, kSlipAccTolRel);
    // Sliding: the rate by then is many Stribeck velocities.
    EXPECT_GT((tr.at(t2 + h) - tr.at(t2 - h)) / (2 * h), 5 * f.stribeckVelocity);
}

}  // namespace
}  // namespace boresight::sim
