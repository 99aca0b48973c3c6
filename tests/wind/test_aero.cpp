// Aerodynamic loads: forces from the coefficient tables in a steady uniform
// wind, aerodynamic damping against linear theory, wind on the reference
// telescope growing with the square of the speed.
#include <gtest/gtest.h>

#include <cmath>

#include "controllers/control_config.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/model/builder.hpp"
#include "src/model/parser.hpp"
#include "src/sim/run_case.hpp"
#include "support/test_util.hpp"
#include "wind/aero.hpp"
#include "wind/wind_case.hpp"

namespace boresight::wind {
namespace {

constexpr double kRho = 0.74;

const char* kBodies = R"(<robot name="aero" xmlns:bs="https://boresight.dev/urdf">
  <link name="ground_block"><inertial><mass value="10"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="mast"><inertial><mass value="10"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="weld" type="fixed"><parent link="ground_block"/><child link="mast"/><origin xyz="0 0 20"/></joint>
  <bs:beam name="strut" parent="ground_block" segments="2">
    <line start="0 0 0" end="0 3 4"/>
    <section area="0.01" iy="1e-5" iz="1e-5" j="2e-5"/><material young="2e11" shear="8e10" density="7850"/>
  </bs:beam>
  <bs:aero link="ground_block" model="bluff" area="12" length="3"><origin xyz="0 0 1" rpy="0 0 0.5"/>
    <coefficients angle_deg="0 90 180 270 360" cx="-1.0 0.2 1.1 0.2 -1.0" cy="0 -0.9 0 0.9 0" cz="0.1 0.1 0.1 0.1 0.1"
                  cmx="0 0 0 0 0" cmy="0 0 0 0 0" cmz="0.05 0 -0.05 0 0.05"/></bs:aero>
  <bs:aero link="mast" model="dish" area="50" length="8"><origin rpy="0 -0.3 0"/>
    <coefficients angle_deg="0 90 180" cx="-1.4 0.1 1.2" cn="0 0.4 0" cm="0 0.1 0"/></bs:aero>
  <bs:aero link="mast" model="drag" area="2" cd="1.2"/>
  <bs:aero beam="strut" model="member" width="0.3" cd="1.1"/>
</robot>)";

TEST(Aero, SteadyWindGivesTheTableForces) {
    model::ModelSpec spec = model::loadModelSpecFromString(kBodies, "aero", ".");
    const SimTK::Vec3 wind(7.0, -3.0, 0.0);
    const double U = wind.norm(), q = 0.5 * kRho * U * U;
    const SimTK::Vec3 e = wind / U;
    // One element at a time, against a hand calculation.
    for (std::size_t k = 0; k < spec.aero.size(); ++k) {
        model::ModelSpec one = spec;
        one.aero = {spec.aero[k]};
        auto sys = model::buildSystem(one);
        AeroSettings as;
        as.airDensity = kRho;
        AeroForce f(*sys, std::make_shared<UniformWind>(wind), as);
        SimTK::State s = sys->defaultState();
        sys->system.realize(s, SimTK::Stage::Velocity);
        const SimTK::Vec3 F = f.totalForce(s);
        SimTK::Vec3 expected(0);
        const model::AeroSpec& a = spec.aero[k];
        if (a.kind == model::AeroKind::Bluff) {
            // Aero frame rotated 0.5 rad about z: wind from beta in that frame.
            const double yaw = 0.5;
            const SimTK::Vec3 eA(std::cos(yaw) * e[0] + std::sin(yaw) * e[1], -std::sin(yaw) * e[0] + std::cos(yaw) * e[1], 0);
            double beta = std::atan2(-eA[1], -eA[0]);
            if (beta < 0) beta += 2 * M_PI;
            const double deg = beta * 180 / M_PI;
            auto lin = [&](const std::vector<double>& v) {
                const int i = static_cast<int>(deg / 90);
                const double t = (deg - 90 * i) / 90;
                return v[i] + t * (v[i + 1] - v[i]);
            };
            const SimTK::Vec3 FA(lin({-1.0, 0.2, 1.1, 0.2, -1.0}), lin({0, -0.9, 0, 0.9, 0}), 0.1);
            expected = q * 12 * SimTK::Vec3(std::cos(yaw) * FA[0] - std::sin(yaw) * FA[1],
                                            std::sin(yaw) * FA[0] + std::cos(yaw) * FA[1], FA[2]);
        } else if (a.kind == model::AeroKind::Dish) {
            // Dish axis: x rotated by -0.3 rad about y.
            const SimTK::Vec3 x(std::cos(-0.3), 0, -std::sin(-0.3));
            const double theta = std::acos(-(~e * x));
            const double deg = theta * 180 / M_PI;
            const double t = deg < 90 ? deg / 90 : (deg - 90) / 90;
            const double cx = deg < 90 ? -1.4 + t * (0.1 + 1.4) : 0.1 + t * (1.2 - 0.1);
            const double cn = deg < 90 ? t * 0.4 : 0.4 * (1 - t);
            SimTK::Vec3 n = e - (~e * x) * x;
            n = n / n.norm();
            expected = q * 50 * (cx * x + cn * n);
        } else if (a.kind == model::AeroKind::Drag) {
            expected = q * 2 * 1.2 * e;
        } else {
            // Member: strut of length 5 along (0, 3, 4)/5, cross-flow component of the wind.
            const SimTK::Vec3 t(0, 0.6, 0.8);
            const SimTK::Vec3 vn = wind - (~wind * t) * t;
            expected = 0.5 * kRho * 1.1 * 0.3 * 5.0 * vn.norm() * vn;
        }
        EXPECT_NEAR((F - expected).norm(), 0, 1e-9 * expected.norm()) << "element " << k;
    }
}

TEST(Aero, AerodynamicDampingMatchesLinearTheory) {
    // A 2 t block on a spring along the wind (x), everything else stiff, no
    // structural damping, in a steady 12 m/s wind. Linearised drag gives a
    // viscous damper c = rho Cd A U, so zeta = c / (2 m w).
    const double m = 2000, k = 4.0e5, A = 6.0, Cd = 1.2, U = 12.0;
    const std::string xml = R"(<robot name="osc" xmlns:bs="https://boresight.dev/urdf">
  <link name="base"/>
  <link name="block"><inertial><mass value="2000"/><inertia ixx="500" iyy="500" izz="500" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="spring" type="fixed"><parent link="base"/><child link="block"/><origin xyz="0 0 10"/></joint>
  <bs:compliance joint="spring" stiffness="4e5 1e9 1e9 1e10 1e10 1e10"/>
  <bs:aero link="block" model="drag" area="6" cd="1.2"/>
</robot>)";
    model::ModelSpec spec = model::loadModelSpecFromString(xml, "osc", ".");
    AeroSettings as;
    as.airDensity = kRho;
    model::BuildOptions bo;
    bo.gravity = false;
    bo.extensions.push_back([&](model::BuiltSystem& bs) {
        SimTK::Force::Custom(bs.forces, new AeroForce(bs, std::make_shared<UniformWind>(SimTK::Vec3(U, 0, 0)), as));
    });
    auto sys = model::buildSystem(spec, bo);
    SimTK::State s = sys->defaultState();
    const double drag = 0.5 * kRho * U * U * Cd * A;
    const SimTK::MobilizedBody& b = sys->linkBody("block");
    b.setOneQ(s, 3, drag / k + 0.01);  // 1 cm from the steady deflection (tx is q[3])
    SimTK::RungeKuttaMersonIntegrator integ(sys->system);
    integ.setAccuracy(1e-9);
    SimTK::TimeStepper ts(sys->system, integ);
    ts.initialize(s);
    const double w = std::sqrt(k / m);
    std::vector<double> peaks, peakT;
    double prev2 = 0, prev = 0;
    for (int i = 1; i <= 60000 && peaks.size() < 8; ++i) {
        ts.stepTo(i * 2e-4);
        const double x = b.getOneQ(integ.getState(), 3) - drag / k;
        if (i > 2 && prev > prev2 && prev > x && prev > 0) {
            peaks.push_back(prev);
            peakT.push_back(integ.getTime());
        }
        prev2 = prev;
        prev = x;
    }
    ASSERT_GE(peaks.size(), 6u);
    const double cycles = peaks.size() - 1;
    const double delta = std::log(peaks.front() / peaks.back()) / cycles;  // logarithmic decrement
    const double zetaSim = delta / std::sqrt(4 * M_PI * M_PI + delta * delta);
    const double zetaTheory = kRho * Cd * A * U / (2 * m * w);
    EXPECT_NEAR(zetaSim / zetaTheory, 1.0, 0.02) << "zeta " << zetaSim << " vs " << zetaTheory;
    // Without the relative velocity there is no damping.
}

