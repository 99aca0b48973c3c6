// Distributed dish loads (docs/wind-loads.md, "Panels"): a uniform steady
// wind reproduces the whole-dish coefficients exactly, a wind varying over
// the aperture loads the panels with their own wind, and the rotation of the
// dish through the air damps it (v + w x r at every panel).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "src/common/error.hpp"
#include "src/model/builder.hpp"
#include "src/model/parser.hpp"
#include "wind/aero.hpp"
#include "wind/frozen_aero.hpp"

namespace boresight::wind {
namespace {

constexpr double kRho = 0.74;
constexpr double kExactSum = 1e-9;   // relative: panel sums against the one-point element

/// A dish on a mast, its aero frame offset and tilted in the link, the
/// reference model's table, with the given panel layout attributes.
std::string dishModel(const std::string& panels, const std::string& extra = "") {
    return R"(<robot name="panels" xmlns:bs="https://boresight.dev/urdf">
  <link name="base"/>
  <link name="dish"><inertial><mass value="1000"/><inertia ixx="1000" iyy="1000" izz="1000" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="mount" type="fixed"><parent link="base"/><child link="dish"/><origin xyz="1 -2 20" rpy="0.1 -0.35 0.4"/></joint>
  <bs:aero link="dish" model="dish" area="1963.5" length="50" )" +
           panels + R"(><origin xyz="0.5 0.2 -3" rpy="0.05 0.1 -0.2"/>
    <coefficients angle_deg="0 30 60 90 120 150 180" cx="-1.45 -1.30 -0.85 0.10 0.75 1.10 1.20"
                  cn="0 0.25 0.45 0.35 0.30 0.20 0" cm="0 0.06 0.12 0.05 -0.06 -0.05 0"/></bs:aero>
)" + extra + R"(</robot>)";
}

struct Loads {
    SimTK::Vec3 force, moment;   // about the link origin, site frame
};

Loads dishLoads(const std::string& panels, const WindField* wind) {
    model::ModelSpec spec = model::loadModelSpecFromString(dishModel(panels), "panels", ".");
    auto sys = model::buildSystem(spec);
    AeroInput in;
    in.wind = wind;
    in.settings.airDensity = kRho;
    AeroForce f(*sys, [&](const SimTK::State&) { return &in; });
    SimTK::State s = sys->defaultState();
    sys->system.realize(s, SimTK::Stage::Velocity);
    EXPECT_EQ(f.loadGroups(), std::vector<std::string>{"dish"});
    Loads l;
    f.calcGroupLoads(s, &l.force, &l.moment);
    // The force element applies the same total.
    EXPECT_NEAR((f.totalForce(s) - l.force).norm(), 0, 1e-12 * (1 + l.force.norm()));
    return l;
}

TEST(DishPanels, LayoutCoversTheApertureWithEqualAreas) {
    model::AeroSpec a;
    a.kind = model::AeroKind::Dish;
    a.area = 1963.5;
    a.length = 50;
    a.rings = 5;
    a.sectors = 12;
    const std::vector<DishPanel> panels = makeDishPanels(a);
    ASSERT_EQ(panels.size(), 60u);
    const double R = std::sqrt(a.area / M_PI);
    double area = 0;
    SimTK::Vec3 first(0);
    for (const DishPanel& p : panels) {
        area += p.area;
        first += p.area * p.p_AP;
        EXPECT_EQ(p.p_AP[0], 0.0);
        EXPECT_LT(p.p_AP.norm(), R);
    }
    EXPECT_NEAR(area, a.area, 1e-9 * a.area);
    EXPECT_NEAR(first.norm(), 0, 1e-9 * a.area * R);
    // The outer ring's centroids: 2/3 (r1^3 - r0^3)/(r1^2 - r0^2) sinc(15 deg).
    const double r0 = R * std::sqrt(0.8), r1 = R;
    const double rc = 2.0 / 3.0 * (r1 * r1 * r1 - r0 * r0 * r0) / (r1 * r1 - r0 * r0) * std::sin(M_PI / 12) / (M_PI / 12);
    EXPECT_NEAR(panels[48].p_AP[1], rc, 1e-9 * R);
    EXPECT_NEAR(panels[48].p_AP[2], 0, 1e-9 * R);
    a.rings = a.sectors = 1;
    ASSERT_EQ(makeDishPanels(a).size(), 1u);
}

