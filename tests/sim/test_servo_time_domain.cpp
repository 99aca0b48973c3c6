// The nonlinear time-domain simulation against the linear servo model, on
// the reference telescope: small sinusoidal position commands (closed-loop
// gain and phase), and an external torque step on the elevation structure.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "controllers/control_config.hpp"
#include "src/common/units.hpp"
#include "src/linear/loop_analysis.hpp"
#include "src/model/parser.hpp"
#include "src/sim/simulation.hpp"
#include "support/reference_model.hpp"
#include "support/test_util.hpp"

namespace boresight::sim {
namespace {

constexpr double kGainTol = 0.02;     // 2 %
constexpr double kPhaseTolDeg = 2.0;  // 2 deg

CaseSpec baseCase(double elevationDeg, double duration) {
    CaseSpec c;
    c.name = "test";
    c.file = "inline";
    c.modelPath = testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf");
    c.controlPath = testing::sourcePath("models/atlast50-lumped/control.yaml");
    c.elevation = units::degToRad(elevationDeg);
    c.durationS = duration;
    c.output.framesHz = 0;
    c.integrator.method = "rk3";
    c.integrator.accuracy = 1e-6;
    return c;
}

/// Least-squares fit of y = a sin(w t) + b cos(w t) + c.
std::complex<double> fitSine(const std::vector<double>& t, const std::vector<double>& y, double w, double t0) {
    Eigen::MatrixXd X(0, 3);
    std::vector<double> rows;
    Eigen::Matrix3d XtX = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Xty = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i] < t0) continue;
        Eigen::Vector3d r(std::sin(w * t[i]), std::cos(w * t[i]), 1.0);
        XtX += r * r.transpose();
        Xty += r * y[i];
    }
    Eigen::Vector3d p = XtX.ldlt().solve(Xty);
    // y = |G| A sin(w t + phi) = |G| A (cos phi sin + sin phi cos)
    return {p(0), p(1)};
}

TEST(ServoTimeDomain, SinusoidalCommandsMatchTheLinearClosedLoop) {
    const testing::ReferenceModel& ref = testing::referenceModel();
    auto sys = model::buildSystem(ref.spec);
    const double elDeg = 60;
    linear::ServoPlant plant = linear::buildServoPlant(*sys, ref.control, {0.0, units::degToRad(elDeg)});
    linear::ServoModel closed = linear::closeServo(*sys, plant, ref.control, "");
    lti::FrequencyResponder T(closed.closedLoop);

    for (const char* axis : {"az", "el"}) {
        const int k = std::string(axis) == "az" ? 0 : 1;
        for (double f : {0.3, 1.0, 3.0}) {
            const double A = units::arcsecToRad(2.0);
            const double w = 2 * M_PI * f;
            const double periods = f < 1 ? 4 : 8;
            const double duration = 2.0 + periods / f;
            CaseSpec c = baseCase(elDeg, duration);
            Excitation e;
            e.kind = Excitation::Kind::CommandSine;
            e.axis = axis;
            e.amplitude = A;
            e.frequencyHz = f;
            c.excitations.push_back(e);
            RunResult r = simulate(c, ref.spec, ref.control);
            ASSERT_TRUE(r.ok()) << r.error;
            const auto& t = r.recording.channel("t");
            const auto& enc = r.recording.channel(k == 0 ? "az_enc" : "el_enc");
            const double pose = k == 0 ? 0.0 : c.elevation;

            // The linear model driven by the same sampled command, from rest.
            const lti::StateSpace& L = closed.closedLoop;
            Eigen::VectorXd x = Eigen::VectorXd::Zero(L.states());
            std::vector<double> yLin, yNl, yTrans;
            const std::complex<double> g = T(closed.input(std::string(axis) + ".command"),
                                             closed.output(std::string(axis) + ".encoder"), f);
            double worst = 0;
            for (std::size_t i = 0; i < t.size(); ++i) {
                Eigen::VectorXd u = Eigen::VectorXd::Zero(L.numInputs());
                u(3 * k) = A * std::sin(w * t[i]);
                u(3 * k + 1) = A * w * std::cos(w * t[i]);
                u(3 * k + 2) = -A * w * w * std::sin(w * t[i]);
                const double y = (L.C.row(closed.output(std::string(axis) + ".encoder")) * x)(0);
                x = L.A * x + L.B * u;
                const double ySteady = A * (g.real() * std::sin(w * t[i]) + g.imag() * std::cos(w * t[i]));
                yLin.push_back(y);
                yNl.push_back(enc[i] - pose);
                yTrans.push_back(y - ySteady);  // the linear transient
                worst = std::max(worst, std::abs(enc[i] - pose - y));
            }
            // Time domain: sample by sample within 1 % of the amplitude.
            EXPECT_LT(worst / A, 0.01) << axis << " at " << f << " Hz";
            // Frequency domain: remove the (linear) transient and fit a sine.
            std::vector<double> yClean(t.size());
            for (std::size_t i = 0; i < t.size(); ++i) yClean[i] = yNl[i] - yTrans[i];
            const std::complex<double> fit = fitSine(t, yClean, w, 2.0) / A;
            const double gainSim = std::abs(fit), phaseSim = std::arg(fit) * 180 / M_PI;
            const double gainLin = std::abs(g), phaseLin = std::arg(g) * 180 / M_PI;
            EXPECT_NEAR(gainSim / gainLin, 1.0, kGainTol) << axis << " at " << f << " Hz";
            EXPECT_NEAR(phaseSim, phaseLin, kPhaseTolDeg) << axis << " at " << f << " Hz";
        }
    }
}

