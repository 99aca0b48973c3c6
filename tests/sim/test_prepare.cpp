// The compile step is the only place cases are checked: every refusal of a
// run is a refusal of the campaign dry run, with the same exit code (2) and
// the same message (up to the file label and YAML line numbers, which differ
// between a case file and the case a sweep expands to).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "src/common/error.hpp"
#include "src/sim/prepare.hpp"
#include "support/test_util.hpp"

namespace fs = std::filesystem;
using namespace boresight;

namespace {

struct BadCase {
    const char* what;   // the check it trips
    std::string body;   // case keys after name/model
    const char* expect; // a substring of the reason
};

std::vector<BadCase> corpus() {
    const std::string pose = "pose: {azimuth_deg: 0, elevation_deg: 45}\n";
    const std::string scan =
        "type: scan\nscan: {pattern: lissajous_daisy, amplitude_xel_deg: 1, amplitude_el_deg: 1, frequency_xel: 2, "
        "frequency_el: 1, repetitions: 1, limits: {speed_deg_s: 0.5, acceleration_deg_s2: 0.2}, feedforward: true}\n";
    return {
        {"override matching nothing", pose + "duration_s: 1\noverrides: [\"bs:beam[nope]/section@area=1\"]\n",
         "no <bs:beam> element"},
        {"pose outside the joint limits", "pose: {azimuth_deg: 0, elevation_deg: -10}\nduration_s: 1\n",
         "outside the limits"},
        {"output rate not dividing the control rate", pose + "duration_s: 1\noutput: {rate_hz: 7}\n",
         "does not divide the control sample rate"},
        {"statistics window shorter than two periods", pose + "duration_s: 1\nsettling_s: 0.995\n",
         "at least two control periods"},
        {"torque step on an unknown link",
         pose + "duration_s: 1\nexcitation:\n  - {type: torque_step, link: nowhere, axis: [0, 0, 1], torque_nm: 1, "
                "time_s: 0.1}\n",
         "unknown link 'nowhere'"},
        {"wind on a model without aero elements",
         pose + "duration_s: 1\nwind: {source: synthetic, speed_ms: 9, spectrum: kaimal}\n", "no <bs:aero> elements"},
        {"scan duration longer than the scan", pose + scan + "duration_s: 100000\n", "longer than the scan"},
        {"scan beyond the elevation range",
         "pose: {azimuth_deg: 0, elevation_deg: 88}\ntype: scan\nscan: {pattern: lissajous_daisy, amplitude_xel_deg: 1, "
         "amplitude_el_deg: 5, frequency_xel: 2, frequency_el: 1, repetitions: 1, limits: {speed_deg_s: 0.5, "
         "acceleration_deg_s2: 0.2}}\n",
         "elevation"},
        {"controller delay beyond the delay line",
         pose + "duration_s: 1\ncontrol: long-delay.yaml\n", "control periods; at most"},
    };
}

/// The reason of an error line: without "boresight: error: ", the file label
/// up to the first ": ", and "(line N)" parts.
std::string reason(std::string msg) {
    const std::string tag = "boresight: error: ";
    if (auto at = msg.find(tag); at != std::string::npos) msg = msg.substr(at + tag.size());
    if (auto nl = msg.find('\n'); nl != std::string::npos) msg = msg.substr(0, nl);
    if (auto colon = msg.find(": "); colon != std::string::npos) msg = msg.substr(colon + 2);
    return std::regex_replace(msg, std::regex(" \\(line [0-9]+\\)"), "");
}

TEST(PrepareCase, TheDryRunRefusesWhatTheRunRefusesWithTheSameMessage) {
    boresight::testing::TempDir dir;
    fs::copy_file(boresight::testing::sourcePath("models/mini/mini.urdf"), dir / "mini.urdf");
    fs::copy_file(boresight::testing::sourcePath("models/mini/control.yaml"), dir / "control.yaml");
    {
        std::string ctl = boresight::testing::readText(dir / "control.yaml");
        const std::string from = "delay_s: 0.001";
        ASSERT_NE(ctl.find(from), std::string::npos);
        ctl.replace(ctl.find(from), from.size(), "delay_s: 2.0");  // 400 periods at 200 Hz
        dir.write("long-delay.yaml", ctl);
    }
    int n = 0;
    for (const BadCase& b : corpus()) {
        SCOPED_TRACE(b.what);
        const std::string name = "bad" + std::to_string(n++);
        const fs::path casePath = dir.write(name + ".yaml", "name: " + name + "\nmodel: mini.urdf\n" + b.body);
        const fs::path sweepPath = dir.write(name + "-sweep.yaml", "campaign: " + name + "\nbase: " + name + ".yaml\n");

        const auto run = boresight::testing::runCli({"run", casePath.string(), "--quiet", "--out",
                                                     (dir / ("out-" + name)).string()});
        EXPECT_EQ(run.exitCode, 2) << run.err;
        EXPECT_NE(run.err.find(b.expect), std::string::npos) << run.err;
        EXPECT_FALSE(fs::exists(dir / ("out-" + name))) << "a refused case wrote a run directory";

        const auto dry = boresight::testing::runCli(
            {"campaign", sweepPath.string(), "--dry-run", "--out", (dir / ("camp-" + name)).string()});
        EXPECT_EQ(dry.exitCode, 2) << dry.out << dry.err;
        const std::string marker = "INVALID " + name + ": ";
        const auto at = dry.out.find(marker);
        ASSERT_NE(at, std::string::npos) << dry.out << dry.err;
        const std::string dryLine = dry.out.substr(at + marker.size());
        EXPECT_EQ(reason(dryLine), reason(run.err)) << "dry run: " << dryLine << "\nrun: " << run.err;
    }
}

TEST(PrepareCase, DurationOptionRefusalsNameTheOption) {
    boresight::testing::TempDir dir;
    fs::copy_file(boresight::testing::sourcePath("models/mini/mini.urdf"), dir / "mini.urdf");
    fs::copy_file(boresight::testing::sourcePath("models/mini/control.yaml"), dir / "control.yaml");
    const fs::path c = dir.write("c.yaml", "name: c\nmodel: mini.urdf\npose: {elevation_deg: 45}\nduration_s: 5\n"
                                           "settling_s: 2\n");
    const sim::CaseSpec cs = sim::loadCase(c.string());
    for (double bad : {1.0, 0.0, -1.0, std::nan("")}) {
        sim::PrepareOptions o;
        o.durationS = bad;
        try {
            sim::prepareCase(cs, o);
            ADD_FAILURE() << "accepted --duration " << bad;
        } catch (const InputError& e) {
            EXPECT_EQ(e.where(), "--duration");
            EXPECT_EQ(e.file(), "");
        }
    }
    const auto r = boresight::testing::runCli({"run", c.string(), "--duration", "nan", "--quiet", "--out",
                                               (dir / "o").string()});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("--duration"), std::string::npos) << r.err;
}

