// Pointing gain of a mode (`boresight modes` columns XEL/EL "/mm): a mode that
// is a rigid rocking of M1 on a soft support turns the line of sight by twice
// its rotation, so its gain is 2 / (lever arm of the largest displacement).
#include <gtest/gtest.h>

#include <cmath>

#include "src/common/units.hpp"
#include "src/linear/modes.hpp"
#include "src/linear/modes_io.hpp"
#include "src/model/builder.hpp"
#include "src/model/parser.hpp"

namespace boresight::linear {
namespace {

// M1 on a link whose support is soft only in rotation about y; the link's
// mass centre sits 2 m from the support, so the RMS displacement of its
// material is theta sqrt(L^2 + I_c / m) for a rocking angle theta.
// Everything else is heavy and stiff.
constexpr double kLever = 2.0, kMass = 100, kInertia = 1;
constexpr double kGainTol = 2e-3;  // relative: the rest of the structure moves a little in that mode

const char* kModel = R"(<robot name="rocker" xmlns:bs="https://boresight.dev/urdf">
  <link name="site"/>
  <link name="az_structure"><inertial><mass value="1e6"/><inertia ixx="1e8" iyy="1e8" izz="1e8" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="el_structure"><inertial><mass value="1e6"/><inertia ixx="1e8" iyy="1e8" izz="1e8" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="m1"><inertial><origin xyz="0 0 2"/><mass value="100"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="az" type="continuous"><parent link="site"/><child link="az_structure"/><axis xyz="0 0 1"/></joint>
  <joint name="el" type="continuous"><parent link="az_structure"/><child link="el_structure"/><origin xyz="0 0 5"/><axis xyz="0 -1 0"/></joint>
  <joint name="m1_support" type="fixed"><parent link="el_structure"/><child link="m1"/></joint>
  <bs:compliance joint="m1_support" stiffness="1e13 1e13 1e13 1e14 1e5 1e14"/>
  <bs:drive joint="az" axis="az" motor_inertia="1e3" stiffness="1e14"/>
  <bs:drive joint="el" axis="el" motor_inertia="1e3" stiffness="1e14"/>
  <bs:optics spacing="3">
    <m1 link="m1" focal_length="4" diameter="4"><origin rpy="0 1.5707963267948966 0"/></m1>
    <m2 link="el_structure" diameter="0.5"><origin xyz="3 0 0" rpy="0 -1.5707963267948966 0"/></m2>
    <receiver link="el_structure"><origin xyz="-1 0 0"/></receiver>
  </bs:optics>
</robot>)";

TEST(ModePointingGain, RigidM1RockingTurnsTheLineOfSightByTwiceItsRotation) {
    const model::ModelSpec spec = model::loadModelSpecFromString(kModel, "rocker", ".");
    const auto sys = model::buildSystem(spec);
    ModalOptions opt;
    opt.pose.elevation = units::degToRad(45);
    ModalResult r = computeModes(*sys, opt);
    addPointingGains(*sys, r, opt.pose);
    ASSERT_FALSE(r.modes.empty());
    const Mode& rocking = r.modes.front();  // by far the softest
    ASSERT_EQ(rocking.dominantPart, "m1");
    std::string where;
    EXPECT_GT(largestPointDisplacement(*sys, r.equilibrium.state, rocking.shape, &where), 0);
    EXPECT_EQ(where, "m1");
    ASSERT_TRUE(rocking.hasPointingGain);
    // Rotation theta about the support's y (the elevation axis direction):
    // the LOS turns by 2 theta in elevation.
    const double gain = std::hypot(rocking.pointingGainXel, rocking.pointingGainEl);
    const double expected = 2.0 / std::sqrt(kLever * kLever + kInertia / kMass);
    EXPECT_NEAR(gain, expected, kGainTol * expected);
    EXPECT_LT(std::abs(rocking.pointingGainXel), 1e-6 * gain);
    // The JSON view carries arcsec per mm.
    const nlohmann::json j = modesToJson(r, opt, 1);
    EXPECT_NEAR(std::hypot(j["modes"][0]["pointing_arcsec_per_mm"]["xel"].get<double>(),
                           j["modes"][0]["pointing_arcsec_per_mm"]["el"].get<double>()),
                units::radToArcsec(gain) * 1e-3, 1e-9);
    EXPECT_NE(modesTable(r, 3).find("EL \"/mm"), std::string::npos);
}

}  // namespace
}  // namespace boresight::linear
