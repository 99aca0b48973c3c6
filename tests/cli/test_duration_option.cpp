// --duration of the commands that run a case (run, verify, contributions,
// sensitivity; src/cli/common_options.hpp DurationOption): one check and one
// message for all four, and the value given is the duration the case runs.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "support/test_util.hpp"

namespace fs = std::filesystem;
using boresight::testing::readText;
using boresight::testing::runCli;
using boresight::testing::sourcePath;
using boresight::testing::TempDir;

namespace {

constexpr double kWindowEndTolS = 1e-9;   // the window ends at the last control sample, t = duration

/// A 10 s torque-step case on the mini model (cheap with either solver).
fs::path miniCase(const TempDir& dir) {
    return dir.write("mini.yaml", "name: mini-duration\nmodel: " + sourcePath("models/mini/mini.urdf") +
                                      "\npose: {azimuth_deg: 30, elevation_deg: 40}\nduration_s: 10\nsettling_s: 1\n"
                                      "output: {frames_hz: 0}\nexcitation:\n"
                                      "  - {type: torque_step, link: m2_unit, axis: [0, 1, 1], torque_nm: 2000, "
                                      "time_s: 1.5}\n");
}

}  // namespace

TEST(DurationOption, EveryCommandRefusesBadValuesWithOneMessage) {
    TempDir dir;
    const std::string c = miniCase(dir).string(), out = (dir.path() / "out").string();
    const std::vector<std::vector<std::string>> commands = {
        {"run", c, "--out", out, "--quiet"},
        {"verify", c, "--quiet"},
        {"contributions", c, "--quiet"},
        {"sensitivity", c, "--param", "bs:beam[leg_*]/section@iz", "--out", out, "--quiet"}};
    for (const auto& cmd : commands)
        for (const char* bad : {"0", "-1", "nan", "inf", "1e12"}) {
            std::vector<std::string> args = cmd;
            args.insert(args.end(), {"--duration", bad});
            const auto r = runCli(args);
            EXPECT_EQ(r.exitCode, 2) << cmd[0] << " --duration " << bad << ": " << r.err;
            EXPECT_NE(r.err.find("--duration: must be a finite number of seconds in (0, 1e+07]"), std::string::npos)
                << cmd[0] << " --duration " << bad << ": " << r.err;
        }
    EXPECT_FALSE(fs::exists(out));   // refused before any output
}

TEST(DurationOption, TheGivenDurationIsTheOneRun) {
    TempDir dir;
    const std::string c = miniCase(dir).string();
    auto r = runCli({"run", c, "--solver", "modal", "--duration", "3", "--out", (dir.path() / "run").string(),
                     "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json s = nlohmann::json::parse(readText(dir.path() / "run" / "summary.json"));
    EXPECT_NEAR(s["statistics_window_s"][1].get<double>(), 3.0, kWindowEndTolS);
    r = runCli({"contributions", c, "--duration", "4", "--out", (dir.path() / "k").string(), "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json k = nlohmann::json::parse(readText(dir.path() / "k" / "contributions.json"));
    EXPECT_NEAR(k["statistics_window_s"][1].get<double>(), 4.0, kWindowEndTolS);
    // Without the option: the case's own duration.
    r = runCli({"contributions", c, "--out", (dir.path() / "k10").string(), "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json k10 = nlohmann::json::parse(readText(dir.path() / "k10" / "contributions.json"));
    EXPECT_NEAR(k10["statistics_window_s"][1].get<double>(), 10.0, kWindowEndTolS);
}