TEST(DishPanels, UniformSteadyWindReproducesTheWholeDishLoadsExactly) {
    // Winds at angles to the dish axis from 0 to 180 deg and around it, with a
    // vertical component: force and moment of the panels equal the one-point
    // element's (the table interpolated at the same theta).
    model::ModelSpec spec = model::loadModelSpecFromString(dishModel(""), "panels", ".");
    auto sys = model::buildSystem(spec);
    SimTK::State s = sys->defaultState();
    sys->system.realize(s, SimTK::Stage::Position);
    const SimTK::Rotation R_GA = sys->linkBody("dish").getBodyRotation(s) * spec.aero[0].X_LA.R();
    const SimTK::Vec3 x = R_GA.col(0).asVec3(), y = R_GA.col(1).asVec3(), z = R_GA.col(2).asVec3();
    const double U = 12;
    const double scaleF = 0.5 * kRho * U * U * 1963.5, scaleM = scaleF * 50;
    int checked = 0;
    for (double thetaDeg : {0.0, 10.0, 30.0, 47.0, 89.0, 90.0, 120.0, 163.0, 180.0})
        for (double aroundDeg : {0.0, 35.0, 200.0}) {
            const double th = thetaDeg * M_PI / 180, ph = aroundDeg * M_PI / 180;
            // The air moves along -x_A rotated by theta towards (cos ph y_A + sin ph z_A).
            const SimTK::Vec3 e = -std::cos(th) * x + std::sin(th) * (std::cos(ph) * y + std::sin(ph) * z);
            const UniformWind wind(U * e);
            const Loads one = dishLoads("", &wind);
            EXPECT_GT(one.force.norm(), 0.01 * scaleF);
            for (const char* layout : {R"(rings="1" sectors="3")", R"(rings="4" sectors="12")", R"(rings="7" sectors="5")"}) {
                const Loads many = dishLoads(layout, &wind);
                EXPECT_NEAR((many.force - one.force).norm(), 0, kExactSum * scaleF)
                    << layout << " theta " << thetaDeg << " around " << aroundDeg;
                EXPECT_NEAR((many.moment - one.moment).norm(), 0, kExactSum * scaleM)
                    << layout << " theta " << thetaDeg << " around " << aroundDeg << ": " << many.moment << " vs "
                    << one.moment;
                ++checked;
            }
        }
    EXPECT_EQ(checked, 81);
}

/// Air moving along -x_A (into the aperture) at U0 + g z_A: a wind that
/// grows across the aperture.
class ShearedAcrossTheDish : public WindField {
public:
    ShearedAcrossTheDish(const SimTK::Transform& X_GA, double U0, double g) : X_GA_(X_GA), U0_(U0), g_(g) {}
    SimTK::Vec3 velocity(const SimTK::Vec3& p_G, double) const override {
        const double zA = ~(p_G - X_GA_.p()) * X_GA_.R().col(2).asVec3();
        return -(U0_ + g_ * zA) * X_GA_.R().col(0).asVec3();
    }
    SimTK::Vec3 meanVelocity(const SimTK::Vec3& p_G) const override { return velocity(p_G, 0); }

private:
    SimTK::Transform X_GA_;
    double U0_, g_;
};

TEST(DishPanels, WindVaryingOverTheApertureLoadsEachPanelWithItsOwnWind) {
    // Wind along the axis (theta = 0: no moment coefficient) growing across
    // the aperture along z_A: the one-point element sees the centre's wind
    // and no moment; the panels see q_i = rho (U0 + g z_i)^2 / 2, so the
    // moment about y_A is sum A_i z_i q_i cx(0) = rho cx U0 g J_zz (the z^3
    // terms cancel by symmetry) and the force is that of the mean q.
    model::ModelSpec spec = model::loadModelSpecFromString(dishModel(R"(rings="4" sectors="12")"), "panels", ".");
    auto sys = model::buildSystem(spec);
    SimTK::State s = sys->defaultState();
    sys->system.realize(s, SimTK::Stage::Position);
    const SimTK::Transform X_GA = sys->linkBody("dish").getBodyTransform(s) * spec.aero[0].X_LA;
    const double U0 = 10, g = 0.1, cx0 = -1.45;
    const ShearedAcrossTheDish wind(X_GA, U0, g);
    double Jzz = 0, Jz0 = 0, area = 0;
    for (const DishPanel& p : makeDishPanels(spec.aero[0])) {
        Jzz += p.area * p.p_AP[2] * p.p_AP[2];
        Jz0 += p.area * p.p_AP[2];
        area += p.area;
    }
    EXPECT_NEAR(Jz0, 0, 1e-9 * area);
    const Loads many = dishLoads(R"(rings="4" sectors="12")", &wind);
    const Loads one = dishLoads("", &wind);
    const SimTK::Vec3 x = X_GA.R().col(0).asVec3(), y = X_GA.R().col(1).asVec3();
    const SimTK::Vec3 r = X_GA.p() - sys->linkBody("dish").getBodyOriginLocation(s);   // reference point from the link origin
    const SimTK::Vec3 Fexp = 0.5 * kRho * cx0 * (U0 * U0 * area + g * g * Jzz) * x;
    EXPECT_NEAR((many.force - Fexp).norm(), 0, 1e-9 * Fexp.norm());
    const SimTK::Vec3 Mexp = kRho * cx0 * U0 * g * Jzz * y + SimTK::cross(r, Fexp);
    EXPECT_NEAR((many.moment - Mexp).norm(), 0, 1e-9 * Mexp.norm()) << many.moment << " vs " << Mexp;
    // The one point: the centre's wind, no moment about the reference point.
    EXPECT_NEAR((one.moment - SimTK::cross(r, one.force)).norm(), 0, 1e-9 * one.force.norm() * 50);
    // The same resultant from the frozen-geometry loads of the linear models.
    FrozenAeroLoads frozen(*sys, s);
    ASSERT_EQ(frozen.windPoints().size(), 48u);
    std::vector<double> L(static_cast<std::size_t>(frozen.numLoads()));
    AeroSettings as;
    as.airDensity = kRho;
    frozen.calcLoads(wind, 0.0, as, nullptr, L.data());
    const SimTK::Vec3 Ff(L[0], L[1], L[2]), Mf(L[3], L[4], L[5]);
    EXPECT_NEAR((Ff - Fexp).norm(), 0, 1e-9 * Fexp.norm());
    EXPECT_NEAR((Mf - kRho * cx0 * U0 * g * Jzz * y).norm(), 0, 1e-9 * Mexp.norm());
}

