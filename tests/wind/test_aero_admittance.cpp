// Aerodynamic admittance of a 50 m dish of panels (issue 14): the drag
// spectrum of the panels under a spatially coherent gust field, relative to
// the one-point load, against Davenport's admittance of a flat plate.
//
// The gust field has Davenport's exponential coherence, separable across the
// wind: coh(f, dy, dz) = exp(-k f |dy| / U) exp(-k f |dz| / U). For loads
// linear in the gusts (small u against U) the load spectrum is then exactly
// S_F(f) = g^T C(f) g S_u(f), with g_i the drag of the dish per m/s of gust
// at panel i (the force element's panel formula) and C(f) the
// coherence matrix of the panel points; the one-point load has
// S_F1 = g_0^2 S_u. The ratio is the admittance of the panel model; for a
// square plate of side B with this coherence Davenport's is
// chi^2 = J(eta)^2, J(eta) = 2 / eta^2 (eta - 1 + exp(-eta)), eta = k f B / U
// (A. G. Davenport, "The application of statistical concepts to the wind
// loading of structures", Proc. ICE 19, 1961). The disc is compared with the
// square of the same area (at 0.5 Hz, where the panels resolve the
// coherence, the two differ by 1.4 %; at 3 Hz the 24 x 96 panels give 17 %
// more than Davenport: the panel spacing against U / (k f) = 0.8 m).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "src/model/builder.hpp"
#include "src/model/parser.hpp"
#include "wind/aero.hpp"
#include "wind/frozen_aero.hpp"

namespace boresight::wind {
namespace {

constexpr double kRho = 0.74;
constexpr double kAdmittanceTolerance = 0.20;   // issue 14: within 20 % at 0.5-3 Hz
constexpr double kDecay = 8;                    // Davenport's coherence decay across the wind (7-10)
constexpr double kMeanSpeed = 20;               // m/s

std::string discModel(const std::string& panels) {
    return R"(<robot name="disc" xmlns:bs="https://boresight.dev/urdf">
  <link name="base"/>
  <link name="dish"><inertial><mass value="1000"/><inertia ixx="1000" iyy="1000" izz="1000" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="mount" type="fixed"><parent link="base"/><child link="dish"/><origin xyz="0 0 30"/></joint>
  <bs:aero link="dish" model="dish" area="1963.4954084936" length="50" )" +
           panels + R"(>
    <coefficients angle_deg="0 30 60 90 120 150 180" cx="-1.45 -1.30 -0.85 0.10 0.75 1.10 1.20"
                  cn="0 0.25 0.45 0.35 0.30 0.20 0" cm="0 0.06 0.12 0.05 -0.06 -0.05 0"/></bs:aero>
</robot>)";
}

/// Drag (N, along -x) per m/s of gust along the wind at each panel of the
/// layout (panel by panel, the panel formula of the force element), and the
/// panel centroids (site frame). The mean wind U blows into the aperture.
std::vector<double> dragInfluence(const std::string& panels, std::vector<SimTK::Vec3>& points) {
    model::ModelSpec spec = model::loadModelSpecFromString(discModel(panels), "disc", ".");
    auto sys = model::buildSystem(spec);
    SimTK::State s = sys->defaultState();
    sys->system.realize(s, SimTK::Stage::Velocity);
    points = FrozenAeroLoads(*sys, s).windPoints();
    const model::AeroSpec& a = spec.aero[0];
    const SimTK::Rotation R_GA = sys->linkBody("dish").getBodyRotation(s) * a.X_LA.R();
    constexpr double kGust = 0.01;   // m/s
    const SimTK::Vec3 up(-(kMeanSpeed + kGust), 0, 0), down(-(kMeanSpeed - kGust), 0, 0);
    std::vector<double> g;
    if (a.rings * a.sectors == 1) {
        SimTK::Vec3 Fp, Fm, M;
        calcElementLoad(a, R_GA, up, kRho, Fp, M);
        calcElementLoad(a, R_GA, down, kRho, Fm, M);
        g.push_back(-(Fp[0] - Fm[0]) / (2 * kGust));
        return g;
    }
    for (const DishPanel& p : makeDishPanels(a))
        g.push_back(-(calcDishPanelForce(a, p, R_GA, up, kRho)[0] - calcDishPanelForce(a, p, R_GA, down, kRho)[0]) /
                    (2 * kGust));
    // The panels of the force element see the same wind, in the same order,
    // as the frozen loads' wind points (checked against AeroForce in
    // test_aero_panels.cpp).
    return g;
}

double davenportSquarePlate(double f, double side) {
    const double eta = kDecay * f * side / kMeanSpeed;
    const double J = 2 / (eta * eta) * (eta - 1 + std::exp(-eta));
    return J * J;
}

TEST(DishPanels, AdmittanceOfA50mDiscFollowsDavenport) {
    std::vector<SimTK::Vec3> points, centre;
    const std::vector<double> g = dragInfluence(R"(rings="24" sectors="96")", points);
    const std::vector<double> g0 = dragInfluence("", centre);
    ASSERT_EQ(g.size(), 2304u);
    ASSERT_EQ(g0.size(), 1u);
    // Linearised drag per m/s: rho U |cx(0)| A, shared by the panels.
    const double area = 1963.4954084936;
    EXPECT_NEAR(g0[0], kRho * kMeanSpeed * 1.45 * area, 1e-4 * g0[0]);
    double sum = 0;
    for (double gi : g) sum += gi;
    EXPECT_NEAR(sum, g0[0], 1e-6 * g0[0]);
    const std::size_t n = g.size();
    for (double f : {0.5, 1.0, 2.0, 3.0}) {
        const double a = kDecay * f / kMeanSpeed;
        double gCg = 0;
        for (std::size_t i = 0; i < n; ++i) {
            gCg += g[i] * g[i];
            for (std::size_t j = i + 1; j < n; ++j) {
                const SimTK::Vec3 d = points[i] - points[j];
                gCg += 2 * g[i] * g[j] * std::exp(-a * (std::abs(d[1]) + std::abs(d[2])));
            }
        }
        const double chi2 = gCg / (g0[0] * g0[0]);
        const double published = davenportSquarePlate(f, std::sqrt(area));
        EXPECT_NEAR(chi2 / published, 1.0, kAdmittanceTolerance)
            << f << " Hz: panels " << chi2 << ", Davenport " << published;
        // The one-point load has no admittance at all: 1 at every frequency.
        EXPECT_LT(chi2, 0.05);
    }
}

}  // namespace
}  // namespace boresight::wind
