// Feedforward in runs: the latency between trajectory and drive gives the
// analytic lag error on a constant-acceleration segment; the azimuth inertia
// fitted against the elevation equals the inertia computed at another
// elevation; with zero inertia error and latency a scan's control
// contribution equals what it was before these options existed.
#include <gtest/gtest.h>

#include <cmath>

#include "src/common/units.hpp"
#include "src/linear/servo_model.hpp"
#include "src/model/parser.hpp"
#include "src/sim/run_case.hpp"
#include "src/sim/simulation.hpp"
#include "support/reference_model.hpp"
#include "support/test_util.hpp"

namespace boresight::sim {
namespace {

constexpr double kSteadyStateTolRel = 0.05;  // brief: analytic steady state within 5 %
constexpr double kInertiaFitTolRel = 1e-9;   // a rigid elevation structure: the fit is exact
constexpr double kSameNumbersTolRel = 1e-9;  // "equals today's": the same arithmetic

TEST(FeedforwardRuns, LatencyGivesTheAnalyticLag) {
    // Rigid axis, P-P loops (kv/J = 30 1/s, kp = 3 1/s), full feedforward
    // with the rate and acceleration read L late: on r = a t^2/2,
    // v_d = kp e + a (t - L), w = a t and tau = J a give e = a L / kp.
    const double J = 1.0e6, kp = 3.0, kv = 3.0e7, T = 0.005, a = 0.01;
    control::AxisConfig c;
    c.axis = "el";
    c.positionKp = kp;
    c.velocityKp = kv;
    c.ffVelocity = 1;
    c.ffAcceleration = 1;
    for (double L : {0.0, 0.0037, 0.01, 0.02}) {
        RunSetup setup;
        setup.samplePeriod = T;
        setup.ffLatency = {L, L};
        setup.commands = [a](double t) {
            AxisCommands cmd;
            cmd.position[1] = 0.5 * a * t * t;
            cmd.rate[1] = a * t;
            cmd.acc[1] = a;
            return cmd;
        };
        const control::AxisController ctl(c, T, 0.0, J);
        double x[2] = {0, 0}, y = 0, w = 0, err = 0;
        for (long k = 0; k <= 2400; ++k) {
            const double t = k * T;
            const AxisCommands now = setup.commands(t);
            control::AxisInputs in = setup.controllerInputs(1, t, now);
            EXPECT_NEAR(in.commandRate, a * std::max(t - L, 0.0), 1e-15);
            in.encoder = y;
            in.motorRate = w;
            err = in.command - y;
            const double tau = ctl.step(in, x);
            y += w * T + 0.5 * tau / J * T * T;
            w += tau / J * T;
        }
        const double expected = a * L / kp;
        if (L == 0) EXPECT_NEAR(err, 0.0, 1e-12);
        else EXPECT_NEAR(err / expected, 1.0, kSteadyStateTolRel) << "latency " << L << ": " << err << " vs " << expected;
    }
}

TEST(FeedforwardRuns, AzimuthInertiaFollowsTheElevation) {
    const model::ModelSpec spec = model::loadModelSpec(testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf"));
    const control::ControlConfig control =
        control::loadControlConfig(testing::sourcePath("models/atlast50-lumped/control.yaml"));
    auto sys = model::buildSystem(spec);
    const model::DriveInfo& az = sys->requireDrive("az");
    auto rigidAt = [&](double elDeg) {
        linear::ServoPlant p = linear::buildServoPlant(*sys, control, {0.0, units::degToRad(elDeg)});
        return model::rigidCounterpart(*sys, p.equilibrium.state);
    };
    const SimTK::State s20 = rigidAt(20), s75 = rigidAt(75);
    const std::array<double, 3> c = fitAzInertiaVsElevation(*sys, s20);
    const double el = units::degToRad(75);
    const double fit = c[0] + c[1] * std::cos(2 * el) + c[2] * std::sin(2 * el);
    const double direct = linear::axisInertia(*sys, s75, az);
    EXPECT_NEAR(fit / direct, 1.0, kInertiaFitTolRel) << fit << " vs " << direct;
    // And it does depend on the elevation (the dish's inertia about the
    // vertical changes as it tips): not a test that cannot fail.
    EXPECT_GT(std::abs(direct / linear::axisInertia(*sys, s20, az) - 1.0), 1e-3);
}

// The small daisy of test_scan_runs.cpp on the mini model, feedforward on, and its
// control contributions measured with the code before the feedforward
// options existed (commit c018de3, `boresight run`, summary.json). Since
// 2026-12-18 the integrator steps across the drives' delayed switch instead
// of stopping there (docs/control.md, "In the time domain"), which moves
// these by 3e-6 relative, the integration error of the longer step: the
// keys at their defaults must give exactly what the file without them gives,
// and both these numbers within kIntegrationTolRel.
constexpr double kTodayXelArcsec = 0.01743658781288342;
constexpr double kTodayElArcsec = 0.06766364754045191;
constexpr double kIntegrationTolRel = 2e-5;
const std::string kMiniScan = std::string(R"(name: mini-scan
model: MODEL
type: scan
settling_s: 2
duration_s: 12
pose: {azimuth_deg: 10, elevation_deg: 40}
output: {frames_hz: 0}
)") + testing::kSmallDaisyScan + "  feedforward: true\n";

TEST(FeedforwardRuns, ZeroErrorAndLatencyKeepTodaysScanNumbers) {
    testing::TempDir dir;
    std::string ctl = testing::readText(testing::sourcePath("models/mini/control.yaml"));
    // The new keys written out at their defaults.
    for (std::size_t at = 0; (at = ctl.find("inertia_kgm2: auto", at)) != std::string::npos; at += 10)
        ctl.insert(at + 18, "\n      inertia_error: 0\n      latency_s: 0\n      velocity_only: false");
    dir.write("control.yaml", ctl);
    dir.write("mini.urdf", testing::readText(testing::sourcePath("models/mini/mini.urdf")));
    std::string text = kMiniScan;
    text.replace(text.find("MODEL"), 5, "mini.urdf");
    CaseRun r = runCase(loadCase(dir.write("scan.yaml", text).string()));
    ASSERT_TRUE(r.result.ok()) << r.result.error;
    const double xel = units::radToArcsec(r.result.control.xel.dynamic);
    const double el = units::radToArcsec(r.result.control.el.dynamic);
    // The same case with the control file as it is (no feedforward keys).
    testing::TempDir plain;
    plain.write("control.yaml", testing::readText(testing::sourcePath("models/mini/control.yaml")));
    plain.write("mini.urdf", testing::readText(testing::sourcePath("models/mini/mini.urdf")));
    CaseRun p = runCase(loadCase(plain.write("scan.yaml", text).string()));
    ASSERT_TRUE(p.result.ok()) << p.result.error;
    const double xelPlain = units::radToArcsec(p.result.control.xel.dynamic);
    const double elPlain = units::radToArcsec(p.result.control.el.dynamic);
    EXPECT_NEAR(xel, xelPlain, kSameNumbersTolRel * xelPlain) << xel;
    EXPECT_NEAR(el, elPlain, kSameNumbersTolRel * elPlain) << el;
    EXPECT_NEAR(xel, kTodayXelArcsec, kIntegrationTolRel * kTodayXelArcsec) << xel;
    EXPECT_NEAR(el, kTodayElArcsec, kIntegrationTolRel * kTodayElArcsec) << el;
}

}  // namespace
}  // namespace boresight::sim
