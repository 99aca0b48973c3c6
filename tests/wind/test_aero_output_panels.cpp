// Dish loads at a superelement's output points (docs/wind-loads.md, "Panels
// on a superelement"): a uniform steady wind on the undeformed dish
// reproduces the whole-dish coefficients exactly, for any set of points; the
// elastic part of each point force does the virtual work of the point's
// displacement; the point moves with the deformed structure; bad elements are
// refused naming the file, the line and the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "src/common/error.hpp"
#include "src/model/builder.hpp"
#include "src/model/parser.hpp"
#include "src/model/superelement_force.hpp"
#include "src/pointing/optics.hpp"
#include "support/dish_model.hpp"
#include "support/test_util.hpp"
#include "wind/aero.hpp"
#include "wind/frozen_aero.hpp"

namespace boresight::wind {
namespace {

using SimTK::Vec3;

constexpr double kRho = 0.74;
constexpr double kExactSum = 1e-9;        // relative: point sums against the one-point element
constexpr double kDishArea = M_PI * 16;   // the 8 m test dish's aperture
constexpr double kVirtualWorkTol = 1e-6;  // relative: generalized forces against f . dp (first order in dp)
constexpr double kGridShare = 2e-4;       // share of the aperture: two 400 x 400 grid counts of the same cells

const char* const kTable = R"(<coefficients angle_deg="0 30 60 90 120 150 180" cx="-1.45 -1.30 -0.85 0.10 0.75 1.10 1.20"
                  cn="0 0.25 0.45 0.35 0.30 0.20 0" cm="0 0.06 0.12 0.05 -0.06 -0.05 0"/>)";

/// A dish element on the elevation link of the 8 m dish (aero frame: the
/// link frame, x the dish axis, origin at the vertex) with `attributes`.
std::string aeroXml(const std::string& attributes, const std::string& link = "el_structure") {
    std::ostringstream ss;
    ss.precision(17);
    ss << "  <bs:aero link=\"" << link << "\" model=\"dish\" area=\"" << kDishArea << "\" length=\"8\" " << attributes
       << ">" << kTable << "</bs:aero>\n";
    return ss.str();
}

std::string model(const std::string& attributes, double stiffness = 1, const std::string& link = "el_structure") {
    testing::DishModelOptions o;
    o.stiffness = stiffness;
    o.hubOutput = true;
    o.extraXml = aeroXml(attributes, link);
    return testing::dishModel(o);
}

struct Built {
    explicit Built(const std::string& xml)
        : spec(model::loadModelSpecFromString(xml, "dish.urdf", ".")), sys(model::buildSystem(spec)) {}
    model::ModelSpec spec;
    std::unique_ptr<model::BuiltSystem> sys;
};

struct Loads {
    Vec3 force, moment;   // about the link origin, site frame
};

Loads groupLoads(const Built& b, const SimTK::State& s, const WindField& wind) {
    AeroInput in;
    in.wind = &wind;
    in.settings.airDensity = kRho;
    AeroForce f(*b.sys, [&](const SimTK::State&) { return &in; });
    Loads l;
    f.calcGroupLoads(s, &l.force, &l.moment);
    EXPECT_NEAR((f.totalForce(s) - l.force).norm(), 0, 1e-12 * (1 + l.force.norm()));
    return l;
}

TEST(OutputPointPanels, GeneralisedWeightsSumExactlyForAnyPoints) {
    // Off-centre, non-planar points with unequal areas: the panel forces of a
    // uniform wind add up to the dish's force and moment.
    model::AeroSpec a;
    a.kind = model::AeroKind::Dish;
    a.area = 12.0;
    a.length = 3.5;
    a.angle = {0, M_PI / 3, 2 * M_PI / 3, M_PI};
    a.c = {{-1.4, -0.9, 0.6, 1.1}, {0, 0.4, 0.3, 0}, {0, 0.1, -0.05, 0}};
    const std::vector<Vec3> p = {{0.3, 1.0, 0.2}, {0.1, -0.7, 0.9}, {0.8, 0.2, -1.3}, {-0.2, 1.4, 1.1}, {0.5, -1.2, -0.4}};
    const std::vector<double> areas = {2.0, 3.5, 1.5, 2.5, 2.5};
    const std::vector<DishPanel> panels = makePointPanels(a, p, areas);
    const SimTK::Rotation R_GA(SimTK::BodyRotationSequence, 0.3, SimTK::XAxis, -0.5, SimTK::YAxis, 1.1, SimTK::ZAxis);
    const Vec3 x = R_GA.col(0).asVec3(), y = R_GA.col(1).asVec3(), z = R_GA.col(2).asVec3();
    for (double thetaDeg : {0.0, 25.0, 70.0, 90.0, 140.0, 180.0})
        for (double aroundDeg : {0.0, 110.0, 250.0}) {
            const double th = thetaDeg * M_PI / 180, ph = aroundDeg * M_PI / 180;
            const Vec3 v = 11.0 * (-std::cos(th) * x + std::sin(th) * (std::cos(ph) * y + std::sin(ph) * z));
            Vec3 force(0), moment(0), F, M;
            for (const DishPanel& pn : panels) {
                const Vec3 f = calcDishPanelForce(a, pn, R_GA, v, kRho);
                force += f;
                moment += SimTK::cross(R_GA * pn.p_AP, f);
            }
            calcElementLoad(a, R_GA, v, kRho, F, M);
            const double scale = 0.5 * kRho * 121 * a.area;
            EXPECT_NEAR((force - F).norm(), 0, kExactSum * scale) << thetaDeg << " " << aroundDeg;
            EXPECT_NEAR((moment - M).norm(), 0, kExactSum * scale * a.length) << thetaDeg << " " << aroundDeg;
        }
    // Points on one line do not carry a moment.
    EXPECT_THROW(makePointPanels(a, {{0, 0, 0}, {0, 1, 1}, {0, 2, 2}}, {4, 4, 4}), std::invalid_argument);
}

TEST(OutputPointPanels, UniformSteadyWindOnTheUndeformedDishReproducesTheWholeDish) {
    const Built one(model(""));
    const Built all(model("superelement=\"bus\" outputs=\"m1_*\""));
    const Built part(model("superelement=\"bus\" outputs=\"m1_[0-4]_*\""));   // 5 of the 8 ribs: off-centre
    SimTK::State s1 = one.sys->defaultState(), sa = all.sys->defaultState(), sp = part.sys->defaultState();
    // A pose with the dish axis neither horizontal nor vertical.
    for (auto* b : {&one, &all, &part}) {
        SimTK::State& s = b == &one ? s1 : b == &all ? sa : sp;
        b->sys->matter.getMobilizedBody(b->sys->linkBodies.at("az_structure")).setOneQ(s, 0, 0.4);
        b->sys->matter.getMobilizedBody(b->sys->linkBodies.at("el_structure")).setOneQ(s, 0, 0.6);
        b->sys->system.realize(s, SimTK::Stage::Velocity);
    }
    const SimTK::Rotation R_GA = one.sys->linkBody("el_structure").getBodyRotation(s1);
    const Vec3 x = R_GA.col(0).asVec3(), y = R_GA.col(1).asVec3(), z = R_GA.col(2).asVec3();
    const double U = 12, scaleF = 0.5 * kRho * U * U * kDishArea, scaleM = scaleF * 8;
    int checked = 0;
    for (double thetaDeg : {0.0, 10.0, 47.0, 90.0, 120.0, 163.0, 180.0})
        for (double aroundDeg : {0.0, 35.0, 200.0}) {
            const double th = thetaDeg * M_PI / 180, ph = aroundDeg * M_PI / 180;
            const UniformWind wind(U * (-std::cos(th) * x + std::sin(th) * (std::cos(ph) * y + std::sin(ph) * z)));
            const Loads ref = groupLoads(one, s1, wind);
            EXPECT_GT(ref.force.norm(), 0.01 * scaleF);
            for (const Built* b : {&all, &part}) {
                const Loads l = groupLoads(*b, b == &all ? sa : sp, wind);
                EXPECT_NEAR((l.force - ref.force).norm(), 0, kExactSum * scaleF) << thetaDeg << " " << aroundDeg;
                EXPECT_NEAR((l.moment - ref.moment).norm(), 0, kExactSum * scaleM)
                    << thetaDeg << " " << aroundDeg << ": " << l.moment << " vs " << ref.moment;
                // The frozen loads of the modal solver: the same sums.
                FrozenAeroLoads frozen(*b->sys, b == &all ? sa : sp);
                std::vector<double> loads(static_cast<std::size_t>(frozen.numLoads())), group(6);
                AeroSettings st;
                st.airDensity = kRho;
                frozen.calcLoads(wind, 0, st, nullptr, loads.data());
                frozen.calcGroupLoads(loads.data(), group.data());
                EXPECT_NEAR((Vec3(group[0], group[1], group[2]) - ref.force).norm(), 0, kExactSum * scaleF);
                EXPECT_NEAR((Vec3(group[3], group[4], group[5]) - ref.moment).norm(), 0, kExactSum * scaleM);
                ++checked;
            }
        }
    EXPECT_EQ(checked, 42);
    // One station per output point.
    EXPECT_EQ(FrozenAeroLoads(*all.sys, sa).stations().size(), std::size_t(32));
    EXPECT_EQ(FrozenAeroLoads(*part.sys, sp).stations().size(), std::size_t(20));
}

/// The lines of a text.
std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

/// Runs scripts/gen_atlast50.py into dir/atlast50 with the reference
/// model's calibration and `settings` added to its settings; returns the
/// path of the URDF it wrote.
std::string generateReferenceModel(const testing::TempDir& dir, const nlohmann::json& settings) {
    nlohmann::json cal = nlohmann::json::parse(testing::readText(testing::sourcePath("models/atlast50/calibration.json")));
    for (const auto& [key, value] : settings.items()) cal["settings"][key] = value;
    std::filesystem::create_directories(dir / "atlast50");
    std::ofstream(dir / "atlast50" / "calibration.json") << cal.dump(2);
    const std::string cmd = "/usr/bin/python3 " + testing::sourcePath("scripts/gen_atlast50.py") + " --out " +
                            (dir / "atlast50").string() + " > /dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return (dir / "atlast50" / "atlast50.urdf").string();
}

TEST(OutputPointPanels, TheGeneratorsSurfaceDishLoadOfTheReferenceModelSumsToItsOnePointLoad) {
    // scripts/gen_atlast50.py with the setting dish_load = surface writes the
    // reference model's dish element on the BUS superelement's M1 surface
    // points and changes nothing else; at rest in a uniform steady wind the
    // points (all 168, and every other rib) carry the one-point load of the
    // default (dish_load = point) exactly, force and moment about the M1 vertex.
    const testing::TempDir pointDir;
    const std::string pointPath = generateReferenceModel(pointDir, nlohmann::json::object());
    const std::vector<std::string> pointLines = lines(testing::readText(pointPath));
    ASSERT_FALSE(pointLines.empty());
    const model::ModelSpec oneSpec = model::loadModelSpec(pointPath);
    ASSERT_TRUE(oneSpec.aero.front().superelement.empty());
    const std::unique_ptr<model::BuiltSystem> one = model::buildSystem(oneSpec);
    const double el = 20 * M_PI / 180;
    auto pose = [&](const model::BuiltSystem& sys) {
        SimTK::State s = sys.defaultState();   // modal coordinates zero: the undeformed BUS
        sys.matter.getMobilizedBody(sys.linkBodies.at("el_structure")).setOneQ(s, 0, el);
        sys.system.realize(s, SimTK::Stage::Velocity);
        return s;
    };
    const SimTK::State s1 = pose(*one);
    const SimTK::Rotation R_GA = one->linkBody("bus").getBodyRotation(s1);
    const Vec3 x = R_GA.col(0).asVec3(), y = R_GA.col(1).asVec3(), z = R_GA.col(2).asVec3();
    const double U = 10, area = oneSpec.aero.front().area, scaleF = 0.5 * kRho * U * U * area, scaleM = scaleF * 50;
    for (const auto& [pattern, points] : {std::pair<std::string, std::size_t>{"m1_*", 168}, {"m1_*[02468]_*", 84}}) {
        const testing::TempDir dir;
        const std::string path =
            generateReferenceModel(dir, nlohmann::json{{"dish_load", "surface"}, {"dish_load_outputs", pattern}});
        const std::vector<std::string> generated = lines(testing::readText(path));
        ASSERT_EQ(generated.size(), pointLines.size());
        int differing = 0;
        for (std::size_t i = 0; i < pointLines.size(); ++i)
            if (generated[i] != pointLines[i]) {
                ++differing;
                EXPECT_NE(pointLines[i].find("<bs:aero link=\"bus\" model=\"dish\""), std::string::npos) << pointLines[i];
                EXPECT_NE(generated[i].find(" superelement=\"bus\" outputs=\"" + pattern + "\""), std::string::npos)
                    << generated[i];
            }
        EXPECT_EQ(differing, 1);

        const model::ModelSpec spec = model::loadModelSpec(path);
        const std::unique_ptr<model::BuiltSystem> sys = model::buildSystem(spec);
        EXPECT_EQ(resolveOutputPointPanels(*sys, spec.aero.front()).outputs.size(), points);
        const SimTK::State s = pose(*sys);
        for (double thetaDeg : {0.0, 20.0, 75.0, 130.0, 180.0})
            for (double aroundDeg : {0.0, 90.0, 215.0}) {
                const double th = thetaDeg * M_PI / 180, ph = aroundDeg * M_PI / 180;
                const UniformWind wind(U * (-std::cos(th) * x + std::sin(th) * (std::cos(ph) * y + std::sin(ph) * z)));
                AeroInput in;
                in.wind = &wind;
                in.settings.airDensity = kRho;
                AeroForce f1(*one, [&](const SimTK::State&) { return &in; });
                AeroForce fs(*sys, [&](const SimTK::State&) { return &in; });
                ASSERT_EQ(f1.loadGroups(), fs.loadGroups());
                ASSERT_EQ(f1.loadGroups().front(), "bus");
                std::vector<Vec3> F1(f1.loadGroups().size()), M1(F1.size()), Fs(F1.size()), Ms(F1.size());
                f1.calcGroupLoads(s1, F1.data(), M1.data());
                fs.calcGroupLoads(s, Fs.data(), Ms.data());
                EXPECT_GT(F1[0].norm(), 0.01 * scaleF);
                EXPECT_NEAR((Fs[0] - F1[0]).norm(), 0, kExactSum * scaleF) << pattern << " " << thetaDeg << " " << aroundDeg;
                EXPECT_NEAR((Ms[0] - M1[0]).norm(), 0, kExactSum * scaleM)
                    << pattern << " " << thetaDeg << " " << aroundDeg << ": " << Ms[0] << " vs " << M1[0];
            }
    }
}

TEST(OutputPointPanels, AreasAreTheApertureSharesOfTheMirrorFit) {
    // The shares are the deformed-M1 fit's area weights of the same points
    // (<m1><surface>, weights normalised to 1), scaled to the dish area.
    const Built b(model("superelement=\"bus\" outputs=\"m1_*\""));
    const OutputPointPanels op = resolveOutputPointPanels(*b.sys, b.spec.aero.at(0));
    const pointing::Optics optics = pointing::resolveOptics(*b.sys);
    ASSERT_EQ(op.panels.size(), 32u);
    ASSERT_EQ(optics.m1Surface.names, op.names);
    double sum = 0;
    for (std::size_t i = 0; i < op.panels.size(); ++i) {
        sum += op.panels[i].apertureArea;
        EXPECT_NEAR(op.panels[i].apertureArea / kDishArea, optics.m1Surface.fit->weights()[i], kGridShare) << op.names[i];
        // Ribs 90 deg apart (the grid's own symmetry): the same share.
        EXPECT_NEAR(op.panels[i].apertureArea, op.panels[(i + 8) % 32].apertureArea, kGridShare * kDishArea) << op.names[i];
    }
    EXPECT_NEAR(sum, kDishArea, 1e-12 * kDishArea);
    EXPECT_EQ(op.names[3], "m1_0_4");
}

TEST(OutputPointPanels, ElasticForcesDoTheVirtualWorkOfThePointDisplacements) {
    // A deformed dish in a steady wind (no relative velocity: the loads depend
    // on the positions only): the generalized forces on the mode bodies times
    // a small modal displacement dq equal sum_k f_k . dp_k, with dp_k the
    // change of the recovered output points (findOutputPointLocation).
    const Built b(model("superelement=\"bus\" outputs=\"m1_*\""));
    const model::SuperelementInfo& se = b.sys->superelements.at(0);
    SimTK::State s = b.sys->defaultState();
    b.sys->matter.getMobilizedBody(b.sys->linkBodies.at("el_structure")).setOneQ(s, 0, 0.5);
    for (std::size_t j = 0; j < se.modeBodies.size(); ++j)
        b.sys->matter.getMobilizedBody(se.modeBodies[j]).setOneQ(s, 0, 1e-3 * std::sin(1.3 * j + 0.2) / se.realisation.modes[j].scale);
    b.sys->system.realize(s, SimTK::Stage::Velocity);
    const UniformWind wind(Vec3(-14, 3, 1));
    AeroInput in;
    in.wind = &wind;
    in.settings.airDensity = kRho;
    in.settings.relativeVelocity = false;
    AeroForce f(*b.sys, [&](const SimTK::State&) { return &in; });
    SimTK::Vector_<SimTK::SpatialVec> F(b.sys->matter.getNumBodies(), SimTK::SpatialVec(Vec3(0), Vec3(0)));
    SimTK::Vector_<Vec3> particles;
    SimTK::Vector mob(s.getNU(), 0.0);
    f.calcForce(s, F, particles, mob);
    const std::size_t nm = se.modeBodies.size();
    std::vector<double> dq(nm);
    double work = 0;
    for (std::size_t j = 0; j < nm; ++j) {
        dq[j] = 1e-7 * std::cos(0.7 * j + 0.1) / se.realisation.modes[j].scale;
        work += mob[b.sys->matter.getMobilizedBody(se.modeBodies[j]).getFirstUIndex(s)] * dq[j];
    }
    // f_k at the deformed points, from the force element's own geometry.
    std::vector<Vec3> forces, p0;
    {
        const OutputPointPanels op = resolveOutputPointPanels(*b.sys, b.spec.aero.at(0));
        const SimTK::Rotation R_GA = b.sys->linkBody("el_structure").getBodyRotation(s);
        for (std::size_t i = 0; i < op.panels.size(); ++i) {
            forces.push_back(calcDishPanelForce(b.spec.aero[0], op.panels[i], R_GA, wind.velocity(Vec3(0), 0), kRho));
            p0.push_back(model::findOutputPointLocation(b.sys->matter, se, s, op.outputs[i]));
        }
        SimTK::State s2 = s;
        for (std::size_t j = 0; j < nm; ++j) {
            const SimTK::MobilizedBody& mb = b.sys->matter.getMobilizedBody(se.modeBodies[j]);
            mb.setOneQ(s2, 0, mb.getOneQ(s, 0) + dq[j]);
        }
        b.sys->system.realize(s2, SimTK::Stage::Position);
        double expected = 0, scale = 0;
        for (std::size_t i = 0; i < op.panels.size(); ++i) {
            const Vec3 dp = model::findOutputPointLocation(b.sys->matter, se, s2, op.outputs[i]) - p0[i];
            expected += ~forces[i] * dp;
            scale += forces[i].norm() * dp.norm();
        }
        ASSERT_GT(scale, 0);
        EXPECT_NEAR(work, expected, kVirtualWorkTol * scale) << work << " vs " << expected;
    }
}

TEST(OutputPointPanels, ThePointsMoveWithTheDeformedDish) {
    // Modal velocities only (the structure at rest): the relative wind of each
    // point loses the elastic velocity R_GF T_k zeta' of its Craig-Bampton
    // recovery (superelementRates, the output shapes).
    const Built b(model("superelement=\"bus\" outputs=\"m1_*\""));
    const model::SuperelementInfo& se = b.sys->superelements.at(0);
    SimTK::State s = b.sys->defaultState();
    b.sys->system.realize(s, SimTK::Stage::Velocity);
    const UniformWind wind(Vec3(-10, 1, 2));
    AeroInput in;
    in.wind = &wind;
    in.settings.airDensity = kRho;
    AeroForce f(*b.sys, [&](const SimTK::State&) { return &in; });
    const Vec3 rest = f.totalForce(s);
    for (std::size_t j = 0; j < se.modeBodies.size(); ++j)
        b.sys->matter.getMobilizedBody(se.modeBodies[j]).setOneU(s, 0, 0.5 * std::cos(2.1 * j) / se.realisation.modes[j].scale);
    b.sys->system.realize(s, SimTK::Stage::Velocity);
    const Vec3 moving = f.totalForce(s);
    const Eigen::VectorXd zd = model::superelementRates(b.sys->matter, se, s);
    const OutputPointPanels op = resolveOutputPointPanels(*b.sys, b.spec.aero.at(0));
    const SimTK::Rotation R_GA = b.sys->linkBody("el_structure").getBodyRotation(s);
    const SimTK::Rotation R_GF = R_GA * se.X_LF.R();
    Vec3 expected(0);
    double speed = 0;
    for (std::size_t i = 0; i < op.panels.size(); ++i) {
        const Eigen::Vector3d v = se.realisation.outputShapes.middleRows(6 * op.outputs[i], 3) * zd;
        const Vec3 v_G = R_GF * Vec3(v(0), v(1), v(2));
        speed = std::max(speed, v_G.norm());
        expected += calcDishPanelForce(b.spec.aero[0], op.panels[i], R_GA, wind.velocity(Vec3(0), 0) - v_G, kRho);
    }
    ASSERT_GT(speed, 0.01);   // the points move at up to a few cm/s
    EXPECT_GT((moving - rest).norm(), 1e-3 * rest.norm());
    EXPECT_NEAR((moving - expected).norm(), 0, 1e-12 * rest.norm()) << moving << " vs " << expected;
}

void expectRefused(const std::string& xml, const std::string& fragment) {
    try {
        const Built b(xml);
        AeroInput in;
        AeroForce f(*b.sys, [&](const SimTK::State&) { return &in; });
        ADD_FAILURE() << "no error, expected: " << fragment;
    } catch (const InputError& e) {
        const std::string what = e.what();
        std::cout << "[ refused ] " << what << "\n";
        EXPECT_NE(what.find(fragment), std::string::npos) << what;
        EXPECT_NE(what.find("dish.urdf"), std::string::npos) << what;
        EXPECT_NE(what.find("line "), std::string::npos) << what;
    }
}

TEST(OutputPointPanels, BadElementsAreRefusedNamingTheFileLineAndReason) {
    expectRefused(model("superelement=\"dish\""), "no superelement named 'dish' (known: bus)");
    expectRefused(model("superelement=\"bus\"", 1, "az_structure"),
                  "superelement 'bus' has the reference link 'el_structure' but the dish element is on link "
                  "'az_structure'");
    expectRefused(model("superelement=\"bus\" outputs=\"panel_*\""),
                  "no output point of superelement 'bus' matches outputs=\"panel_*\"");
    expectRefused(model("superelement=\"bus\" rings=\"4\" sectors=\"8\""), "rings/sectors and superelement are exclusive");
    expectRefused(model("outputs=\"m1_*\""), "give superelement=");
    expectRefused(model("superelement=\"bus\" outputs=\"m1_0_*\""), "do not span the aperture plane");
    {
        // An aperture smaller than the mesh: the rim points lie outside.
        testing::DishModelOptions o;
        o.extraXml = "  <bs:aero link=\"el_structure\" model=\"dish\" area=\"20\" length=\"5\" superelement=\"bus\" "
                     "outputs=\"m1_*\">" + std::string(kTable) + "</bs:aero>\n";
        expectRefused(testing::dishModel(o), "output point 'm1_0_3' lies 3 m from the dish axis x_A, outside the aperture");
    }
    {
        // The hub projects onto the vertex, as does nothing else: fine; two
        // points at one place in the aperture plane are not.
        testing::DishModelOptions o;
        o.hubOutput = true;
        o.extraXml = aeroXml("superelement=\"bus\" outputs=\"*\"");
        std::string xml = testing::dishModel(o);
        const std::string extra = "<output name=\"hub\" node=\"hub\"/>";
        xml.replace(xml.find(extra), extra.size(), extra + "<output name=\"hub2\" node=\"hub\"/>");
        expectRefused(xml, "output point 'hub2' gets no share of the aperture");
    }
}

}  // namespace
}  // namespace boresight::wind
