// Deformed M1 (<m1><surface>): the best-fit paraboloid of a superelement
// dish's output points, through the chief-ray trace, against a direct fit of
// the recovered points and the beam-deviation formula; the rigid-M1 limit of
// a stiff dish; bad <surface> elements.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

#include "src/common/error.hpp"
#include "src/linear/mechanics.hpp"
#include "src/model/builder.hpp"
#include "src/model/parser.hpp"
#include "src/pointing/optics.hpp"
#include "src/pointing/paraboloid_fit.hpp"
#include "support/dish_model.hpp"

namespace boresight::pointing {
namespace {

using SimTK::Vec3;

// The dish of tests/support/dish_model.hpp on one heavy elevation structure,
// with an extra output "hub" at the clamp (off the surface).
constexpr double kF1 = testing::kDishFocalLength, kDiameter = testing::kDishDiameter, kTaper = 0.36;
constexpr int kRibs = testing::kDishRibs, kRings = testing::kDishRings;

std::string dishModel(double stiffness, bool surface, const std::string& surfaceXml = "") {
    testing::DishModelOptions o;
    o.stiffness = stiffness;
    o.surface = surface;
    o.surfaceXml = surfaceXml;
    o.hubOutput = true;
    return testing::dishModel(o);
}

struct Dish {
    explicit Dish(double stiffness = 1, bool surface = true, const std::string& xml = "")
        : spec(model::loadModelSpecFromString(dishModel(stiffness, surface, xml), "dish", ".")),
          sys(model::buildSystem(spec)),
          optics(resolveOptics(*sys)) {}
    model::ModelSpec spec;
    std::unique_ptr<model::BuiltSystem> sys;
    Optics optics;
};

/// Give every mode body of the superelement a deterministic small coordinate.
void deform(const model::BuiltSystem& sys, SimTK::State& s, double size) {
    const model::SuperelementInfo& se = sys.superelements.at(0);
    for (std::size_t j = 0; j < se.modeBodies.size(); ++j)
        sys.matter.getMobilizedBody(se.modeBodies[j])
            .setOneQ(s, 0, size * std::sin(1.7 * j + 0.3) / se.realisation.modes[j].scale);
}

TEST(DeformedM1, BestFitOfTheModalStateEqualsADirectFitOfTheRecoveredPoints) {
    Dish d;
    ASSERT_TRUE(d.optics.m1Surface.present);
    EXPECT_EQ(d.optics.m1Surface.outputs.size(), std::size_t(kRibs * kRings));  // "hub" is not matched
    SimTK::State s = d.sys->defaultState();
    deform(*d.sys, s, 1e-4);
    d.sys->system.realize(s, SimTK::Stage::Position);
    const model::SuperelementInfo& se = d.sys->superelements[0];
    // Independent path: deformed point locations in G, back into M1's vertex
    // frame S, minus the undeformed positions.
    const SimTK::Transform X_GS = d.sys->matter.getMobilizedBody(d.optics.m1.body).getBodyTransform(s) * d.optics.m1.X_BS;
    std::vector<Vec3> u;
    for (std::size_t i = 0; i < d.optics.m1Surface.outputs.size(); ++i) {
        const int k = d.optics.m1Surface.outputs[i];
        const Vec3 p_S = ~X_GS * model::findOutputPointLocation(d.sys->matter, se, s, k);
        const Vec3 p0_S = ~d.optics.m1.X_BS * (se.X_LF * se.realisation.outputPositions_F[k]);
        u.push_back(p_S - p0_S);
    }
    const ParaboloidFit& fit = *d.optics.m1Surface.fit;
    const ParaboloidParameters direct = fit.fit(u);
    double rms = 0;
    const ParaboloidMotion m = calcM1BestFit(*d.sys, d.optics, s, &rms);
    const ParaboloidParameters viaModes = (ParaboloidParameters() << m.translation[0], m.translation[1],
                                           m.translation[2], m.tilt[0], m.tilt[1], m.focalChange)
                                              .finished();
    ASSERT_GT(direct.norm(), 1e-7);
    EXPECT_LT((viaModes - direct).norm(), 1e-10 * direct.norm());
    EXPECT_NEAR(rms, fit.residualRms(u, direct), 1e-10 * std::max(rms, 1e-9));
    EXPECT_GT(rms, 0);  // twelve modes are not all rigid motions of a paraboloid
}

TEST(DeformedM1, LineOfSightTurnsByTheTiltAndTheBeamDeviationOfTheDecentre) {
    Dish d;
    SimTK::State s = d.sys->defaultState();
    d.sys->system.realize(s, SimTK::Stage::Position);
    const Vec3 d0 = traceChiefRay(*d.sys, d.optics, s).direction;
    deform(*d.sys, s, 1e-4);
    d.sys->system.realize(s, SimTK::Stage::Position);
    const Vec3 d1 = traceChiefRay(*d.sys, d.optics, s).direction;
    const ParaboloidMotion m = calcM1BestFit(*d.sys, d.optics, s);
    // Beam of a paraboloid (prime-focus equivalent of the Cassegrain): the axis
    // turns with the tilt, and the feed's offset from the moved focus,
    // -(t_perp + theta x f z), deviates it by BDF / f the other way.
    const double bdf = beamDeviationFactor(kF1, kDiameter, kTaper);
    ASSERT_NEAR(d.optics.m1Surface.bdf, bdf, 1e-15);
    const Vec3 theta(m.tilt[0], m.tilt[1], 0), z(0, 0, 1), tPerp(m.translation[0], m.translation[1], 0);
    const Vec3 expected_S = SimTK::cross(theta, z) + bdf * (tPerp + kF1 * SimTK::cross(theta, z)) / kF1;
    const SimTK::Transform X_GS = d.sys->matter.getMobilizedBody(d.optics.m1.body).getBodyTransform(s) * d.optics.m1.X_BS;
    const Vec3 change = d1 - d0, expected = X_GS.R() * expected_S;
    ASSERT_GT(expected.norm(), 1e-7);
    EXPECT_LT((change - expected).norm(), 1e-4 * expected.norm()) << change << " vs " << expected;
}

TEST(DeformedM1, AStiffDishIsTheRigidM1Limit) {
    // Gravity sag at EL 30: the LOS of the deformable M1 approaches the
    // rigid-M1 LOS (the same model without <surface>) as 1 / stiffness (the
    // BFP is linear in the deformation, and the sag goes as 1 / stiffness).
    const linear::AxisPose pose{0.2, SimTK::Pi / 6};
    double previous = 0;
    for (double stiffness : {1.0, 10.0, 100.0}) {
        Dish flexible(stiffness, true), rigid(stiffness, false);
        linear::Equilibrium ef = linear::findEquilibrium(*flexible.sys, pose);
        linear::Equilibrium er = linear::findEquilibrium(*rigid.sys, pose);
        flexible.sys->system.realize(ef.state, SimTK::Stage::Position);  // a copied State has no cache
        rigid.sys->system.realize(er.state, SimTK::Stage::Position);
        const Vec3 a = traceChiefRay(*flexible.sys, flexible.optics, ef.state).direction;
        const Vec3 b = traceChiefRay(*rigid.sys, rigid.optics, er.state).direction;
        const double gap = std::atan2(SimTK::cross(a, b).norm(), ~a * b);
        if (previous > 0) EXPECT_NEAR(previous / gap, 10.0, 0.1) << "stiffness x" << stiffness;
        else EXPECT_GT(gap, 1e-8);  // the sag of the soft dish points
        std::cout << "stiffness x" << stiffness << ": LOS of the deformable M1 - rigid M1 = " << gap * 206264.806 << " arcsec\n";
        previous = gap;
    }
}

void expectInputError(const std::string& surfaceXml, const std::string& fragment) {
    try {
        Dish d(1, true, surfaceXml);
        ADD_FAILURE() << "no error for " << surfaceXml;
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

TEST(DeformedM1, BadSurfacesAreRefusedNamingTheElementAndTheReason) {
    expectInputError("<surface superelement=\"dish\"/>", "no superelement named 'dish' (known: bus)");
    expectInputError("<surface superelement=\"bus\" outputs=\"panel_*\"/>", "no output point of superelement 'bus' matches");
    expectInputError("<surface superelement=\"bus\" outputs=\"*\"/>", "output point 'hub' lies -0.5 m off M1's nominal surface");
    expectInputError("<surface superelement=\"bus\" weighting=\"illumination\"/>", "expected \"area\" or \"equal\"");
    expectInputError("<surface superelement=\"bus\" taper_k=\"1.5\"/>", "taper_k must lie in [0, 1]");
    expectInputError("<surface superelement=\"bus\"/><surface superelement=\"bus\"/>", "second <surface>");
    expectInputError("<surface superelement=\"bus\" outputs=\"m1_0_*\"/>", "best-fit paraboloid: ");  // one rib: not determined
}

TEST(DeformedM1, TheSurfaceMustDeformRelativeToM1sLink) {
    std::string xml = dishModel(1, true);
    const std::string from = "<bs:superelement name=\"bus\" link=\"el_structure\">";
    xml.replace(xml.find(from), from.size(), "<bs:superelement name=\"bus\" link=\"az_structure\">");
    const model::ModelSpec spec = model::loadModelSpecFromString(xml, "dish", ".");
    const auto sys = model::buildSystem(spec);
    try {
        resolveOptics(*sys);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("reference link is 'az_structure' but M1 is on link 'el_structure'"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace boresight::pointing
