// Sensitivities (src/sim/sensitivity, `boresight sensitivity`): the
// elasticity of a quasi-static deflection against its analytic -1, the
// ranking of a parameter that matters against one that cannot matter, the
// scaling override, and refusals naming the parameter.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

#include "support/test_util.hpp"

namespace fs = std::filesystem;
using boresight::testing::sourcePath;
using boresight::testing::writeMiniBusStepCase;

namespace {

constexpr double kStaticElasticity = 0.02;   // issue 17: -1 within 2 %
constexpr double kClearEffect = 0.3;         // |elasticity| of a loop gain on the error it rejects
constexpr double kNoEffect = 0.01;           // of the other axis's gain (coupling through the structure only)

}  // namespace

TEST(Sensitivity, QuasiStaticTiltHasElasticityMinusOneAndRanksFirst) {
    boresight::testing::TempDir dir;
    const fs::path out = dir.path() / "s";
    const auto r = boresight::testing::runCli({"sensitivity", writeMiniBusStepCase(dir).string(), "--param",
                                               "bs:drive[az]@torque_limit", "--param",
                                               "bs:compliance[bus_mount]@stiffness", "--step", "5%", "--out",
                                               out.string(), "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(boresight::testing::readText(out / "sensitivity.json"));
    ASSERT_EQ(j["rows"].size(), 2u);
    // Ranked: the mount stiffness first; the azimuth torque limit, never reached, changes nothing.
    EXPECT_EQ(j["rows"][0]["param"], "bs:compliance[bus_mount]@stiffness");
    EXPECT_NEAR(j["rows"][0]["elasticity"]["pe_xel"].get<double>(), -1.0, kStaticElasticity);
    EXPECT_NEAR(j["rows"][0]["elasticity"]["res_xel"].get<double>(), -1.0, kStaticElasticity);
    EXPECT_TRUE(j["rows"][0]["elasticity"]["pe_el"].is_null());   // no EL error at all: rounding noise
    EXPECT_EQ(j["rows"][1]["param"], "bs:drive[az]@torque_limit");
    for (const char* ch : {"pe_xel", "ctrl_xel", "res_xel"})
        EXPECT_EQ(j["rows"][1]["elasticity"][ch].get<double>(), 0.0) << ch;
    EXPECT_EQ(j["solver"], "modal");
    EXPECT_TRUE(fs::exists(out / "sensitivity.md"));
    EXPECT_TRUE(fs::exists(out / "sensitivity.png"));
    EXPECT_NE(r.out.find("bs:compliance[bus_mount]@stiffness"), std::string::npos);
}

TEST(Sensitivity, ScalingOverrideScalesEveryNumber) {
    // PATH*=FACTOR scales each number of the attribute: the same model as
    // the plain override with the numbers doubled by hand.
    boresight::testing::TempDir dir;
    const std::string model = sourcePath("models/mini/mini.urdf");
    auto modes = [&](const std::string& set, const std::string& name) {
        const auto r = boresight::testing::runCli(
            {"modes", model, "--count", "0", "--set", set, "--json", (dir.path() / name).string()});
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return nlohmann::json::parse(boresight::testing::readText(dir.path() / name))["modes"];
    };
    const nlohmann::json scaled = modes("bs:compliance[bus_mount]@stiffness*=2", "a.json");
    const nlohmann::json plain = modes("bs:compliance[bus_mount]@stiffness=1e9 6e8 6e8 4e9 2e9 2e9", "b.json");
    ASSERT_EQ(scaled.size(), plain.size());
    for (std::size_t i = 0; i < scaled.size(); ++i)
        EXPECT_EQ(scaled[i]["frequency_hz"].get<double>(), plain[i]["frequency_hz"].get<double>()) << i;
    const nlohmann::json base = modes("bs:compliance[bus_mount]@stiffness*=1", "c.json");
    bool moved = false;   // and it is a change: some mode moves with the mount
    for (std::size_t i = 0; i < base.size() && i < scaled.size(); ++i)
        moved = moved || base[i]["frequency_hz"].get<double>() != scaled[i]["frequency_hz"].get<double>();
    EXPECT_TRUE(moved);
    const auto r = boresight::testing::runCli({"modes", model, "--set", "link[bus]@name*=2"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("not a number to scale"), std::string::npos) << r.err;
}

TEST(Sensitivity, RefusesPathsThatMatchNothingNamingThem) {
    boresight::testing::TempDir dir;
    const fs::path c = writeMiniBusStepCase(dir);
    struct Bad {
        std::vector<std::string> extra;
        std::string expect;
    };
    const std::vector<Bad> bad = {{{"--param", "bs:beam[nope_*]/section@iz"}, "bs:beam[nope_*]/section@iz"},
                                  {{"--param", "bs:compliance[bus_mount]@stiffness=3"}, "without a value"},
                                  {{"--param", "bs:compliance[bus_mount]@nothing"}, "no attribute 'nothing'"},
                                  {{"--param", "bs:compliance[bus_mount]@stiffness", "--step", "150%"}, "--step"},
                                  {{"--param", "bs:compliance[bus_mount]@stiffness", "--solver", "fast"}, "--solver"},
                                  {{"--param", "control:axes.el.position.kq"}, "axes.el.position.kq"},
                                  {{"--param", "control:axes.el.position.kp=3"}, "without a value"},
                                  {{"--param", "control:axes..kp"}, "empty part"}};
    for (const Bad& b : bad) {
        std::vector<std::string> args = {"sensitivity", c.string(), "--out", (dir.path() / "never").string(), "--quiet"};
        args.insert(args.end(), b.extra.begin(), b.extra.end());
        const auto r = boresight::testing::runCli(args);
        EXPECT_EQ(r.exitCode, 2) << b.expect << ": " << r.err;
        EXPECT_NE(r.err.find(b.expect), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(dir.path() / "never" / "sensitivity.json"));
    }
}

namespace {

/// The mini model at EL 40 with a torque step about the elevation axis on
/// the elevation structure: the EL drive takes it, and the EL velocity loop
/// turns it back; the AZ loop does not see it.
fs::path writeMiniElTorqueCase(const boresight::testing::TempDir& dir) {
    return dir.write("el-torque.yaml", "name: mini-el-torque\nmodel: " + sourcePath("models/mini/mini.urdf") +
                                           "\npose: {azimuth_deg: 0, elevation_deg: 40}\nduration_s: 6\n"
                                           "settling_s: 0.5\noutput: {frames_hz: 0}\n"
                                           "excitation:\n"
                                           "  - {type: torque_step, link: el_structure, axis: [0, -1, 0], "
                                           "torque_nm: 5000, time_s: 2}\n");
}

}  // namespace

TEST(Sensitivity, AStifferVelocityLoopLowersTheControlErrorOfItsAxisOnly) {
    // A campaign of one worker: every run in one process, so a model cache
    // that kept the first controller file for all of them would give
    // elasticity 0 here.
    boresight::testing::TempDir dir;
    const fs::path out = dir.path() / "s";
    const auto r = boresight::testing::runCli({"sensitivity", writeMiniElTorqueCase(dir).string(), "--param",
                                               "control:axes.az.velocity.kp", "--param",
                                               "control:axes.el.velocity.kp", "--workers", "1", "--out",
                                               out.string(), "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(boresight::testing::readText(out / "sensitivity.json"));
    ASSERT_EQ(j["rows"].size(), 2u);
    EXPECT_EQ(j["rows"][0]["param"], "control:axes.el.velocity.kp");
    const double el = j["rows"][0]["elasticity"]["ctrl_el"].get<double>();
    EXPECT_LT(el, -kClearEffect) << r.out;
    EXPECT_EQ(j["rows"][1]["param"], "control:axes.az.velocity.kp");
    EXPECT_LT(std::abs(j["rows"][1]["elasticity"]["ctrl_el"].get<double>()), kNoEffect) << r.out;
}

TEST(Sensitivity, ACasesControlOverridesAreCheckedBeforeItRuns) {
    boresight::testing::TempDir dir;
    const std::string base = boresight::testing::readText(writeMiniBusStepCase(dir));
    struct Bad {
        std::string override, expect;
    };
    for (const Bad& b : {Bad{"axes.el.position.kp=abc", "'abc' is not a (finite, decimal) number"},
                         Bad{"axes.el.positon.kp*=2", "matches nothing in the controller file"}}) {
        const fs::path c = dir.write("bad.yaml", base + "control_overrides: [\"" + b.override + "\"]\n");
        const auto r = boresight::testing::runCli({"run", c.string(), "--out", (dir.path() / "run").string()});
        EXPECT_EQ(r.exitCode, 2) << r.err;
        EXPECT_NE(r.err.find("bad.yaml: control_overrides"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(b.override), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(b.expect), std::string::npos) << r.err;
    }
}
