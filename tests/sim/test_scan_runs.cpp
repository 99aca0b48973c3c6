// Scan cases end to end: a rigid structure has no residual, feedforward
// removes the elevation control contribution on the reference scan, scan and
// wind combine in one case, and infeasible scans are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "src/common/units.hpp"
#include "src/sim/run_case.hpp"
#include "src/common/error.hpp"
#include "src/sim/scan_case.hpp"
#include "src/model/parser.hpp"
#include "support/reference_model.hpp"
#include "support/test_util.hpp"

namespace boresight::sim {
namespace {


TEST(ScanRuns, RigidStructureHasNoResidual) {
    testing::TempDir dir;
    // Everything welded: the line of sight is fixed by the axis angles the
    // load-side encoders read.
    const std::string model = testing::writeMiniWithoutLegs(dir, "rigid.urdf", true);
    const std::string c = dir.write("scan.yaml", "name: rigid-scan\nmodel: rigid.urdf\ntype: scan\nsettling_s: 2\n"
                                                 "pose: {azimuth_deg: 10, elevation_deg: 40}\noutput: {frames_hz: 0}\n" +
                                                     std::string(testing::kSmallDaisyScan) + "  feedforward: true\n")
                              .string();
    CaseRun r = runCase(loadCase(c));
    ASSERT_TRUE(r.result.ok()) << r.result.error;
    const auto& res = r.result;
    // The scan moves the axes (control errors well above noise) but the
    // residual, line of sight minus encoders, stays at numerical noise.
    EXPECT_GT(units::radToArcsec(res.control.el.dynamic), 1e-3);
    EXPECT_LT(units::radToArcsec(res.residual.xel.dynamic), 1e-5);
    EXPECT_LT(units::radToArcsec(res.residual.el.dynamic), 1e-5);
    EXPECT_NEAR(res.total.el.dynamic, res.control.el.dynamic, 1e-5 * res.control.el.dynamic + 1e-12);
    EXPECT_NEAR(res.total.xel.dynamic, res.control.xel.dynamic, 1e-5 * res.control.xel.dynamic + 1e-12);
}

std::string referenceScan(const testing::TempDir& dir, bool feedforward, double duration, const std::string& extra = "") {
    return dir
        .write(std::string("ref-") + (feedforward ? "ff" : "noff") + ".yaml",
               "name: ref\nmodel: " + testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf") +
                   "\ntype: " + (extra.empty() ? "scan" : "both") + "\nsettling_s: 7\nduration_s: " +
                   std::to_string(duration) + "\npose: {azimuth_deg: 0, elevation_deg: 20}\noutput: {frames_hz: 0}\n"
                   "scan:\n  pattern: lissajous_daisy\n  repetitions: 2\n  ramp_s: auto\n  feedforward: " +
                   (feedforward ? "true" : "false") + "\n" + extra)
        .string();
}

TEST(ScanRuns, FeedforwardReducesTheElevationControlContribution) {
    testing::TempDir dir;
    CaseRun off = runCase(loadCase(referenceScan(dir, false, 40)));
    CaseRun on = runCase(loadCase(referenceScan(dir, true, 40)));
    ASSERT_TRUE(off.result.ok()) << off.result.error;
    ASSERT_TRUE(on.result.ok()) << on.result.error;
    const double elOff = off.result.control.el.dynamic, elOn = on.result.control.el.dynamic;
    EXPECT_LT(elOn, 0.1 * elOff) << units::radToArcsec(elOn) << " vs " << units::radToArcsec(elOff) << " arcsec";
    EXPECT_LT(on.result.control.xel.dynamic, off.result.control.xel.dynamic);
}

TEST(ScanRuns, ScanAndWindTogether) {
    testing::TempDir dir;
    const std::string c = referenceScan(dir, true, 20, "wind: {source: synthetic, speed_ms: 8, angle_of_attack_deg: 45}\n");
    CaseRun r = runCase(loadCase(c));
    ASSERT_TRUE(r.result.ok()) << r.result.error;
    EXPECT_NE(r.result.windDescription.find("synthetic"), std::string::npos);
    EXPECT_GT(r.result.total.el.dynamic, 0);
}

TEST(ScanRuns, AScanAboveTheFeasibleElevationIsRefused) {
    testing::CliResult r = testing::runCli({"run", testing::sourcePath("cases/scan-lissajous-daisy-el50-refused.yaml"),
                                            "--out", "/tmp/never-written", "--quiet"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("azimuth rate"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("exceeds the limit 4.300 deg/s"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("Highest feasible centre elevation"), std::string::npos) << r.err;
}

TEST(ScanRuns, AScanBeyondTheAzimuthJointLimitIsRefused) {
    testing::TempDir dir;
    auto scanAt = [&](double az) {
        return dir
            .write("az.yaml", "name: az\nmodel: " + testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf") +
                                  "\ntype: scan\npose: {azimuth_deg: " + std::to_string(az) +
                                  ", elevation_deg: 20}\nscan:\n  pattern: lissajous_daisy\n")
            .string();
    };
    try {
        makeScanCase(loadCase(scanAt(269.5)), model::loadModelSpec(testing::sourcePath(
                                                  "models/atlast50-lumped/atlast50-lumped.urdf")));
        FAIL() << "a scan through the +270 deg azimuth limit was accepted";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("pose.azimuth_deg"), std::string::npos) << m;
        EXPECT_NE(m.find("beyond the azimuth joint limits [-270, 270] deg"), std::string::npos) << m;
    }
    EXPECT_NO_THROW(makeScanCase(loadCase(scanAt(250)),
                                 model::loadModelSpec(testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf"))));
}

}  // namespace
}  // namespace boresight::sim
