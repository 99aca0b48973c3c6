// <bs:balance>: the counterweight mass from the first moment of what the axis
// carries (links, beams, superelements), against hand-computed values; the
// reference model keeps its generator's counterweight and stays balanced
// (zero holding torque) after a mass edit; property cards; bad elements.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "src/common/error.hpp"
#include "src/linear/mechanics.hpp"
#include "src/model/builder.hpp"
#include "src/model/parser.hpp"
#include "support/test_util.hpp"

namespace boresight::model {
namespace {

constexpr double kMassTol = 1e-9;  // relative: the balance is a closed form
constexpr double kSagTorqueShare = 1e-4;  // holding torque left by the gravity sag, of the unbalanced torque
constexpr double kSagTorqueReference = 2e4;  // N m: the reference model's sag torque (1 % of the 10 t edit's)

// el_structure: 1000 kg at x = 2 m from the elevation axis; a 2 m beam along x
// from the axis (rho A L = 7850 x 0.01 x 2 = 157 kg at x = 1 m); the
// counterweight link 4 m behind the axis (its own mass centre at its origin).
std::string model(const std::string& balance, const std::string& cwOrigin = "-4 0 0",
                  const std::string& extra = "") {
    return R"(<robot name="bal" xmlns:bs="https://boresight.dev/urdf">
  <link name="site"/>
  <link name="az_structure"><inertial><mass value="1e4"/><inertia ixx="1e4" iyy="1e4" izz="1e4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="el_structure"><inertial><origin xyz="2 0 0"/><mass value="1000"/><inertia ixx="100" iyy="100" izz="100" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="counterweight"><inertial><mass value="10"/><inertia ixx="2" iyy="4" izz="6" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="az" type="continuous"><parent link="site"/><child link="az_structure"/><axis xyz="0 0 1"/></joint>
  <joint name="el" type="continuous"><parent link="az_structure"/><child link="el_structure"/><origin xyz="0 0 5"/><axis xyz="0 -1 0"/></joint>
  <joint name="cw" type="fixed"><parent link="el_structure"/><child link="counterweight"/><origin xyz=")" +
           cwOrigin + R"("/></joint>
  <bs:drive joint="az" axis="az" motor_inertia="10" stiffness="1e9"/>
  <bs:drive joint="el" axis="el" motor_inertia="10" stiffness="1e9"/>
  <bs:material name="steel" young="2.1e11" shear="8.1e10" density="7850"/>
  <bs:section name="bar" area="0.01" iy="1e-5" iz="1e-5" j="2e-5"/>
  <bs:beam name="arm" parent="el_structure" section="bar" material="steel"><line start="0 0 0" end="2 0 0"/></bs:beam>
)" + balance + extra + "</robot>\n";
}

TEST(Balance, CounterweightMassCancelsTheFirstMomentOfLinksAndBeams) {
    const ModelSpec spec = loadModelSpecFromString(model("<bs:balance link=\"counterweight\" axis=\"el\"/>"), "bal", ".");
    ASSERT_EQ(spec.balances.size(), 1u);
    const double beam = 7850 * 0.01 * 2;
    const double expected = (1000 * 2 + beam * 1) / 4;
    EXPECT_NEAR(spec.balances[0].mass, expected, kMassTol * expected);
    EXPECT_NEAR(spec.balances[0].fileMass, 10, 0);
    EXPECT_NEAR(spec.balances[0].residualOffset, 0, 1e-12);
    EXPECT_NEAR(spec.balances[0].carriedMass, 1000 + beam + expected, kMassTol * expected);
    const LinkSpec* cw = spec.findLink("counterweight");
    EXPECT_NEAR(cw->mass, expected, kMassTol * expected);
    EXPECT_NEAR(cw->I_C_L(1, 1), 4 * expected / 10, kMassTol * expected);  // inertia scaled with the mass
    // Physics: no holding torque at any elevation, but for the sag (gravity
    // bends the arm and moves mass centres: 1e-5 of the unbalanced torque).
    const auto sys = buildSystem(spec);
    for (double el : {0.3, 1.2}) {
        const linear::Equilibrium eq = linear::findEquilibrium(*sys, {0.0, el});
        EXPECT_LT(std::abs(eq.holdingTorqueEl), kSagTorqueShare * 1000 * 9.81 * 2) << "EL " << el;
    }
}

TEST(Balance, CounterweightOffTheLineByMassAloneLeavesTheLeastSquaresResidual) {
    // Counterweight 4 m behind and 1 m above the axis: m minimises |S + m r|
    // with S = (2157, 0) (x, z) and r = (-4, 1): m = 4 S / 17; the residual
    // offset is |S + m r| / (total mass).
    const ModelSpec spec = loadModelSpecFromString(
        model("<bs:balance link=\"counterweight\" axis=\"el\" adjust=\"mass\"/>", "-4 0 1"), "bal", ".");
    const double S = 1000 * 2 + 7850 * 0.01 * 2, m = 4 * S / 17;
    EXPECT_NEAR(spec.balances[0].mass, m, kMassTol * m);
    const double rx = S - 4 * m, rz = m;
    EXPECT_NEAR(spec.balances[0].residualOffset, std::hypot(rx, rz) / (1000 + 157 + m), 1e-9);
    EXPECT_EQ(spec.balances[0].shift_L, SimTK::Vec3(0));
}

TEST(Balance, CounterweightOffTheLineWithItsPositionIsExact) {
    // The default adjust="mass_and_position": the same mass along the arm, and
    // the mass centre moves across it (in the x-z plane, perpendicular to
    // r = (-4, 1)) until the rest is cancelled: S + m (r + delta d) = 0.
    const ModelSpec spec =
        loadModelSpecFromString(model("<bs:balance link=\"counterweight\" axis=\"el\"/>", "-4 0 1"), "bal", ".");
    const double S = 1000 * 2 + 7850 * 0.01 * 2, m = 4 * S / 17;
    EXPECT_NEAR(spec.balances[0].mass, m, kMassTol * m);
    EXPECT_LT(spec.balances[0].residualOffset, 1e-12);
    const SimTK::Vec3 c = SimTK::Vec3(-4, 0, 1) + spec.balances[0].shift_L;  // link axes = el_structure axes here
    EXPECT_NEAR(m * c[0] + S, 0, kMassTol * S);
    EXPECT_NEAR(m * c[2], 0, kMassTol * S);
    EXPECT_NEAR(spec.findLink("counterweight")->p_LC[2], -1, 1e-12);  // moved onto the arm's line
    const auto sys = buildSystem(spec);
    const linear::Equilibrium eq = linear::findEquilibrium(*sys, {0.0, 0.7});
    EXPECT_LT(std::abs(eq.holdingTorqueEl), kSagTorqueShare * S * 9.81);
}

TEST(Balance, ReferenceModelKeepsItsCounterweightAndStaysBalancedAfterAnEdit) {
    const std::string file = testing::sourcePath("models/atlast50/atlast50.urdf");
    const ModelSpec spec = loadModelSpec(file);
    ASSERT_EQ(spec.balances.size(), 1u);
    // The generator's value (scripts/gen_atlast50.py, balanced in closed form) as written, 6 digits.
    EXPECT_NEAR(spec.balances[0].mass, spec.balances[0].fileMass, 1e-5 * spec.balances[0].fileMass);
    EXPECT_LT(spec.balances[0].residualOffset, 1e-6);
    // A 10 t heavier M2 unit: the balance follows, the elevation drive holds no gravity torque.
    ParseOptions opt;
    opt.overrides.push_back(parseOverride("link[m2_unit]/inertial/mass@value=4e4", "test"));
    const ModelSpec heavy = loadModelSpec(file, opt);
    EXPECT_GT(heavy.balances[0].mass, spec.balances[0].mass + 1e4);  // M2 is farther out than the counterweight
    const auto sys = buildSystem(heavy);
    EXPECT_LT(heavy.balances[0].residualOffset, 1e-9);
    const auto base = buildSystem(spec);
    for (double el : {0.5, 1.3}) {
        const double edited = linear::findEquilibrium(*sys, {0.0, el}).holdingTorqueEl;
        const double original = linear::findEquilibrium(*base, {0.0, el}).holdingTorqueEl;
        std::cout << "EL " << el << " rad: holding torque " << original << " N m as delivered, " << edited
                  << " N m with a 10 t heavier M2 unit, balanced\n";
        // Balanced in the undeformed configuration; the gravity sag (mm of the
        // BUS mount, the legs, the bearings) moves the mass centres of 1.8e6 kg
        // and leaves ~1e4 N m, as in the delivered model. Unbalanced, the edit
        // alone would leave 10 t x g x ~19 m = 1.9e6 N m.
        EXPECT_LT(std::abs(edited), kSagTorqueReference) << "EL " << el;
        EXPECT_LT(std::abs(original), kSagTorqueReference) << "EL " << el;
    }
}

TEST(Balance, PropertyCardOverridesChangeOneBeamOrEveryUser) {
    const std::string xml = model("", "-4 0 0",
                                  "  <bs:beam name=\"arm2\" parent=\"el_structure\" section=\"bar\" material=\"steel\">"
                                  "<line start=\"0 0 1\" end=\"2 0 1\"/></bs:beam>\n");
    ParseOptions one;
    one.overrides.push_back(parseOverride("bs:beam[arm]/section@iz=3e-5", "test"));
    const ModelSpec a = loadModelSpecFromString(xml, "bal", ".", one);
    EXPECT_EQ(a.beams[0].section.iz, 3e-5);
    EXPECT_EQ(a.beams[1].section.iz, 1e-5);  // the other user of the card is untouched
    EXPECT_EQ(a.beams[0].section.area, 0.01);  // the copy keeps the card's other values
    ParseOptions card;
    card.overrides.push_back(parseOverride("bs:section[bar]@iz=3e-5", "test"));
    const ModelSpec b = loadModelSpecFromString(xml, "bal", ".", card);
    EXPECT_EQ(b.beams[0].section.iz, 3e-5);
    EXPECT_EQ(b.beams[1].section.iz, 3e-5);
}

void expectError(const std::string& xml, const std::string& fragment) {
    try {
        loadModelSpecFromString(xml, "bal", ".");
        ADD_FAILURE() << "no error; expected: " << fragment;
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

TEST(Balance, BadBalancesAndCardsAreRefused) {
    expectError(model("<bs:balance link=\"az_structure\" axis=\"el\"/>"), "is not carried by joint 'el'");
    expectError(model("<bs:balance link=\"counterweight\" axis=\"tilt\"/>"), "no drive for axis 'tilt'");
    expectError(model("<bs:balance link=\"nothing\" axis=\"el\"/>"), "unknown link 'nothing'");
    expectError(model("<bs:balance link=\"counterweight\" axis=\"el\"/>", "4 0 0"), "on the same side of the axis");
    expectError(model("<bs:balance link=\"counterweight\" axis=\"el\"/>", "0 0 0"), "is on the axis of joint 'el'");
    expectError(model("<bs:balance link=\"counterweight\" axis=\"el\"/><bs:balance link=\"counterweight\" axis=\"el\"/>"),
                "second <bs:balance> for axis 'el'");
    std::string unknownCard = model("");
    unknownCard.replace(unknownCard.find("section=\"bar\""), 13, "section=\"rod\"");
    expectError(unknownCard, "no <bs:section name=\"rod\"> in the model (known: bar)");
    std::string both = model("");
    both.replace(both.find("<line start=\"0 0 0\""), 0, "<section area=\"1\" iy=\"1\" iz=\"1\" j=\"1\"/>");
    expectError(both, "give one of them");
    expectError(model("", "-4 0 0", "<bs:section name=\"bar\" area=\"1\" iy=\"1\" iz=\"1\" j=\"1\"/>"),
                "duplicate <bs:section name=\"bar\">");
    std::string neither = model("");
    neither.replace(neither.find(" section=\"bar\""), 14, "");
    expectError(neither, "missing <section>");
}

}  // namespace
}  // namespace boresight::model