/// A 10 m dish on a soft rotational spring about y_A through its centre,
/// everything else stiff, in a steady wind into the aperture; the
/// logarithmic decrement of the rotation after a 0.01 rad offset.
double rotationalDampingRatio(const std::string& panels, double U, double I, double k) {
    const std::string xml = R"(<robot name="rot" xmlns:bs="https://boresight.dev/urdf">
  <link name="base"/>
  <link name="dish"><inertial><mass value="1000"/><inertia ixx=")" + std::to_string(I) + R"(" iyy=")" +
                            std::to_string(I) + R"(" izz=")" + std::to_string(I) + R"(" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="pivot" type="fixed"><parent link="base"/><child link="dish"/><origin xyz="0 0 20"/></joint>
  <bs:compliance joint="pivot" stiffness="1e8 1e8 1e8 1e9 )" + std::to_string(k) + R"( 1e9"/>
  <bs:aero link="dish" model="dish" area="78.5398163397" length="10" )" + panels + R"(>
    <coefficients angle_deg="0 90 180" cx="-1.4 0.1 1.2" cn="0 0.4 0" cm="0 0 0"/></bs:aero>
</robot>)";
    model::ModelSpec spec = model::loadModelSpecFromString(xml, "rot", ".");
    AeroSettings as;
    as.airDensity = kRho;
    model::BuildOptions bo;
    bo.gravity = false;
    bo.extensions.push_back([&](model::BuiltSystem& bs) {
        SimTK::Force::Custom(bs.forces, new AeroForce(bs, std::make_shared<UniformWind>(SimTK::Vec3(-U, 0, 0)), as));
    });
    auto sys = model::buildSystem(spec, bo);
    SimTK::State s = sys->defaultState();
    const SimTK::MobilizedBody& b = sys->linkBody("dish");
    const double drag = 0.5 * kRho * U * U * 78.5398163397 * -1.4;   // along x_A
    b.setOneQ(s, 3, drag / 1e8);   // the steady translation (tx is q[3])
    b.setOneQ(s, 1, 0.01);         // ry
    SimTK::RungeKuttaMersonIntegrator integ(sys->system);
    integ.setAccuracy(1e-8);
    SimTK::TimeStepper ts(sys->system, integ);
    ts.initialize(s);
    std::vector<double> peaks;
    double prev2 = 0, prev = 0;
    const double period = 2 * M_PI / std::sqrt(k / I), dt = period / 200;
    for (int i = 1; i <= 2000 && peaks.size() < 6; ++i) {
        ts.stepTo(i * dt);
        const double x = b.getOneQ(integ.getState(), 1);
        if (i > 2 && prev > prev2 && prev > x && prev > 0) peaks.push_back(prev);
        prev2 = prev;
        prev = x;
    }
    EXPECT_GE(peaks.size(), 6u);
    if (peaks.size() < 2) return NAN;
    const double delta = std::log(peaks.front() / peaks.back()) / double(peaks.size() - 1);
    return delta / std::sqrt(4 * M_PI * M_PI + delta * delta);
}