TEST(WindCase, BadSectionsNameTheKey) {
    const char* sections[][2] = {
        {"source: breeze\n", "source must be 'synthetic' or 'file'"},
        {"source: synthetic\nspeed_ms: -3\n", "speed_ms"},
        {"source: synthetic\nspeed_ms: 5\nfiles: [a.dat]\n", "applies to source: file"},
        {"source: synthetic\nspeed_ms: 5\nspectrum: pink\n", "spectrum"},
        {"source: synthetic\nspeed_ms: 5\ngustiness: 2\n", "unknown key 'gustiness'"},
    };
    for (const auto& s : sections) {
        YamlNode n = YamlNode::loadString(std::string("wind:\n") + [&] {
            std::string t = s[0], out;
            for (std::size_t i = 0; i < t.size(); ++i) {
                if (i == 0 || t[i - 1] == '\n') out += "  ";
                out += t[i];
            }
            return out;
        }(), "case.yaml");
        try {
            makeWindCase(n.at("wind"), 0.0, 10.0, 1, ".");
            FAIL() << "expected an error: " << s[1];
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("case.yaml"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(s[1]), std::string::npos) << e.what();
        }
    }
}

TEST(WindCase, MeasuredBlockOfTheShippedFilesByClass) {
    YamlNode n = YamlNode::loadString("wind:\n  source: file\n  files: [" + testing::sourcePath("data/wind/TOA5_6843.ts_Above_2012_06_07_1245.dat") +
                                          ", " + testing::sourcePath("data/wind/TOA5_6843.ts_Above_2012_06_07_1300.dat") +
                                          "]\n  block_s: 300\n  class_ms: 2.2\n  angle_of_attack_deg: 90\n",
                                      "case.yaml");
    WindCase wc = makeWindCase(n.at("wind"), 0.3, 60.0, 1, ".");
    EXPECT_GT(wc.rmsSpeedMs, 2.0);
    EXPECT_LT(wc.rmsSpeedMs, 3.0);
    // The mean wind comes from azimuth 0.3 + 90 deg: it moves towards the opposite direction.
    const double from = 0.3 + M_PI / 2;
    EXPECT_NEAR(~wc.meanDirection * SimTK::Vec3(-std::cos(from), -std::sin(from), 0), 1.0, 1e-12);
    YamlNode bad = YamlNode::loadString("wind:\n  source: file\n  files: [" +
                                            testing::sourcePath("data/wind/TOA5_6843.ts_Above_2012_06_07_1245.dat") +
                                            "]\n  block_s: 300\n  class_ms: 9\n",
                                        "case.yaml");
    EXPECT_THROW(makeWindCase(bad.at("wind"), 0.0, 60.0, 1, "."), InputError);
}

