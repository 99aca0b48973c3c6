// `boresight sensitivity` as a campaign (campaign::runSensitivityStudy): the
// 2N+1 runs in worker processes give the same elasticities as the serial
// path (--serial, sim::calcSensitivity), to the last bit; a rerun into the
// same --out resumes (runs nothing); a rerun with one more parameter runs
// only the new cases; a path that matches nothing is refused before anything
// is written.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "support/test_util.hpp"

namespace fs = std::filesystem;
using boresight::testing::readText;
using boresight::testing::runCli;
using boresight::testing::writeMiniBusStepCase;
using boresight::testing::TempDir;

namespace {

const std::vector<std::string> kParams = {"--param", "bs:compliance[bus_mount]@stiffness", "--param",
                                          "bs:drive[el]@stiffness", "--step", "5%"};

std::vector<std::string> command(const fs::path& c, const fs::path& out, std::vector<std::string> extra) {
    std::vector<std::string> a = {"sensitivity", c.string(), "--out", out.string(), "--quiet"};
    a.insert(a.end(), kParams.begin(), kParams.end());
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
}

}  // namespace

TEST(SensitivityCampaign, ParallelCampaignEqualsSerialAndResumes) {
    TempDir dir;
    const fs::path c = writeMiniBusStepCase(dir);
    auto r = runCli(command(c, dir.path() / "serial", {"--serial"}));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_FALSE(fs::exists(dir.path() / "serial" / "campaign"));
    r = runCli(command(c, dir.path() / "par", {"--workers", "2"}));
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("5 cases; 0 done before, 5 to run; 2 worker processes"), std::string::npos) << r.out;
    const std::string serial = readText(dir.path() / "serial" / "sensitivity.json");
    const nlohmann::json js = nlohmann::json::parse(serial);
    ASSERT_EQ(js["rows"].size(), 2u);
    EXPECT_TRUE(js["rows"][0]["elasticity"]["pe_xel"].is_number());
    // The same numbers: the JSON (17 significant digits) and the table, identical.
    EXPECT_EQ(readText(dir.path() / "par" / "sensitivity.json"), serial);
    EXPECT_EQ(readText(dir.path() / "par" / "sensitivity.md"), readText(dir.path() / "serial" / "sensitivity.md"));
    EXPECT_TRUE(fs::exists(dir.path() / "par" / "campaign" / "campaign.sqlite"));

    // The same command again: every run is done, nothing runs, the same result.
    r = runCli(command(c, dir.path() / "par", {"--jobs", "2"}));
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("5 done before, 0 to run"), std::string::npos) << r.out;
    EXPECT_EQ(readText(dir.path() / "par" / "sensitivity.json"), serial);

    // One more parameter: only its two runs are new.
    r = runCli(command(c, dir.path() / "par", {"--param", "bs:drive[az]@torque_limit"}));
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("7 cases; 5 done before, 2 to run"), std::string::npos) << r.out;
    EXPECT_EQ(nlohmann::json::parse(readText(dir.path() / "par" / "sensitivity.json"))["rows"].size(), 3u);
}

TEST(SensitivityCampaign, PathThatMatchesNothingIsRefusedBeforeAnyRun) {
    TempDir dir;
    const fs::path out = dir.path() / "never";
    const auto r = runCli({"sensitivity", writeMiniBusStepCase(dir).string(), "--param", "bs:beam[nope_*]/section@iz", "--out",
                           out.string(), "--quiet"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("bs:beam[nope_*]/section@iz"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    const auto s = runCli({"sensitivity", writeMiniBusStepCase(dir).string(), "--param", "bs:compliance[bus_mount]@stiffness",
                           "--out", out.string(), "--serial", "--workers", "2"});
    EXPECT_EQ(s.exitCode, 2) << s.err;
    EXPECT_NE(s.err.find("--serial"), std::string::npos) << s.err;
}
