// `boresight scan preview`: outputs of an example case, refusal exit code
// and message, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/test_util.hpp"

namespace boresight {
namespace {

namespace fs = std::filesystem;

TEST(ScanPreview, WritesPlotsCsvAndSummaryForTheExampleCase) {
    testing::TempDir out;
    const auto r = testing::runCli(
        {"scan", "preview", testing::sourcePath("cases/scan-lissajous-daisy-el45.yaml"), "--out", out.path().string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* f : {"scan_sky.svg", "scan_sky.png", "scan_profiles.svg", "scan_profiles.png",
                          "scan_trajectory.csv", "scan_summary.md", "scan_summary.json"})
        EXPECT_TRUE(fs::exists(out / f)) << f;
    const auto j = nlohmann::json::parse(boresight::testing::readText(out / "scan_summary.json"));
    EXPECT_EQ(j["pattern"], "lissajous_daisy");
    EXPECT_TRUE(j["feasible"].get<bool>());
    EXPECT_NEAR(j["peaks"]["sky_speed_deg_s"]["value"].get<double>(), 3.0, 1e-6);
    EXPECT_LE(j["peaks"]["sky_acc_deg_s2"]["value"].get<double>(), 1.0 + 1e-9);
    EXPECT_NEAR(j["peaks"]["coverage_radius_deg"]["value"].get<double>(), 10.0, 1e-3);
    // The case names the reference model: its azimuth rate limit 4.3 deg/s
    // bounds the centre elevation at acos(3 / 4.3).
    EXPECT_NEAR(j["feasible_centre_elevation_deg"]["highest"].get<double>(), std::acos(3.0 / 4.3) * 180 / M_PI, 0.01);
    EXPECT_NEAR(j["centre"]["elevation_deg"].get<double>(), 45.0, 1e-12);
    // CSV: header plus one row per 0.05 s, starting at rest at the centre.
    const std::string csv = boresight::testing::readText(out / "scan_trajectory.csv");
    EXPECT_NE(csv.find("t_s,az_deg,el_deg,az_rate_deg_s"), std::string::npos);
    EXPECT_NE(csv.find("\n0,0,45,0,0,0,0,0,0,0,0,0,0,0,0\n"), std::string::npos);
    const std::string md = boresight::testing::readText(out / "scan_summary.md");
    EXPECT_NE(md.find("on-sky speed"), std::string::npos);
    const std::string svg = boresight::testing::readText(out / "scan_profiles.svg");
    EXPECT_NE(svg.find("AZ limit"), std::string::npos);
}

TEST(ScanPreview, RefusesAScanAboveTheFeasibleElevation) {
    testing::TempDir out;
    const auto r = testing::runCli({"scan", "preview", testing::sourcePath("cases/scan-lissajous-daisy-el50-refused.yaml"),
                                    "--out", out.path().string()});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("scan-lissajous-daisy-el50-refused.yaml"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("azimuth rate"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("Highest feasible centre elevation"), std::string::npos) << r.err;
    // With --allow-infeasible the preview is written and says why it is refused.
    const auto w = testing::runCli({"scan", "preview", testing::sourcePath("cases/scan-lissajous-daisy-el50-refused.yaml"),
                                    "--out", out.path().string(), "--allow-infeasible"});
    ASSERT_EQ(w.exitCode, 0) << w.err;
    const auto j = nlohmann::json::parse(boresight::testing::readText(out / "scan_summary.json"));
    EXPECT_FALSE(j["feasible"].get<bool>());
    EXPECT_NE(j["violations"][0].get<std::string>().find("azimuth rate"), std::string::npos);
}

TEST(ScanPreview, BadCaseGivesExitCode2WithFileAndKey) {
    testing::TempDir dir;
    const auto c = dir.write("bad.yaml", "pose: {azimuth_deg: 0, elevation_deg: 30}\nscan:\n  pattern: pong\n  widht_deg: 3\n");
    const auto r = testing::runCli({"scan", "preview", c.string(), "--out", (dir / "o").string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("bad.yaml"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("scan.widht_deg"), std::string::npos) << r.err;
    const auto n = dir.write("nopose.yaml", "scan:\n  pattern: pong\n");
    const auto q = testing::runCli({"scan", "preview", n.string(), "--out", (dir / "o").string()});
    EXPECT_EQ(q.exitCode, 2);
    EXPECT_NE(q.err.find("pose"), std::string::npos) << q.err;
}

}  // namespace
}  // namespace boresight
