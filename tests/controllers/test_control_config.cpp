// Controller files: invalid values give errors naming file and key.
#include <gtest/gtest.h>

#include "controllers/control_config.hpp"
#include "src/common/error.hpp"
#include "support/test_util.hpp"

namespace boresight::control {
namespace {

const char* kValid = R"(sample_rate_hz: 200
axes:
  az:
    position: {kp: 3.0, ki: 1.0}
    velocity: {kp: 9.0e9, ki: 5.0}
    drive: {lag_s: 0.003, delay_s: 0.001}
  el:
    position: {kp: 3.0}
    velocity: {kp: 4.0e9, ki: 5.0}
    filters:
      - {type: notch, frequency_hz: 4.5, width_hz: 2, depth_db: 20}
    feedforward: {velocity: 1, acceleration: 1, inertia_kgm2: auto}
    drive: {lag_s: 0.003, delay_s: 0.001, torque_limit_nm: 1.0e7}
)";

ControlConfig parse(const std::string& text) { return parseControlConfig(YamlNode::loadString(text, "ctl.yaml")); }

TEST(ControlConfig, ValidFileParses) {
    ControlConfig c = parse(kValid);
    EXPECT_EQ(c.sampleRateHz, 200);
    EXPECT_EQ(c.az.positionKi, 1.0);
    EXPECT_EQ(c.el.filters.size(), 1u);
    EXPECT_TRUE(c.el.torqueLimit.has_value());
    EXPECT_FALSE(c.el.inertia.has_value());
    // Round trip through the YAML writer.
    ControlConfig r = parse(toYaml(c));
    EXPECT_EQ(r.el.velocityKp, c.el.velocityKp);
    EXPECT_EQ(r.el.filters[0].depthDb, 20);
}

void expectError(const std::string& text, const std::string& key, const std::string& reason) {
    try {
        parse(text);
        FAIL() << "expected an error about " << key;
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("ctl.yaml"), std::string::npos) << msg;
        EXPECT_NE(msg.find(key), std::string::npos) << msg;
        EXPECT_NE(msg.find(reason), std::string::npos) << msg;
    }
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
    s.replace(s.find(from), from.size(), to);
    return s;
}

TEST(ControlConfig, InvalidValuesNameFileAndKey) {
    expectError(replace(kValid, "kp: 9.0e9", "kp: -9.0e9"), "axes.az.velocity.kp", "must be in [0, 1e+15] (got -9e+09)");
    expectError(replace(kValid, "delay_s: 0.001}\n  el", "delay_s: -0.001}\n  el"), "axes.az.drive.delay_s",
                "must be in [0, 10]");
    expectError(replace(kValid, "  el:\n", "  xy:\n"), "axes", "unknown key 'xy'");
    expectError(replace(kValid, "    velocity: {kp: 9.0e9, ki: 5.0}\n", ""), "axes.az", "missing required key 'velocity'");
    expectError(replace(kValid, "kp: 3.0, ki: 1.0", "kp: three"), "axes.az.position.kp", "expected a number");
    expectError(replace(kValid, "frequency_hz: 4.5", "frequency_hz: 150"), "frequency_hz", "Nyquist");
    expectError(replace(kValid, "type: notch", "type: comb"), "type", "unknown filter type");
    expectError(replace(kValid, "sample_rate_hz: 200", "sample_rate_hz: 0"), "sample_rate_hz", "must be in");
}

TEST(ControlConfig, FeedforwardImperfectionsParseAndRoundTrip) {
    ControlConfig c = parse(replace(kValid, "inertia_kgm2: auto}",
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
    ControlConfig r = parse(toYaml(c));
    EXPECT_EQ(r.el.ffInertiaError, -0.05);
    EXPECT_EQ(r.el.ffLatencyS, 0.004);
    EXPECT_TRUE(r.el.ffVelocityOnly);
    ASSERT_EQ(r.el.prefilter.size(), 1u);
    EXPECT_EQ(r.el.prefilter[0].depthDb, 20);
}

TEST(ControlConfig, BadFeedforwardValuesNameFileAndKey) {
    const std::string ff = "inertia_kgm2: auto}";
    expectError(replace(kValid, ff, "inertia_kgm2: auto, latency_s: .nan}"), "axes.el.feedforward.latency_s",
                "expected a number");
    expectError(replace(kValid, ff, "inertia_kgm2: auto, latency_s: -0.001}"), "axes.el.feedforward.latency_s",
                "must be in [0, 1]");
    expectError(replace(kValid, ff, "inertia_kgm2: auto, inertia_error: -1.5}"), "axes.el.feedforward.inertia_error",
                "must be in [-0.9, 1]");
    expectError(replace(kValid, ff, "inertia_kgm2: auto, inertia_follows_elevation: true}"),
                "axes.el.feedforward.inertia_follows_elevation", "azimuth axis only");
    expectError(replace(kValid, ff, "inertia_kgm2: auto, prefilter: [{type: notch, frequency_hz: 2}]}"),
                "axes.el.feedforward.prefilter[0]", "width_hz");
}

TEST(ControlConfig, CliReportsNanLatencyWithExitCode2) {
    testing::TempDir dir;
    const std::string bad =
        dir.write("ctl.yaml", replace(kValid, "inertia_kgm2: auto}", "inertia_kgm2: auto, latency_s: .nan}")).string();
    testing::CliResult r =
        testing::runCli({"margins", testing::sourcePath("models/atlast50/atlast50.urdf"), "--control", bad});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("ctl.yaml"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("axes.el.feedforward.latency_s"), std::string::npos) << r.err;
}

TEST(ControlConfig, CliReportsBadControlFileWithExitCode2) {
    testing::TempDir dir;
    const std::string bad = dir.write("ctl.yaml", replace(kValid, "kp: 9.0e9", "kp: -1")).string();
    testing::CliResult r =
        testing::runCli({"margins", testing::sourcePath("models/atlast50/atlast50.urdf"), "--control", bad});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("axes.az.velocity.kp"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace boresight::control
