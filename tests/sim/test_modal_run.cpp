// The modal solver (src/sim/modal_run) against the nonlinear runner on the
// same cases: the time responses of a small telescope under command and torque
// excitations, and the pointing statistics of the lumped reference model (models/atlast50-lumped) under wind
// (issue 16: within 3 %); outputs, determinism and refusals.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/sim/run_case.hpp"
#include "src/sim/verify.hpp"
#include "support/test_util.hpp"

namespace fs = std::filesystem;
using namespace boresight;
using boresight::testing::sourcePath;

namespace {

// Tolerances, of the range of the nonlinear signal (pe, ctrl and res channels:
// of the range of the axis's PE). Measured on 2026-12-17 in the comments.
// Command excitations only, every mode kept: encoders 4e-5, motor rates
// 2.4e-3 (el), torques 1.7e-3, PE 2.1e-4.
constexpr double kCommandResponse = 5e-3;
// With a 2 kN m torque step on M2 (drive-train and mount ringing, default
// cut-off 40 Hz): PE 4.7e-3, encoders 6e-4; the elevation motor rate and
// torque ring differently by 8 % / 6 % of their range, because the modal
// solver keeps the diagonal of the modal damping (the dropped coupling shifts
// the eigenvalues of this model by up to 1.1 %, max_eigenvalue_shift) and the
// modes above 40 Hz respond quasi-statically.
constexpr double kStepPointing = 1e-2;
constexpr double kStepDrive = 0.12;
constexpr double kWindStatistics = 0.03;   // issue 16: dynamic PE, control, residual (measured <= 0.3 %)

sim::CaseSpec miniCase(const boresight::testing::TempDir& dir, const std::string& extra) {
    const fs::path p = dir.write(
        "mini.yaml", "name: mini-modal\nmodel: " + sourcePath("models/mini/mini.urdf") +
                         "\npose: {azimuth_deg: 30, elevation_deg: 40}\nduration_s: 10\nsettling_s: 1\n"
                         "integrator: {method: rk-merson, accuracy: 1e-8}\n"
                         "excitation:\n"
                         "  - {type: command_sine, axis: az, amplitude_arcsec: 20, frequency_hz: 0.7, start_s: 0.5}\n"
                         "  - {type: command_step, axis: el, amplitude_arcsec: 10, time_s: 2}\n" + extra);
    return sim::loadCase(p.string());
}

sim::RunResult runWith(const sim::CaseSpec& c, sim::Solver solver) {
    sim::PrepareOptions o;
    o.solver = solver;
    sim::CaseRun r = sim::runCase(c, {}, o);
    EXPECT_TRUE(r.result.ok()) << r.result.error;
    return std::move(r.result);
}

double range(const std::vector<double>& x) {
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    return *hi - *lo;
}

/// Largest difference of a channel between the runs, as a fraction of the
/// nonlinear range of `scaleChannel`.
double channelError(const sim::RunResult& a, const sim::RunResult& b, const std::string& ch,
                    const std::string& scaleChannel) {
    const auto& x = a.recording.channel(ch);
    const auto& y = b.recording.channel(ch);
    double worst = 0;
    for (std::size_t k = 0; k < x.size(); ++k) worst = std::max(worst, std::abs(x[k] - y[k]));
    return worst / range(a.recording.channel(scaleChannel));
}

void compareRuns(const sim::CaseSpec& c, double pointingTol, double driveTol) {
    const sim::RunResult a = runWith(c, sim::Solver::Nonlinear);
    const sim::RunResult b = runWith(c, sim::Solver::Modal);
    ASSERT_EQ(a.recording.names, b.recording.names);
    ASSERT_EQ(a.recording.samples(), b.recording.samples());
    struct Check {
        std::string channel, scale;
        double tol;
    };
    const std::vector<Check> checks = {
        {"az_enc", "az_enc", pointingTol},        {"el_enc", "el_enc", pointingTol},
        {"pe_xel", "pe_xel", pointingTol},        {"pe_el", "pe_el", pointingTol},
        {"ctrl_xel", "pe_xel", pointingTol},      {"ctrl_el", "pe_el", pointingTol},
        {"res_xel", "pe_xel", pointingTol},       {"res_el", "pe_el", pointingTol},
        {"az_motor_rate", "az_motor_rate", driveTol}, {"el_motor_rate", "el_motor_rate", driveTol},
        {"az_torque", "az_torque", driveTol},     {"el_torque", "el_torque", driveTol},
        {"el_torque_cmd", "el_torque_cmd", driveTol}};
    for (const Check& ch : checks) {
        const double e = channelError(a, b, ch.channel, ch.scale);
        EXPECT_LT(e, ch.tol) << ch.channel << " (of the range of " << ch.scale << ")";
        ::testing::Test::RecordProperty(ch.channel, std::to_string(e));
    }
    EXPECT_EQ(b.solver, sim::Solver::Modal);
    EXPECT_GT(b.modal.modes, 0);
}

}  // namespace

TEST(ModalRun, CommandResponsesOfASmallTelescopeMatchTheNonlinearRun) {
    boresight::testing::TempDir dir;
    compareRuns(miniCase(dir, "modal: {cutoff_hz: 1e6}\n"), kCommandResponse, kCommandResponse);
}

TEST(ModalRun, TorqueStepResponseOfASmallTelescopeMatchesTheNonlinearRun) {
    boresight::testing::TempDir dir;
    compareRuns(miniCase(dir, "  - {type: torque_step, link: m2_unit, axis: [0, 1, 0], torque_nm: 2000, time_s: 4}\n"),
                kStepPointing, kStepDrive);
}