TEST(DishPanels, RotationThroughTheAirDampsTheDish) {
    // Quasi-steady: a panel at z_A from the axis of rotation moves with
    // w z_A along x_A, so q_i = rho (U + w z_i)^2 / 2 and the moment about the
    // axis is -rho U |cx(0)| J w (J = pi R^4 / 4 of the aperture disc): a
    // rotational damper c = rho U |cx| J, zeta = c / (2 I w_n). With one
    // point at the centre of rotation the dish gets none.
    constexpr double kDampingTolerance = 0.10;   // issue 14: within 10 % of the quasi-steady prediction
    const double U = 20, I = 20000, k = I * std::pow(2 * M_PI * 1.0, 2), R = 5;
    const double c = kRho * U * 1.4 * M_PI * std::pow(R, 4) / 4;
    const double zetaTheory = c / (2 * I * std::sqrt(k / I));
    const double zetaPanels = rotationalDampingRatio(R"(rings="6" sectors="16")", U, I, k);
    EXPECT_NEAR(zetaPanels / zetaTheory, 1.0, kDampingTolerance) << "zeta " << zetaPanels << " vs " << zetaTheory;
    const double zetaOne = rotationalDampingRatio("", U, I, k);
    EXPECT_LT(std::abs(zetaOne), 0.02 * zetaTheory) << zetaOne;
}

TEST(DishPanels, FrozenLoadsOfAMovingDishEqualTheForceElements) {
    // The dish translating and turning (v + w x r at every panel, through the
    // air of a wind across it): the linear models' frozen loads with the
    // station's velocity and angular velocity give the force element's
    // resultant. Their relative-velocity part is what the modal solver
    // linearises into its damping matrix.
    model::ModelSpec spec = model::loadModelSpecFromString(
        dishModel(R"(rings="3" sectors="8")", R"(<bs:compliance joint="mount" stiffness="1e9 1e9 1e9 1e9 1e9 1e9"/>)"),
        "panels", ".");
    auto sys = model::buildSystem(spec);
    const UniformWind wind(SimTK::Vec3(-9, 4, 1));
    AeroInput in;
    in.wind = &wind;
    in.settings.airDensity = kRho;
    AeroForce f(*sys, [&](const SimTK::State&) { return &in; });
    SimTK::State s = sys->defaultState();
    const SimTK::MobilizedBody& b = sys->linkBody("dish");
    const double u[6] = {0.3, -0.2, 0.5, 0.4, -1.1, 0.7};   // rx ry rz (rad/s), tx ty tz (m/s) of the bushing
    for (int i = 0; i < 6; ++i) b.setOneU(s, i, u[i]);
    sys->system.realize(s, SimTK::Stage::Velocity);
    Loads moving;
    f.calcGroupLoads(s, &moving.force, &moving.moment);
    FrozenAeroLoads frozen(*sys, s);
    ASSERT_EQ(frozen.stations().size(), 1u);
    const FrozenAeroLoads::Station& st = frozen.stations()[0];
    const SimTK::Vec3 v = b.findStationVelocityInGround(s, st.p_BS), w = b.getBodyAngularVelocity(s);
    EXPECT_GT(w.norm(), 0.5);
    std::vector<double> L(6), G(6);
    frozen.calcLoads(wind, 0.0, in.settings, &v, L.data(), &w);
    frozen.calcGroupLoads(L.data(), G.data());
    const SimTK::Vec3 F(G[0], G[1], G[2]), M(G[3], G[4], G[5]);
    const double scale = moving.force.norm();
    EXPECT_NEAR((F - moving.force).norm(), 0, 1e-9 * scale);
    EXPECT_NEAR((M - moving.moment).norm(), 0, 1e-9 * scale * 50);
    // Without the angular velocity the frozen loads miss the rotation's share.
    frozen.calcLoads(wind, 0.0, in.settings, &v, L.data(), nullptr);
    frozen.calcGroupLoads(L.data(), G.data());
    EXPECT_GT((SimTK::Vec3(G[3], G[4], G[5]) - moving.moment).norm(), 1e-3 * scale);
}

TEST(DishPanels, BadLayoutsAreRefused) {
    const char* bad[][2] = {{R"(rings="0")", "rings"},
                            {R"(rings="2")", "sectors"},
                            {R"(sectors="2")", "sectors"},
                            {R"(rings="3" sectors="500")", "sectors"},
                            {R"(rings="1.5" sectors="4")", "rings"}};
    for (const auto& b : bad) {
        try {
            model::loadModelSpecFromString(dishModel(b[0]), "panels", ".");
            FAIL() << b[0] << " accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(b[1]), std::string::npos) << e.what();
        }
    }
    const std::string bluff = R"(<robot name="b" xmlns:bs="https://boresight.dev/urdf"><link name="box"/>
  <bs:aero link="box" model="bluff" area="4" length="2" rings="3">
    <coefficients angle_deg="0 360" cx="1 1" cy="0 0" cz="0 0" cmx="0 0" cmy="0 0" cmz="0 0"/></bs:aero></robot>)";
    EXPECT_THROW(model::loadModelSpecFromString(bluff, "b", "."), InputError);
}

}  // namespace
}  // namespace boresight::wind
