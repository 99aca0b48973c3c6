// `boresight sensitivity --wind-sweep` (src/campaign/wind_sensitivity): with
// one angle of attack per speed the per-speed elasticities are those of the
// single case at that speed, and the budget value's elasticity follows from
// that case's XEL and EL values; refusals name the option.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "support/test_util.hpp"

namespace fs = std::filesystem;
using boresight::testing::readText;
using boresight::testing::runCli;
using boresight::testing::sourcePath;

namespace {

constexpr double kSameRuns = 1e-9;   // the same case run twice: identical to rounding of the database text

/// The mini model with a drag element on the bus (the mini model has none):
/// wind tilts the bus on its mount and loads the EL drive.
fs::path writeMiniAeroModel(const boresight::testing::TempDir& dir) {
    std::string urdf = readText(sourcePath("models/mini/mini.urdf"));
    const std::size_t end = urdf.rfind("</robot>");
    urdf.insert(end, "  <bs:aero link=\"bus\" model=\"drag\" area=\"30\" cd=\"1.2\"><origin xyz=\"1 0 2\"/></bs:aero>\n");
    return dir.write("mini-aero.urdf", urdf);
}

/// A wind case on that model at `elevationDeg`, `speedMs`.
fs::path writeWindCase(const boresight::testing::TempDir& dir, const std::string& file, double elevationDeg,
                       double speedMs) {
    return dir.write(file, "name: " + fs::path(file).stem().string() + "\nmodel: " + writeMiniAeroModel(dir).string() +
                               "\ncontrol: " + sourcePath("models/mini/control.yaml") +
                               "\npose: {azimuth_deg: 0, elevation_deg: " + std::to_string(elevationDeg) +
                               "}\nduration_s: 6\nsettling_s: 1\nseed: 3\noutput: {frames_hz: 0}\n"
                               "wind: {source: synthetic, speed_ms: " + std::to_string(speedMs) +
                               ", spectrum: kaimal, angle_of_attack_deg: 0}\n");
}

double elasticity(double down, double up, double step) {
    return (std::log(up) - std::log(down)) / (std::log(1 + step) - std::log(1 - step));
}

}  // namespace

TEST(WindSensitivity, OneAngleAtEachSpeedGivesTheSingleCaseElasticities) {
    boresight::testing::TempDir dir;
    const std::vector<std::string> params = {"--param", "bs:compliance[bus_mount]@stiffness", "--param",
                                             "control:axes.el.velocity.kp"};
    std::vector<std::string> args = {"sensitivity", writeWindCase(dir, "wind.yaml", 40, 9).string(), "--wind-sweep",
                                     "--speeds", "5,10", "--angles", "0", "--workers", "2", "--quiet", "--out",
                                     (dir / "w").string()};
    args.insert(args.end(), params.begin(), params.end());
    const auto r = runCli(args);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json w = nlohmann::json::parse(readText(dir / "w" / "sensitivity.json"));
    ASSERT_EQ(w["speeds"].size(), 2u);
    EXPECT_EQ(w["elevation_deg"], 20.0);
    EXPECT_TRUE(fs::exists(dir / "w" / "sensitivity_10ms.png"));
    const double step = w["step"].get<double>();
    for (int s = 0; s < 2; ++s) {
        const double speed = s == 0 ? 5 : 10;
        const nlohmann::json& sp = w["speeds"][s];
        EXPECT_EQ(sp["speed_ms"].get<double>(), speed);
        // The single case at the budget elevation and this speed.
        const std::string name = "v" + std::to_string(s) + ".yaml";
        std::vector<std::string> one = {"sensitivity", writeWindCase(dir, name, 20, speed).string(), "--workers", "2",
                                        "--quiet", "--out", (dir / ("s" + std::to_string(s))).string()};
        one.insert(one.end(), params.begin(), params.end());
        const auto r1 = runCli(one);
        ASSERT_EQ(r1.exitCode, 0) << r1.err;
        const nlohmann::json single = nlohmann::json::parse(readText(dir / ("s" + std::to_string(s)) / "sensitivity.json"));
        const nlohmann::json& ch = sp["channels"];
        ASSERT_EQ(ch["rows"].size(), single["rows"].size());
        for (std::size_t i = 0; i < single["rows"].size(); ++i) {
            const nlohmann::json& a = ch["rows"][i];
            const nlohmann::json& b = single["rows"][i];
            EXPECT_EQ(a["param"], b["param"]);
            for (const char* c : {"pe_xel", "pe_el", "ctrl_xel", "ctrl_el", "res_xel", "res_el"}) {
                ASSERT_EQ(a["elasticity"][c].is_null(), b["elasticity"][c].is_null()) << c;
                if (!b["elasticity"][c].is_null()) {
                    EXPECT_NEAR(a["elasticity"][c].get<double>(), b["elasticity"][c].get<double>(), kSameRuns)
                        << speed << " m/s " << b["param"] << " " << c;
                }
            }
        }
        // The budget value: sqrt(XEL^2 + EL^2) of the single case's PE, mean = worst with one angle.
        for (const nlohmann::json& row : sp["rows"]) {
            const nlohmann::json* b = nullptr;
            for (const nlohmann::json& x : single["rows"])
                if (x["param"] == row["param"]) b = &x;
            ASSERT_NE(b, nullptr);
            auto comb = [](const nlohmann::json& v) {
                return std::hypot(v["pe_xel"].get<double>(), v["pe_el"].get<double>());
            };
            const double e = elasticity(comb((*b)["down_dynamic_arcsec"]), comb((*b)["up_dynamic_arcsec"]), step);
            EXPECT_NEAR(row["elasticity"]["budget_mean"].get<double>(), e, kSameRuns) << row["param"];
            EXPECT_NEAR(row["elasticity"]["budget_worst"].get<double>(), e, kSameRuns) << row["param"];
        }
        // The drag on the bus loads the EL drive: a stiffer EL velocity loop lowers the budget value.
        EXPECT_EQ(sp["rows"][0]["param"], "control:axes.el.velocity.kp");
        EXPECT_LT(sp["rows"][0]["elasticity"]["budget_mean"].get<double>(), -0.5) << sp.dump();
    }
}

TEST(WindSensitivity, RefusesACaseWithoutWindAndBadLists) {
    boresight::testing::TempDir dir;
    const fs::path wind = writeWindCase(dir, "wind.yaml", 40, 9);
    const fs::path calm = boresight::testing::writeMiniBusStepCase(dir);
    struct Bad {
        fs::path file;
        std::vector<std::string> extra;
        std::string expect;
    };
    const std::vector<Bad> bad = {{calm, {"--wind-sweep"}, "no wind: section"},
                                  {wind, {"--wind-sweep", "--speeds", "5,5"}, "--speeds"},
                                  {wind, {"--wind-sweep", "--angles", "0,x"}, "--angles"},
                                  {wind, {"--wind-sweep", "--budget-elevation", "95"}, "--budget-elevation"},
                                  {wind, {"--wind-sweep", "--serial"}, "--serial"},
                                  {wind, {"--speeds", "5"}, "applies to --wind-sweep only"}};
    for (const Bad& b : bad) {
        std::vector<std::string> args = {"sensitivity", b.file.string(), "--param", "bs:compliance[bus_mount]@stiffness",
                                         "--quiet", "--out", (dir / "never").string()};
        args.insert(args.end(), b.extra.begin(), b.extra.end());
        const auto r = runCli(args);
        EXPECT_EQ(r.exitCode, 2) << b.expect << ": " << r.err;
        EXPECT_NE(r.err.find(b.expect), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(dir / "never" / "sensitivity.json"));
    }
}
