// Tracking without wind on the reference model: after settling the dynamic
// pointing error is at numerical noise, the static one is the gravity sag of
// the optics; runs are deterministic; divergence is reported, not hidden.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "controllers/control_config.hpp"
#include "src/common/units.hpp"
#include "src/linear/mechanics.hpp"
#include "src/model/parser.hpp"
#include "src/pointing/optics.hpp"
#include "src/sim/run_output.hpp"
#include "src/sim/simulation.hpp"
#include "src/sim/statistics.hpp"
#include "src/common/error.hpp"
#include "support/test_util.hpp"

namespace fs = std::filesystem;

namespace boresight::sim {
namespace {

constexpr double kNoiseArcsec = 1e-6;

CaseSpec trackingCase(double elDeg, double duration) {
    CaseSpec c;
    c.name = "track";
    c.file = "inline";
    c.modelPath = testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf");
    c.controlPath = testing::sourcePath("models/atlast50-lumped/control.yaml");
    c.azimuth = units::degToRad(30);
    c.elevation = units::degToRad(elDeg);
    c.durationS = duration;
    c.settlingS = 1.0;
    return c;
}

TEST(Tracking, NoWindDynamicErrorIsNumericalNoiseAndStaticIsTheGravitySag) {
    model::ModelSpec spec = model::loadModelSpec(testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf"));
    control::ControlConfig control = control::loadControlConfig(testing::sourcePath("models/atlast50-lumped/control.yaml"));
    for (double el : {20.0, 90.0}) {
        CaseSpec c = trackingCase(el, 5.0);
        RunResult r = simulate(c, spec, control);
        ASSERT_TRUE(r.ok()) << r.error;
        EXPECT_LT(units::radToArcsec(r.total.xel.dynamic), kNoiseArcsec) << el;
        EXPECT_LT(units::radToArcsec(r.total.el.dynamic), kNoiseArcsec) << el;
        EXPECT_LT(units::radToArcsec(r.control.el.dynamic), kNoiseArcsec) << el;
        // The static error is the line of sight at the static equilibrium,
        // computed here independently of the runner.
        auto sys = model::buildSystem(spec);
        linear::Equilibrium eq = linear::findEquilibrium(*sys, {c.azimuth, c.elevation});
        sys->system.realize(eq.state, SimTK::Stage::Position);
        pointing::Optics o = pointing::resolveOptics(*sys);
        const pointing::SkyOffset sag =
            pointing::pointingError(pointing::traceChiefRay(*sys, o, eq.state).direction, c.azimuth, c.elevation);
        EXPECT_NEAR(units::radToArcsec(r.total.xel.staticValue), units::radToArcsec(sag.xel), 1e-6) << el;
        EXPECT_NEAR(units::radToArcsec(r.total.el.staticValue), units::radToArcsec(sag.el), 1e-6) << el;
        EXPECT_GT(units::radToArcsec(std::hypot(sag.xel, sag.el)), 1.0) << "a 50 m structure sags by arcsec";
        // Encoders hold the command: the sag is all residual.
        EXPECT_LT(units::radToArcsec(std::abs(r.control.el.staticValue)), 1e-6);
    }
}

TEST(Tracking, DeterministicRuns) {
    model::ModelSpec spec = model::loadModelSpec(testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf"));
    control::ControlConfig control = control::loadControlConfig(testing::sourcePath("models/atlast50-lumped/control.yaml"));
    CaseSpec c = trackingCase(45, 2.0);
    Excitation e;
    e.kind = Excitation::Kind::CommandStep;
    e.axis = "az";
    e.amplitude = units::arcsecToRad(5);
    e.timeS = 0.2;
    c.excitations.push_back(e);
    RunResult a = simulate(c, spec, control), b = simulate(c, spec, control);
    ASSERT_EQ(a.recording.samples(), b.recording.samples());
    for (std::size_t i = 0; i < a.recording.channels.size(); ++i)
        EXPECT_EQ(a.recording.channels[i], b.recording.channels[i]) << a.recording.names[i];
}

TEST(Tracking, StatisticsUseEverySampleWhateverTheOutputRateAndEndAtTheDuration) {
    model::ModelSpec spec = model::loadModelSpec(testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf"));
    control::ControlConfig control = control::loadControlConfig(testing::sourcePath("models/atlast50-lumped/control.yaml"));
    CaseSpec c = trackingCase(60, 3.0);
    Excitation e;
    e.kind = Excitation::Kind::TorqueStep;
    e.link = "bus";
    e.amplitude = 2e6;
    e.timeS = 1.2;
    c.excitations.push_back(e);
    RunResult full = simulate(c, spec, control);
    c.output.rateHz = 10;
    RunResult coarse = simulate(c, spec, control);
    ASSERT_TRUE(full.ok()) << full.error;
    ASSERT_TRUE(coarse.ok()) << coarse.error;
    EXPECT_GT(units::radToArcsec(full.total.xel.dynamic), 0.01) << "the torque step must excite the structure";
    EXPECT_EQ(full.total.xel.dynamic, coarse.total.xel.dynamic);
    EXPECT_EQ(full.residual.el.dynamic, coarse.residual.el.dynamic);
    EXPECT_EQ(full.control.xel.staticValue, coarse.control.xel.staticValue);
    // Samples at 0, T, ..., duration inclusive; the window ends at the duration.
    const double T = control.samplePeriod();
    EXPECT_EQ(full.recording.samples(), static_cast<std::size_t>(std::lround(3.0 / T)) + 1);
    EXPECT_NEAR(full.recording.channel("t").back(), 3.0, 1e-12);
    EXPECT_EQ(coarse.recording.samples(), 31u);
    EXPECT_NEAR(full.statsEnd, 3.0, 1e-12);
}

TEST(Tracking, AWindowWithoutSamplesIsAnErrorNotAZero) {
    model::ModelSpec spec = model::loadModelSpec(testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf"));
    control::ControlConfig control = control::loadControlConfig(testing::sourcePath("models/atlast50-lumped/control.yaml"));
    CaseSpec c = trackingCase(60, 1.0);
    c.settlingS = 1.0 - 0.5 * control.samplePeriod();
    EXPECT_THROW(simulate(c, spec, control), InputError);
    const std::vector<double> t = {0.0}, x = {1.0};
    EXPECT_TRUE(std::isnan(computeStats(t, x, 0, 1).staticValue));
}

TEST(Tracking, PreloadThroughThePositionIntegratorOrAWarning) {
    model::ModelSpec spec = model::loadModelSpec(testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf"));
    control::ControlConfig control = control::loadControlConfig(testing::sourcePath("models/atlast50-lumped/control.yaml"));
    ASSERT_GT(control.el.positionKi, 0);
    CaseSpec c = trackingCase(30, 2.0);
    control.el.velocityKi = 0;  // P velocity loop: the position integrator holds the gravity torque
    RunResult r = simulate(c, spec, control);
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_TRUE(r.warnings.empty());
    EXPECT_LT(units::radToArcsec(r.control.el.dynamic), kNoiseArcsec);
    control.el.positionKi = 0;  // nothing integrates: a transient, and the user is told
    r = simulate(c, spec, control);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].substr(0, 4), "el: ");
    EXPECT_GT(units::radToArcsec(r.control.el.dynamic), kNoiseArcsec);
}

TEST(Tracking, DivergenceIsReportedWithTimeAndSignalAndKeepsThePartialSeries) {
    model::ModelSpec spec = model::loadModelSpec(testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf"));
    control::ControlConfig control = control::loadControlConfig(testing::sourcePath("models/atlast50-lumped/control.yaml"));
    control.az.velocityKp *= 30;   // far beyond the gain margin: unstable
    control.az.torqueLimit = 1e30;  // no saturation to turn it into a bounded limit cycle
    CaseSpec c = trackingCase(45, 20.0);
    Excitation e;
    e.kind = Excitation::Kind::CommandStep;
    e.axis = "az";
    e.amplitude = units::arcsecToRad(1);
    e.timeS = 0.1;
    c.excitations.push_back(e);
    RunResult r = simulate(c, spec, control);
    EXPECT_EQ(r.status, RunStatus::Diverged);
    EXPECT_NE(r.error.find("diverged at t = "), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("azimuth"), std::string::npos) << r.error;
    EXPECT_LT(r.simulatedS, 20.0);
    EXPECT_GT(r.recording.samples(), 10u);
}

TEST(RunCommand, TheResolvedCaseReadsBackAsTheCaseTextWhateverItsLayout) {
    // An indented first line, CRLF line ends and no final newline: the case
    // text in case.resolved.yaml still reads back exactly, and render accepts the run.
    testing::TempDir dir;
    const std::string text = "   # an indented comment first\r\nname: odd\r\nmodel: " +
                             testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf") +
                             "\r\npose: {azimuth_deg: 0, elevation_deg: 45}\r\nduration_s: 0.2\r\nsettling_s: 0";
    const std::string casePath = dir.write("odd.yaml", text).string();
    const std::string out = (dir / "run").string();
    testing::CliResult r = testing::runCli({"run", casePath, "--out", out, "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const YAML::Node rn = YAML::LoadFile(out + "/case.resolved.yaml");
    EXPECT_EQ(rn["case"].as<std::string>(), text);
    EXPECT_EQ(rn["provenance"]["status"].as<std::string>(), "ok");
}

TEST(RunCommand, WritesTheRunDirectoryAndSummary) {
    testing::TempDir dir;
    const std::string casePath = dir.write("track.yaml", "name: track\nmodel: " +
                                                             testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf") +
                                                             "\npose: {azimuth_deg: 10, elevation_deg: 50}\n"
                                                             "duration_s: 2\nsettling_s: 0.5\n")
                                     .string();
    const std::string out = (dir / "run").string();
    testing::CliResult r = testing::runCli({"run", casePath, "--out", out, "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* f : {"summary.json", "timeseries.h5", "case.resolved.yaml"})
        EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
    for (const auto& e : fs::directory_iterator(dir.path()))
        EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
    std::ifstream sj(fs::path(out) / "summary.json");
    const nlohmann::json s = nlohmann::json::parse(sj);
    for (const char* k : {"pe_arcsec", "control_arcsec", "residual_arcsec"})
        for (const char* a : {"xel", "el"})
            for (const char* q : {"static", "dynamic"}) EXPECT_TRUE(s[k][a][q].is_number()) << k << a << q;
    EXPECT_NEAR(s["sim_s"].get<double>(), 2.0, 1e-9);
    EXPECT_GT(s["real_time_factor"].get<double>(), 0);
    // Provenance in the resolved case.
    std::ifstream rc(fs::path(out) / "case.resolved.yaml");
    const std::string resolved((std::istreambuf_iterator<char>(rc)), std::istreambuf_iterator<char>());
    for (const char* k : {"boresight_version", "git_commit", "model_sha256", "seed", "integrator", "wall_s"})
        EXPECT_NE(resolved.find(k), std::string::npos) << k;
    // It is YAML that reads back: the case text verbatim, the provenance typed.
    const YAML::Node rn = YAML::Load(resolved);
    std::ifstream caseIn(casePath);
    const std::string caseText((std::istreambuf_iterator<char>(caseIn)), std::istreambuf_iterator<char>());
    EXPECT_EQ(rn["case"].as<std::string>(), caseText);
    EXPECT_EQ(rn["provenance"]["seed"].as<long long>(), s["seed"].get<long long>());
    EXPECT_EQ(rn["case_file"].as<std::string>(), fs::absolute(casePath).string());
    // CSV export.
    r = testing::runCli({"export-csv", out});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // Columns in recording order (HDF5 itself lists them alphabetically).
    EXPECT_EQ(r.out.substr(0, r.out.find('\n')).substr(0, 26), "t,az_cmd,el_cmd,az_enc,el_");
    EXPECT_GT(std::count(r.out.begin(), r.out.end(), '\n'), 400);
    // Rerunning replaces the run atomically.
    r = testing::runCli({"run", casePath, "--out", out, "--quiet", "--duration", "1"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream sj2(fs::path(out) / "summary.json");
    EXPECT_NEAR(nlohmann::json::parse(sj2)["sim_s"].get<double>(), 1.0, 1e-9);
    // A file the user put into the run directory survives a rerun.
    dir.write("run/anim.txt", "rendered");
    r = testing::runCli({"run", casePath, "--out", out, "--quiet", "--duration", "1"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(fs::path(out) / "anim.txt"));
    EXPECT_TRUE(fs::exists(fs::path(out) / "summary.json"));
    // --duration must be positive.
    r = testing::runCli({"run", casePath, "--out", out, "--quiet", "--duration", "0"});
    EXPECT_NE(r.exitCode, 0);
}

TEST(RunCommand, NeverReplacesAFolderThatIsNotARunDirectory) {
    testing::TempDir dir;
    const std::string casePath = dir.write("track.yaml", "name: track\nmodel: " +
                                                             testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf") +
                                                             "\npose: {azimuth_deg: 10, elevation_deg: 50}\n"
                                                             "duration_s: 0.5\n")
                                     .string();
    dir.write("precious/thesis.tex", "years of work");
    const testing::CliResult r =
        testing::runCli({"run", casePath, "--out", (dir / "precious").string(), "--quiet"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("not a boresight run directory"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(dir / "precious" / "thesis.tex"));
}

TEST(RunCommand, BadCaseFilesNameFileAndKey) {
    testing::TempDir dir;
    const std::string model = testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf");
    struct Bad {
        std::string text, expect;
    };
    const std::vector<Bad> cases = {
        {"model: " + model + "\npose: {elevation_deg: 50}\nduration_s: -1\n", "duration_s"},
        {"model: " + model + "\npose: {elevation_deg: 50}\nduration_s: 2\nsettling_s: 5\n", "settling_s"},
        {"model: /nope.urdf\npose: {elevation_deg: 50}\nduration_s: 2\n", "does not exist"},
        {"model: " + model + "\npose: {elevation_deg: 50}\nduration_s: 2\nintegrator: {method: euler}\n",
         "unknown integrator"},
        {"model: " + model + "\npose: {elevatoin_deg: 50}\nduration_s: 2\n", "unknown key 'elevatoin_deg'"},
        {"model: " + model + "\npose: {elevation_deg: 50}\nduration_s: 2\ntype: scan\n", "needs a 'scan:' section"},
        {"model: " + model + "\npose: {elevation_deg: 50}\nduration_s: 2\noutput: {rate_hz: 33}\n", "output.rate_hz"},
        {"model: " + model + "\n  pose: [\n", "YAML syntax error"},
        {"model: " + model + "\npose: {elevation_deg: 50}\nduration_s: 2\nseed: -1\n", "non-negative"},
        {"model: " + model + "\npose: {elevation_deg: 50}\ntype: scan\nscan: {pattern: lissajous_daisy}\n"
                             "wind: {source: synthetic, speed_ms: 5}\n",
         "type: both"},
        {"model: " + model + "\npose: {elevation_deg: 50}\ntype: both\nscan: {pattern: lissajous_daisy}\n",
         "needs a 'wind:' section"},
    };
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::string p = dir.write("bad" + std::to_string(i) + ".yaml", cases[i].text).string();
        testing::CliResult r = testing::runCli({"run", p, "--out", (dir / "out").string(), "--quiet"});
        EXPECT_EQ(r.exitCode, 2) << cases[i].text << r.err;
        EXPECT_NE(r.err.find(p), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(cases[i].expect), std::string::npos) << r.err;
    }
}

}  // namespace
}  // namespace boresight::sim