sim::PrepareOptions checkMode() {
    sim::PrepareOptions o;
    o.mode = sim::PrepareMode::Check;
    return o;
}

TEST(PrepareCase, ResolvesTheScanDurationAndFeedforward) {
    boresight::testing::TempDir dir;
    fs::copy_file(boresight::testing::sourcePath("models/mini/mini.urdf"), dir / "mini.urdf");
    fs::copy_file(boresight::testing::sourcePath("models/mini/control.yaml"), dir / "control.yaml");
    const fs::path c = dir.write("s.yaml", "name: s\nmodel: mini.urdf\npose: {elevation_deg: 30}\ntype: scan\n"
                                           "scan: {pattern: lissajous_daisy, amplitude_xel_deg: 1, amplitude_el_deg: 1, frequency_xel: 2, "
                                           "frequency_el: 1, repetitions: 1, limits: {speed_deg_s: 0.5, "
                                           "acceleration_deg_s2: 0.2}, feedforward: true}\n");
    const sim::PreparedCase p = sim::prepareCase(sim::loadCase(c.string()), checkMode());
    ASSERT_TRUE(p.scan);
    EXPECT_EQ(p.spec.durationS, p.scan->trajectory->getDuration());
    EXPECT_EQ(p.control->az.ffVelocity, 1.0);
    EXPECT_EQ(p.control->el.ffAcceleration, 1.0);
    double d = 0;
    EXPECT_EQ(sim::checkCase(sim::loadCase(c.string()), nullptr, &d), "");
    EXPECT_EQ(d, p.spec.durationS);
}

}  // namespace