TEST(WindCase, BlockIndexAndLengthAreChecked) {
    const std::string file = testing::sourcePath("data/wind/TOA5_6843.ts_Above_2012_06_07_1245.dat");
    auto section = [&](const std::string& block) {
        return YamlNode::loadString("wind:\n  source: file\n  files: [" + file + "]\n  block_s: 300\n  block: " +
                                        block + "\n",
                                    "case.yaml");
    };
    // A 300 s block (6000 samples at 20 Hz) drives a run of exactly 300 s.
    EXPECT_NO_THROW(makeWindCase(section("0").at("wind"), 0.0, 300.0, 1, "."));
    EXPECT_THROW(makeWindCase(section("0").at("wind"), 0.0, 300.1, 1, "."), InputError);
    for (const char* b : {"-1", "3", "99"}) {
        try {
            makeWindCase(section(b).at("wind"), 0.0, 10.0, 1, ".");
            FAIL() << "block " << b << " accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("wind.block"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
        }
    }
}

TEST(WindOnTheReferenceModel, DynamicPointingErrorGrowsWithTheSquareOfTheSpeed) {
    // Same seed: the synthetic series have the same random phases, so the
    // wind scales with the speed and the loads with its square (up to the
    // speed dependence of the spectrum and the aerodynamic damping).
    testing::TempDir dir;
    std::vector<double> pe;
    for (double speed : {4.0, 8.0, 16.0}) {
        const std::string path =
            dir.write("w.yaml", "name: w\nmodel: " + testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf") +
                                    "\npose: {azimuth_deg: 0, elevation_deg: 20}\nduration_s: 40\nsettling_s: 10\n"
                                    "output: {frames_hz: 0}\nwind: {source: synthetic, speed_ms: " +
                                    std::to_string(speed) + ", angle_of_attack_deg: 0, ramp_s: 5}\n")
                .string();
        sim::CaseRun r = sim::runCase(sim::loadCase(path));
        ASSERT_TRUE(r.result.ok()) << r.result.error;
        pe.push_back(std::hypot(r.result.total.xel.dynamic, r.result.total.el.dynamic));
    }
    const double r1 = pe[1] / pe[0], r2 = pe[2] / pe[1];
    EXPECT_GT(r1, 2.8) << "doubling the speed: " << r1;
    EXPECT_LT(r1, 5.5) << r1;
    EXPECT_GT(r2, 2.8) << r2;
    EXPECT_LT(r2, 5.5) << r2;
}

}  // namespace
}  // namespace boresight::wind