TEST(ServoTimeDomain, TorqueStepOnTheElevationStructureSettlesLikeTheLinearModel) {
    const testing::ReferenceModel& ref = testing::referenceModel();
    auto sys = model::buildSystem(ref.spec);
    const double elDeg = 45, torque = 2.0e5, tStep = 0.5;  // N m about the elevation axis, at a sample
    // Elevation axis in the el_structure frame is -y (the joint axis).
    linear::PlantExtras extra;
    linear::ForceInput in;
    in.name = "el_structure.torque";
    in.body = sys->linkBodies.at("el_structure");
    in.torque_B = SimTK::Vec3(0, -1, 0);
    extra.inputs.push_back(in);
    linear::ServoPlant plant = linear::buildServoPlant(*sys, ref.control, {0.0, units::degToRad(elDeg)}, extra);
    linear::ServoModel closed = linear::closeServo(*sys, plant, ref.control, "");

    CaseSpec c = baseCase(elDeg, 12.0);
    Excitation e;
    e.kind = Excitation::Kind::TorqueStep;
    e.link = "el_structure";
    e.axisVector[0] = 0;
    e.axisVector[1] = -1;
    e.axisVector[2] = 0;
    e.amplitude = torque;
    e.timeS = tStep;
    c.excitations.push_back(e);
    RunResult r = simulate(c, ref.spec, ref.control);
    ASSERT_TRUE(r.ok()) << r.error;
    const auto& t = r.recording.channel("t");
    const auto& enc = r.recording.channel("el_enc");

    const lti::StateSpace& L = closed.closedLoop;
    const int din = closed.input("el_structure.torque"), out = closed.output("el.encoder");
    Eigen::VectorXd x = Eigen::VectorXd::Zero(L.states());
    double peak = 0, worst = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        Eigen::VectorXd u = Eigen::VectorXd::Zero(L.numInputs());
        u(din) = t[i] >= tStep - 1e-9 ? torque : 0.0;
        const double yLin = (L.C.row(out) * x)(0);
        x = L.A * x + L.B * u;
        const double yNl = enc[i] - c.elevation;
        peak = std::max(peak, std::abs(yLin));
        worst = std::max(worst, std::abs(yNl - yLin));
    }
    ASSERT_GT(units::radToArcsec(peak), 0.05) << "the step must move the axis measurably";
    EXPECT_LT(worst / peak, 0.02) << "peak deflection " << units::radToArcsec(peak) << " arcsec";
    // Integral action brings the encoder back to the command.
    EXPECT_LT(std::abs(enc.back() - c.elevation), 0.2 * peak);
}

// The drive stage's delayed command takes effect at t_k + f T inside the
// sample. With a lag the torque is continuous there, so the switch is
// scheduled inside the sample and the integrator steps across it (one step
// per sample); without a lag the torque jumps and the integrator stops there
// (two stops per sample). Either way the applied torque at every sample is the
// exact delay-and-lag response to the recorded commands, computed here by
// the discrete recursion over the two pieces of each sample.
TEST(ServoTimeDomain, DelayedCommandTakesEffectInsideTheSampleExactly) {
    const testing::ReferenceModel& ref = testing::referenceModel();
    for (const bool lagged : {true, false}) {
        control::ControlConfig control = ref.control;
        if (!lagged) control.az.lagS = control.el.lagS = 0;
        const double T = 1.0 / control.sampleRateHz;
        const double delay = control.el.delayS, lag = control.el.lagS;
        ASSERT_GT(delay, 0);
        ASSERT_LT(delay, T) << "the reference delay is a fraction of a sample";
        const double f = delay / T;

        CaseSpec c = baseCase(45, 1.5);
        c.integrator.accuracy = 1e-4;  // the default: it is the step count of the default that is asserted
        Excitation e;
        e.kind = Excitation::Kind::CommandSine;
        e.axis = "el";
        e.amplitude = units::arcsecToRad(5.0);
        e.frequencyHz = 2.0;
        c.excitations.push_back(e);
        RunResult r = simulate(c, ref.spec, control);
        ASSERT_TRUE(r.ok()) << r.error;
        const auto& cmd = r.recording.channel("el_torque_cmd");
        const auto& applied = r.recording.channel("el_torque");
        const long samples = static_cast<long>(cmd.size()) - 1;
        ASSERT_GT(samples, 200);

        double a = applied[0], scale = 0, worst = 0;
        for (long k = 0; k < samples; ++k) {
            // Over [t_k, t_k + f T) the input is the previous command, then this one.
            const double before = k == 0 ? applied[0] : cmd[k - 1];
            if (lag > 0) {
                const double atSwitch = before + (a - before) * std::exp(-f * T / lag);
                a = cmd[k] + (atSwitch - cmd[k]) * std::exp(-(1 - f) * T / lag);
            } else {
                a = cmd[k];
            }
            scale = std::max(scale, std::abs(cmd[k] - cmd[0]));
            worst = std::max(worst, std::abs(applied[k + 1] - a));
        }
        ASSERT_GT(scale, 1e3) << "the command must move the torque (N m)";
        EXPECT_LT(worst, 1e-9 * std::abs(applied[0]) + 1e-9 * scale) << (lagged ? "lagged" : "unlagged");
        // The steps the integrator took: about one per sample (the error
        // control may shorten a few), or at least two (every switch ends one).
        if (lagged)
            EXPECT_LT(r.integratorSteps, samples + samples / 5) << "a lagged drive's switch must not end a step ("
                                                                << r.integratorRejected << " rejected)";
        else
            EXPECT_GE(r.integratorSteps, 2 * samples) << "an unlagged drive's switch ends a step";
    }
}

}  // namespace
}  // namespace boresight::sim
