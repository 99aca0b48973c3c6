// The wind-model options of `boresight wind sweep` (docs/campaigns.md, 7a):
// --field, --profile, --roughness-length, --length-scale-law and
// --shear-fluctuations set their case keys in every generated case, --help
// explains each, and a bad value is refused (exit 2) naming the option before
// any case runs.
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

const std::string kModel = sourcePath("models/atlast50-lumped/atlast50-lumped.urdf");

std::vector<std::string> sweepArgs(const std::string& out, const std::vector<std::string>& extra) {
    std::vector<std::string> a = {"wind",     "sweep", kModel,    "--elevations", "20",     "--speeds", "9",
                                  "--angles", "0",     "--duration", "2",         "--settling", "0",   "--solver",
                                  "modal",    "--no-plots", "--quiet", "--out", out};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
}

}  // namespace

TEST(WindSweepOptions, HelpExplainsEachWindModelOption) {
    const auto r = runCli({"wind", "sweep", "--help"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* o : {"--field", "--profile", "--roughness-length", "--length-scale-law", "--shear-fluctuations"})
        EXPECT_NE(r.out.find(o), std::string::npos) << o;
    for (const char* key : {"wind.field", "wind.profile", "wind.roughness_length_m", "wind.length_scale_law",
                            "wind.shear_fluctuations"})
        EXPECT_NE(r.out.find(key), std::string::npos) << key;
}

TEST(WindSweepOptions, BadValuesAreRefusedNamingTheOption) {
    TempDir dir;
    const std::string out = (dir.path() / "w").string();
    const std::vector<std::vector<std::string>> bad = {
        {"--field", "grid"},
        {"--profile", "linear"},
        {"--length-scale-law", "esdu"},
        {"--roughness-length", "nan"},
        {"--roughness-length", "-0.1"},
        {"--roughness-length", "10"},
        {"--roughness-length", "abc"},
        {"--shear-fluctuations", "maybe"},
        {"--shear-fluctuations", "false", "--field", "coherent"},
        {"--roughness-length", "3", "--field", "coherent"}};
    for (const auto& b : bad) {
        const auto r = runCli(sweepArgs(out, b));
        EXPECT_EQ(r.exitCode, 2) << b[0] << " " << b[1] << ": " << r.err;
        EXPECT_NE(r.err.find(b[0]), std::string::npos) << b[0] << " " << b[1] << ": " << r.err;
    }
    EXPECT_FALSE(fs::exists(fs::path(out) / "campaign" / "runs"));   // refused before any case ran
}

// End to end (modal solver, one 2 s case): the keys reach the case that runs.
TEST(WindSweepOptions, TheGivenKeysAreTheOnesTheCaseRuns) {
    TempDir dir;
    const fs::path out = dir.path() / "w";
    const auto r = runCli(sweepArgs(out.string(), {"--field", "coherent", "--profile", "log", "--roughness-length",
                                                   "0.05", "--length-scale-law", "en1991"}));
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    const std::string sweep = readText(out / "campaign" / "sweep.yaml");
    for (const char* line : {"field: coherent", "profile: log", "roughness_length_m: 0.05", "length_scale_law: en1991"})
        EXPECT_NE(sweep.find(line), std::string::npos) << line;
    std::vector<fs::path> runs;
    for (const auto& e : fs::directory_iterator(out / "campaign" / "runs")) runs.push_back(e.path());
    ASSERT_EQ(runs.size(), 1u);
    const nlohmann::json s = nlohmann::json::parse(readText(runs[0] / "summary.json"));
    EXPECT_EQ(s.at("status"), "ok");
    EXPECT_EQ(s.at("wind").at("description").get<std::string>().rfind("coherent synthetic kaimal wind field", 0), 0u)
        << s.at("wind");
    const std::string resolved = readText(runs[0] / "case.resolved.yaml");
    EXPECT_NE(resolved.find("roughness_length_m: 0.05"), std::string::npos);
    EXPECT_NE(readText(out / "report.md").find("field coherent, log profile, roughness length 0.05 m"),
              std::string::npos);
}
