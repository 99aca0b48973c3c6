// A superelement in the time domain: a flexible 8 m dish (a Craig-Bampton
// superelement of ribs and hoops, 12 modes) on an elevation structure
// lighter than itself, under the servo loops with command steps, a command
// sine and a torque step, run by both solvers (`boresight verify`). The
// nonlinear run integrates the chain realisation of the superelement
// (docs/model-format.md, "How a superelement becomes bodies"); the modal
// solver uses the linear model at the pose: the two must agree.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include "support/test_util.hpp"

namespace boresight {
namespace {

constexpr double kPeTol = 0.005;        // dynamic PE and control, relative (measured: <= 0.07 %)
constexpr double kResidualTol = 0.02;   // dynamic residual, relative (measured: <= 0.4 %)

/// The dish of tests/pointing/test_deformed_m1.cpp (f1 = 4 m, D = 8 m, 8 ribs,
/// 4 rings, 7.5 t) on an elevation structure of 5 t, with drives and optics.
std::string dishModel() {
    const double kF1 = 4.0, kDiameter = 8.0;
    const int kRibs = 8, kRings = 4;
    std::ostringstream ss;
    ss.precision(17);
    ss << R"(<robot name="dish" xmlns:bs="https://boresight.dev/urdf">
  <link name="site"/>
  <link name="az_structure"><inertial><mass value="1e5"/><inertia ixx="1e6" iyy="1e6" izz="1e6" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="el_structure"><inertial><mass value="5e3"/><inertia ixx="5e4" iyy="5e4" izz="5e4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="az" type="continuous"><parent link="site"/><child link="az_structure"/><axis xyz="0 0 1"/></joint>
  <joint name="el" type="continuous"><parent link="az_structure"/><child link="el_structure"/><origin xyz="0 0 5"/><axis xyz="0 -1 0"/></joint>
  <bs:drive joint="az" axis="az" motor_inertia="1e5" stiffness="1e11" torque_limit="1e8"/>
  <bs:drive joint="el" axis="el" motor_inertia="1e5" stiffness="1e11" torque_limit="1e8"/>
  <bs:superelement name="bus" link="el_structure">
    <origin rpy="0 1.5707963267948966 0"/>
    <interface node="hub"/>
    <modes count="12"/>
    <damping ratio="0.01"/>
    <node name="hub" xyz="0 0 -0.5"/>
)";
    for (int a = 0; a < kRibs; ++a)
        for (int k = 1; k <= kRings; ++k) {
            const double r = 0.5 * kDiameter * k / kRings, phi = 2 * M_PI * a / kRibs;
            ss << "    <node name=\"n" << a << "_" << k << "\" xyz=\"" << r * std::cos(phi) << " " << r * std::sin(phi)
               << " " << r * r / (4 * kF1) << "\"/>\n";
        }
    const std::string section =
        "<section area=\"0.01\" iy=\"4e-5\" iz=\"4e-5\" j=\"8e-5\"/><material young=\"2.1e11\" shear=\"8.1e10\" "
        "density=\"7850\"/>";
    for (int a = 0; a < kRibs; ++a)
        for (int k = 1; k <= kRings; ++k) {
            const std::string from = k == 1 ? std::string("hub") : "n" + std::to_string(a) + "_" + std::to_string(k - 1);
            ss << "    <beam name=\"rib" << a << "_" << k << "\" from=\"" << from << "\" to=\"n" << a << "_" << k << "\">"
               << section << "</beam>\n";
            ss << "    <beam name=\"hoop" << a << "_" << k << "\" from=\"n" << a << "_" << k << "\" to=\"n"
               << (a + 1) % kRibs << "_" << k << "\">" << section << "</beam>\n";
        }
    for (int a = 0; a < kRibs; ++a)
        for (int k = 1; k <= kRings; ++k)
            ss << "    <output name=\"m1_" << a << "_" << k << "\" node=\"n" << a << "_" << k << "\"/>\n";
    ss << R"(  </bs:superelement>
  <bs:optics spacing="3">
    <m1 link="el_structure" focal_length="4" diameter="8"><origin rpy="0 1.5707963267948966 0"/><surface superelement="bus" outputs="m1_*"/></m1>
    <m2 link="el_structure" diameter="1"><origin xyz="3 0 0" rpy="0 -1.5707963267948966 0"/></m2>
    <receiver link="el_structure"><origin xyz="-1 0 0"/></receiver>
  </bs:optics>
</robot>
)";
    return ss.str();
}

const char* const kControl = R"(sample_rate_hz: 200
axes:
  az:
    position: {kp: 1.5, ki: 0.3}
    velocity: {kp: 1.0e7, ki: 1.0}
    drive: {lag_s: 0.003, delay_s: 0.001}
  el:
    position: {kp: 1.5, ki: 0.3}
    velocity: {kp: 5.0e6, ki: 1.0}
    drive: {lag_s: 0.003, delay_s: 0.001}
)";

const char* const kCase = R"(name: dish-steps
model: dish.urdf
type: tracking
pose: {azimuth_deg: 0, elevation_deg: 45}
duration_s: 20
settling_s: 0.5
modal: {cutoff_hz: 1000}
excitation:
  - {type: command_step, axis: el, amplitude_arcsec: 10, time_s: 1}
  - {type: command_sine, axis: az, amplitude_arcsec: 5, frequency_hz: 0.7, start_s: 2}
  - {type: torque_step, link: el_structure, axis: [0, 0, 1], torque_nm: 2.0e4, time_s: 5}
)";

TEST(SuperelementRuns, NonlinearChainAgreesWithTheModalSolver) {
    testing::TempDir dir;
    dir.write("dish.urdf", dishModel());
    dir.write("control.yaml", kControl);
    const auto casePath = dir.write("case.yaml", kCase);
    const testing::CliResult r = testing::runCli({"verify", casePath.string(), "--out", (dir / "v").string()});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    const nlohmann::json nl = nlohmann::json::parse(testing::readText(dir / "v" / "nonlinear" / "summary.json"));
    const nlohmann::json md = nlohmann::json::parse(testing::readText(dir / "v" / "modal" / "summary.json"));
    ASSERT_EQ(nl["status"], "ok");
    ASSERT_EQ(md["status"], "ok");
    for (const char* axis : {"xel", "el"}) {
        for (const char* what : {"pe_arcsec", "control_arcsec", "residual_arcsec"}) {
            const double a = nl[what][axis]["dynamic"].get<double>(), b = md[what][axis]["dynamic"].get<double>();
            std::cout << "[ measured ] " << what << " " << axis << " dynamic: nonlinear " << a << ", modal " << b << "\n";
            ASSERT_GT(a, 0) << what << " " << axis;
            const double tol = std::string(what) == "residual_arcsec" ? kResidualTol : kPeTol;
            EXPECT_NEAR(b / a, 1.0, tol) << what << " " << axis;
        }
    }
    // The dish deforms: the residual (structure between encoders and optics) is not zero.
    EXPECT_GT(nl["residual_arcsec"]["xel"]["dynamic"].get<double>(), 0.01);
}

}  // namespace
}  // namespace boresight