TEST(ModalRun, LumpedReferenceModelWindStatisticsWithinThreePercent) {
    boresight::testing::TempDir dir;
    for (double el : {20.0, 60.0, 90.0}) {
        const fs::path p = dir.write(
            "wind.yaml", "name: wind-modal\nmodel: " + sourcePath("models/atlast50-lumped/atlast50-lumped.urdf") +
                             "\npose: {azimuth_deg: 0, elevation_deg: " + std::to_string(el) +
                             "}\nduration_s: 120\nsettling_s: 20\nseed: 1\noutput: {frames_hz: 0}\n"
                             "wind: {source: synthetic, speed_ms: 9, spectrum: kaimal, angle_of_attack_deg: 0}\n");
        const sim::VerifyReport r = sim::verifySolvers(sim::loadCase(p.string()), kWindStatistics);
        for (const sim::VerifyRow& row : r.rows) {
            if (!row.checked) continue;
            EXPECT_TRUE(row.pass) << "EL " << el << " " << row.quantity << " " << row.axis << " " << row.statistic
                                  << ": nonlinear " << units::radToArcsec(row.nonlinear) << "\", modal "
                                  << units::radToArcsec(row.modal) << "\" (" << 100 * row.relative << " %)";
        }
        EXPECT_TRUE(r.pass) << sim::verifyTable(r);
    }
}

TEST(ModalRun, LumpedReferenceModelWithDishPanelsWindStatisticsWithinThreePercent) {
    // The dishes loaded at panels (docs/wind-loads.md, "Panels"): the modal
    // solver linearises the damping of every panel's v + w x r about the mean
    // wind, the nonlinear one applies the panel loads as they are.
    boresight::testing::TempDir dir;
    const fs::path p = dir.write(
        "wind.yaml", "name: wind-modal-panels\nmodel: " + sourcePath("models/atlast50-lumped/atlast50-lumped.urdf") +
                         "\noverrides: ['bs:aero[bus]@rings=4', 'bs:aero[bus]@sectors=8', 'bs:aero[m2_unit]@rings=1', "
                         "'bs:aero[m2_unit]@sectors=4']\npose: {azimuth_deg: 0, elevation_deg: 20}\nduration_s: 120\n"
                         "settling_s: 20\nseed: 1\noutput: {frames_hz: 0}\n"
                         "wind: {source: synthetic, speed_ms: 9, spectrum: kaimal, angle_of_attack_deg: 0}\n");
    const sim::VerifyReport r = sim::verifySolvers(sim::loadCase(p.string()), kWindStatistics);
    for (const sim::VerifyRow& row : r.rows) {
        if (!row.checked) continue;
        EXPECT_TRUE(row.pass) << row.quantity << " " << row.axis << " " << row.statistic << ": nonlinear "
                              << units::radToArcsec(row.nonlinear) << "\", modal " << units::radToArcsec(row.modal)
                              << "\" (" << 100 * row.relative << " %)";
    }
    EXPECT_TRUE(r.pass) << sim::verifyTable(r);
}

TEST(ModalRun, IsDeterministicAndWritesTheRunDirectoryLayout) {
    boresight::testing::TempDir dir;
    const sim::CaseSpec c = miniCase(dir, "solver: modal\nmodal: {cutoff_hz: 25}\n");
    const sim::RunResult a = runWith(c, sim::Solver::Modal);
    const sim::RunResult b = runWith(c, sim::Solver::Modal);
    EXPECT_EQ(a.recording.channels, b.recording.channels);
    EXPECT_EQ(a.recording.frameQ, b.recording.frameQ);
    EXPECT_EQ(a.modal.cutoffHz, 25);
    // Through the CLI: same layout as a nonlinear run, solver named.
    const auto r = boresight::testing::runCli({"run", c.file, "--out", (dir.path() / "run").string(), "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(boresight::testing::readText(dir.path() / "run" / "summary.json"));
    EXPECT_EQ(j["solver"], "modal");
    EXPECT_EQ(j["modal"]["cutoff_hz"], 25.0);
    EXPECT_TRUE(fs::exists(dir.path() / "run" / "timeseries.h5"));
    EXPECT_EQ(j["pe_arcsec"]["xel"]["dynamic"].get<double>(), units::radToArcsec(a.total.xel.dynamic));
}

TEST(ModalRun, BadSolverInputIsRefusedNamingTheKey) {
    boresight::testing::TempDir dir;
    const std::string model = sourcePath("models/mini/mini.urdf");
    auto write = [&](const std::string& name, const std::string& extra) {
        return dir.write(name + ".yaml", "name: " + name + "\nmodel: " + model +
                                             "\npose: {azimuth_deg: 0, elevation_deg: 40}\nduration_s: 2\n" + extra)
            .string();
    };
    struct Bad {
        std::vector<std::string> args;
        std::string expect;
    };
    const std::vector<Bad> bad = {
        {{"run", write("s1", "solver: fast\n")}, "solver must be nonlinear or modal"},
        {{"run", write("s2", "modal: {cutoff_hz: -5}\n")}, "cutoff_hz"},
        {{"run", write("s3", "modal: {cutoff_hz: 10, order: 2}\n")}, "order"},
        {{"run", write("s4", ""), "--solver", "linear"}, "--solver"},
        {{"run", sourcePath("cases/scan-lissajous-daisy-el20.yaml"), "--solver", "modal"}, "scan"},
        {{"verify", write("s5", ""), "--tolerance", "abc"}, "--tolerance"},
    };
    for (const Bad& b : bad) {
        std::vector<std::string> args = b.args;
        args.push_back("--out");
        args.push_back((dir.path() / "never").string());
        const auto r = boresight::testing::runCli(args);
        EXPECT_EQ(r.exitCode, 2) << args[1] << ": " << r.err;
        EXPECT_NE(r.err.find(b.expect), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(dir.path() / "never"));
    }
}
