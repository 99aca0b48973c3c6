// The 50 m reference model: the five published eigenfrequencies at EL 90 deg
// (locked rotor), each identified by its mode shape. The identification rules
// are the same as in scripts/calibrate_atlast50.py.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <optional>

#include "src/linear/modes.hpp"
#include "src/model/builder.hpp"
#include "src/model/parser.hpp"
#include "support/test_util.hpp"

namespace boresight::model {
namespace {

constexpr double kFrequencyTolerance = 0.05;  // +-5 %, as the issue asks

struct Motion {
    SimTK::Vec3 t{0}, r{0};
};

std::optional<std::string> identify(const linear::Mode& mode, const std::map<std::string, Motion>& m) {
    auto T = [&](const std::string& b) { return m.count(b) ? m.at(b).t : SimTK::Vec3(0); };
    auto R = [&](const std::string& b) { return m.count(b) ? m.at(b).r : SimTK::Vec3(0); };
    auto share = [&](const std::string& p) {
        auto it = mode.energyShare.find(p);
        return it == mode.energyShare.end() ? 0.0 : it->second;
    };
    double elShare = 0;
    for (const auto& kv : mode.energyShare)
        if (kv.first == "el_structure" || kv.first == "bus" || kv.first == "counterweight" ||
            kv.first == "m2_unit" || kv.first == "el_bearings" || kv.first.rfind("leg_", 0) == 0)
            elShare += kv.second;
    const double raz = R("az_structure")[2], rbus = R("bus")[2];
    if (share("az_structure") > 0.05 && std::abs(raz) * 20.0 > 0.2 && raz * rbus > 0 && rbus / raz > 0.6 &&
        rbus / raz < 1.8) {
        const double ta = T("nasmyth_cabin_a")[0];
        if (std::abs(ta) < 0.05 || ta * -raz > 0) return "az_rotation";
    }
    if (share("m2_unit") > 0.4 && std::abs(R("m2_unit")[2]) * 3.6 > T("m2_unit").norm()) return "m2_twist";
    if (share("nasmyth_cabin_a") + share("nasmyth_cabin_b") > 0.5) {
        for (const char* cabin : {"nasmyth_cabin_a", "nasmyth_cabin_b"}) {
            const SimTK::Vec3 t = T(cabin);
            if (std::abs(t[1]) > 0.5 && std::abs(t[1]) > 2 * std::max(std::abs(t[0]), std::abs(t[2])))
                return "nasmyth_lateral";
        }
    }
    if (elShare > 0.6) {
        const SimTK::Vec3 tb = T("bus");
        if (std::abs(tb[0]) > 2 * std::max(std::abs(tb[1]), std::abs(tb[2])) && std::abs(tb[0]) > 0.05)
            return "el_longitudinal";
        if (std::abs(tb[1]) > 2 * std::max(std::abs(tb[0]), std::abs(tb[2])) && std::abs(tb[1]) > 0.05)
            return "el_lateral";
    }
    return std::nullopt;
}

// Both bundled models: the reference (flexible BUS) and its lumped stand-in.
const char* const kModels[] = {"models/atlast50/atlast50.urdf", "models/atlast50-lumped/atlast50-lumped.urdf"};

class BothModels : public ::testing::TestWithParam<const char*> {};

TEST_P(BothModels, FivePublishedModesByShapeAndFrequency) {
    ModelSpec spec = loadModelSpec(testing::sourcePath(GetParam()));
    auto sys = buildSystem(spec);
    linear::ModalOptions opt;
    opt.pose.elevation = SimTK::Pi / 2;
    linear::ModalResult r = linear::computeModes(*sys, opt);

    const std::map<std::string, double> targets = {{"m2_twist", 1.8},
                                                   {"el_longitudinal", 1.9},
                                                   {"el_lateral", 2.1},
                                                   {"az_rotation", 3.0},
                                                   {"nasmyth_lateral", 3.1}};
    std::map<std::string, double> found;
    for (std::size_t k = 0; k < r.modes.size() && k < 24; ++k) {
        std::map<std::string, Motion> motions;
        for (const auto& bm : linear::modeShapeMotions(*sys, r.equilibrium.state, r.modes[k].shape))
            motions[bm.body] = {bm.translation, bm.rotation};
        auto kind = identify(r.modes[k], motions);
        if (kind && !found.count(*kind)) found[*kind] = r.modes[k].frequencyHz;
    }
    for (const auto& [kind, f] : targets) {
        ASSERT_TRUE(found.count(kind)) << "no mode identified as " << kind;
        EXPECT_NEAR(found[kind] / f, 1.0, kFrequencyTolerance) << kind << ": " << found[kind] << " Hz vs " << f;
    }
    // They are the lowest modes: nothing else below the published 3.1 Hz
    // except the second Nasmyth platform (two platforms, one entry in the table).
    int below = 0;
    for (const auto& m : r.modes)
        if (m.frequencyHz < 3.1 * (1 + kFrequencyTolerance)) ++below;
    EXPECT_LE(below, 6);
}

TEST_P(BothModels, SeveralThousandTonnesAndBalanced) {
    ModelSpec spec = loadModelSpec(testing::sourcePath(GetParam()));
    auto sys = buildSystem(spec);
    const double movingMass = sys->totalMass();  // the site link has no mass
    EXPECT_GT(movingMass, 2.0e6);
    EXPECT_LT(movingMass, 5.0e6);
    // The elevation assembly is balanced: the holding torque is small compared
    // with the weight of the BUS acting at a metre.
    for (double elDeg : {20.0, 60.0, 90.0}) {
        linear::Equilibrium eq = linear::findEquilibrium(*sys, {0.0, elDeg * SimTK::Pi / 180});
        EXPECT_LT(std::abs(eq.holdingTorqueEl), 0.01 * 6.2e5 * kStandardGravity) << elDeg;
    }
}

INSTANTIATE_TEST_SUITE_P(ReferenceModel, BothModels, ::testing::ValuesIn(kModels));

// The flexible BUS of the reference model weighs what the lumped BUS does
// (hub link + superelement = m_bus of scripts/gen_atlast50.py), carries at
// least 50 M1 surface points (the issue's minimum for a surface fit), and M1
// follows them.
TEST(ReferenceModel, FlexibleBusWeighsTheLumpedBusAndCarriesTheM1Surface) {
    const ModelSpec flex = loadModelSpec(testing::sourcePath("models/atlast50/atlast50.urdf"));
    const ModelSpec lumped = loadModelSpec(testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf"));
    ASSERT_EQ(flex.superelements.size(), 1u);
    EXPECT_TRUE(lumped.superelements.empty());
    auto sysFlex = buildSystem(flex);
    auto sysLumped = buildSystem(lumped);
    ASSERT_EQ(sysFlex->superelements.size(), 1u);
    const auto& se = sysFlex->superelements[0];
    EXPECT_EQ(se.link, "bus");
    int surface = 0;
    for (const std::string& n : se.realisation.outputNames)
        if (n.rfind("m1_", 0) == 0) ++surface;
    EXPECT_GE(surface, 50);
    ASSERT_TRUE(flex.optics.m1Surface.present);
    EXPECT_EQ(flex.optics.m1Surface.superelement, "bus");
    // Same moving mass apart from the counterweight, which balances the
    // heavier rim of the flexible BUS (its mass centre lies farther forward).
    const double cwFlex = flex.balances.at(0).mass, cwLumped = lumped.balances.at(0).mass;
    EXPECT_NEAR(sysFlex->totalMass() - cwFlex, sysLumped->totalMass() - cwLumped, 1e-6 * sysLumped->totalMass());
}

// A what-if on the rib sections (the README's example) changes the BUS's
// modes: doubling both bending stiffnesses of every rib bay raises its first
// fixed-interface modes (twist, tilt, astigmatism), by less than sqrt(2)
// since the hoops and the ribs' shear share the strain energy.
TEST(ReferenceModel, RibSectionOverrideStiffensTheBus) {
    const std::string file = testing::sourcePath("models/atlast50/atlast50.urdf");
    const ModelSpec base = loadModelSpec(file);
    ParseOptions opt;
    for (const char* card : {"bus_rib_inner", "bus_rib_middle", "bus_rib_outer"})
        for (const char* attr : {"iy", "iz"})
            opt.overrides.push_back(parseOverride(std::string("bs:section[") + card + "]@" + attr + "*=2", "test"));
    const ModelSpec stiff = loadModelSpec(file, opt);
    auto a = buildSystem(base);
    auto b = buildSystem(stiff);
    const Eigen::VectorXd& fa = a->superelements.at(0).reduced.fixedInterfaceHz;
    const Eigen::VectorXd& fb = b->superelements.at(0).reduced.fixedInterfaceHz;
    ASSERT_GE(fa.size(), 4);
    ASSERT_GE(fb.size(), 4);
    for (int k = 0; k < 4; ++k) {
        std::cout << "fixed-interface mode " << k + 1 << ": " << fa(k) << " Hz -> " << fb(k) << " Hz\n";
        EXPECT_GT(fb(k), 1.02 * fa(k)) << k;
        EXPECT_LT(fb(k), std::sqrt(2.0) * fa(k)) << k;
    }
}

}  // namespace
}  // namespace boresight::model
