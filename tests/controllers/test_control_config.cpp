// Controller files: invalid values give errors naming file and key.
#include <gtest/gtest.h>

#include "controllers/control_config.hpp"
#include "src/common/error.hpp"
#include "support/control_checks.hpp"
#include "support/test_util.hpp"

namespace boresight::control {
namespace {

using boresight::testing::replaceFirst;
using boresight::testing::kValidControlFile;
using boresight::testing::parseControl;
using boresight::testing::expectControlError;

TEST(ControlConfig, ValidFileParses) {
    ControlConfig c = parseControl(kValidControlFile);
    EXPECT_EQ(c.sampleRateHz, 200);
    EXPECT_EQ(c.az.positionKi, 1.0);
    EXPECT_EQ(c.el.filters.size(), 1u);
    EXPECT_TRUE(c.el.torqueLimit.has_value());
    EXPECT_FALSE(c.el.inertia.has_value());
    // Round trip through the YAML writer.
    ControlConfig r = parseControl(toYaml(c));
    EXPECT_EQ(r.el.velocityKp, c.el.velocityKp);
    EXPECT_EQ(r.el.filters[0].depthDb, 20);
}

TEST(ControlConfig, InvalidValuesNameFileAndKey) {
    expectControlError(replaceFirst(kValidControlFile, "kp: 9.0e9", "kp: -9.0e9"), "axes.az.velocity.kp",
                       "must be in [0, 1e+15] (got -9e+09)");
    expectControlError(replaceFirst(kValidControlFile, "delay_s: 0.001}\n  el", "delay_s: -0.001}\n  el"),
                       "axes.az.drive.delay_s", "must be in [0, 10]");
    expectControlError(replaceFirst(kValidControlFile, "  el:\n", "  xy:\n"), "axes", "unknown key 'xy'");
    expectControlError(replaceFirst(kValidControlFile, "    velocity: {kp: 9.0e9, ki: 5.0}\n", ""), "axes.az",
                       "missing required key 'velocity'");
    expectControlError(replaceFirst(kValidControlFile, "kp: 3.0, ki: 1.0", "kp: three"), "axes.az.position.kp",
                       "expected a number");
    expectControlError(replaceFirst(kValidControlFile, "frequency_hz: 4.5", "frequency_hz: 150"), "frequency_hz",
                       "Nyquist");
    expectControlError(replaceFirst(kValidControlFile, "type: notch", "type: comb"), "type", "unknown filter type");
    expectControlError(replaceFirst(kValidControlFile, "sample_rate_hz: 200", "sample_rate_hz: 0"), "sample_rate_hz",
                       "must be in");
}

TEST(ControlConfig, FeedforwardImperfectionsParseAndRoundTrip) {
    ControlConfig c = parseControl(
        replaceFirst(kValidControlFile, "inertia_kgm2: auto}",
                "inertia_kgm2: auto, inertia_error: -0.05, latency_s: 0.004, velocity_only: true,\n"
                "                  prefilter: [{type: notch, frequency_hz: 2.5, width_hz: 1, depth_db: 20}]}"));
    EXPECT_EQ(c.el.ffInertiaError, -0.05);
    EXPECT_EQ(c.el.ffLatencyS, 0.004);
    EXPECT_TRUE(c.el.ffVelocityOnly);
    ASSERT_EQ(c.el.prefilter.size(), 1u);
    EXPECT_EQ(c.az.ffLatencyS, 0.0);  // defaults: exact, on time
    EXPECT_EQ(c.az.ffInertiaError, 0.0);
    EXPECT_FALSE(c.az.ffVelocityOnly);
    EXPECT_FALSE(c.az.ffInertiaFollowsElevation);
    ControlConfig r = parseControl(toYaml(c));
    EXPECT_EQ(r.el.ffInertiaError, -0.05);
    EXPECT_EQ(r.el.ffLatencyS, 0.004);
    EXPECT_TRUE(r.el.ffVelocityOnly);
    ASSERT_EQ(r.el.prefilter.size(), 1u);
    EXPECT_EQ(r.el.prefilter[0].depthDb, 20);
}

TEST(ControlConfig, BadFeedforwardValuesNameFileAndKey) {
    const std::string ff = "inertia_kgm2: auto}";
    expectControlError(replaceFirst(kValidControlFile, ff, "inertia_kgm2: auto, latency_s: .nan}"),
                       "axes.el.feedforward.latency_s", "expected a number");
    expectControlError(replaceFirst(kValidControlFile, ff, "inertia_kgm2: auto, latency_s: -0.001}"),
                       "axes.el.feedforward.latency_s", "must be in [0, 1]");
    expectControlError(replaceFirst(kValidControlFile, ff, "inertia_kgm2: auto, inertia_error: -1.5}"),
                       "axes.el.feedforward.inertia_error", "must be in [-0.9, 1]");
    expectControlError(replaceFirst(kValidControlFile, ff, "inertia_kgm2: auto, inertia_follows_elevation: true}"),
                "axes.el.feedforward.inertia_follows_elevation", "azimuth axis only");
    expectControlError(
        replaceFirst(kValidControlFile, ff, "inertia_kgm2: auto, prefilter: [{type: notch, frequency_hz: 2}]}"),
        "axes.el.feedforward.prefilter[0]", "width_hz");
}

TEST(ControlConfig, CliReportsNanLatencyWithExitCode2) {
    testing::TempDir dir;
    const std::string bad = dir.write("ctl.yaml", replaceFirst(kValidControlFile, "inertia_kgm2: auto}",
                                                               "inertia_kgm2: auto, latency_s: .nan}"))
                                .string();
    testing::CliResult r =
        testing::runCli({"margins", testing::sourcePath("models/atlast50/atlast50.urdf"), "--control", bad});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("ctl.yaml"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("axes.el.feedforward.latency_s"), std::string::npos) << r.err;
}

TEST(ControlConfig, CliReportsBadControlFileWithExitCode2) {
    testing::TempDir dir;
    const std::string bad = dir.write("ctl.yaml", replaceFirst(kValidControlFile, "kp: 9.0e9", "kp: -1")).string();
    testing::CliResult r =
        testing::runCli({"margins", testing::sourcePath("models/atlast50/atlast50.urdf"), "--control", bad});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("axes.az.velocity.kp"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace boresight::control
