// Best-fit paraboloid of a displaced surface: rigid motions recovered exactly,
// a homologous deformation gives a focal change and no pointing, the beam
// deviation factor, aperture area weights, under-determined point sets.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "src/pointing/paraboloid_fit.hpp"

namespace boresight::pointing {
namespace {

using SimTK::Vec3;

constexpr double kF = 17.5, kD = 50.0;
constexpr double kExact = 1e-12;         // relative: the fit is exact for displacements in its span
constexpr double kAreaTol = 0.01;        // grid estimate of cell areas (400 x 400 cells)

/// Points on the nominal paraboloid: rings of radius R k / rings, `perRing` azimuths.
std::vector<Vec3> polarGrid(int rings, int perRing, double phase = 0.1) {
    std::vector<Vec3> p;
    for (int k = 1; k <= rings; ++k) {
        const double r = 0.5 * kD * k / rings;
        for (int a = 0; a < perRing; ++a) {
            const double phi = 2 * SimTK::Pi * a / perRing + phase * k;
            const double x = r * std::cos(phi), y = r * std::sin(phi);
            p.emplace_back(x, y, (x * x + y * y) / (4 * kF));
        }
    }
    return p;
}

ParaboloidFit equalWeightFit(const std::vector<Vec3>& p) { return ParaboloidFit(p, std::vector<double>(p.size(), 1.0), kF); }

TEST(ParaboloidFit, RigidMotionOfThePointsIsRecoveredExactly) {
    const std::vector<Vec3> p = polarGrid(5, 12);
    const ParaboloidFit fit = equalWeightFit(p);
    const Vec3 t(2e-3, -1.5e-3, 0.7e-3), theta(3e-5, -2e-5, 4e-5);  // theta_z is invisible on a paraboloid
    std::vector<Vec3> u;
    for (const Vec3& q : p) u.push_back(t + SimTK::cross(theta, q));
    const ParaboloidParameters b = fit.fit(u);
    const ParaboloidMotion m = toMotion(b);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(m.translation[k], t[k], kExact * t.norm()) << k;
    EXPECT_NEAR(m.tilt[0], theta[0], kExact * theta.norm());
    EXPECT_NEAR(m.tilt[1], theta[1], kExact * theta.norm());
    EXPECT_NEAR(m.focalChange, 0, kExact * t.norm());
    EXPECT_NEAR(fit.residualRms(u, b), 0, kExact * t.norm());
}

TEST(ParaboloidFit, HomologousDeformationGivesAFocalChangeAndNoPointing) {
    const std::vector<Vec3> p = polarGrid(6, 16);
    const ParaboloidFit fit = equalWeightFit(p);
    // The exact surface of another paraboloid, focal length f + df, whose
    // vertex moved 1 mm along the axis: each point moves along z at fixed (x, y).
    const double df = 5e-3, shift = 1e-3;
    std::vector<Vec3> u;
    for (const Vec3& q : p) {
        const double rr = q[0] * q[0] + q[1] * q[1];
        u.emplace_back(0, 0, shift + rr / (4 * (kF + df)) - rr / (4 * kF));
    }
    const ParaboloidMotion m = toMotion(fit.fit(u));
    // First order in df: the fit recovers df f / (f + df) (the linearised
    // homologous field -z df / f meets the exact one to O(df^2)).
    EXPECT_NEAR(m.focalChange, df, 1e-3 * df);
    EXPECT_NEAR(m.translation[2], shift, 1e-3 * shift);
    EXPECT_NEAR(m.translation[0], 0, 1e-15);
    EXPECT_NEAR(m.translation[1], 0, 1e-15);
    EXPECT_NEAR(m.tilt[0], 0, 1e-15);
    EXPECT_NEAR(m.tilt[1], 0, 1e-15);
    // No pointing: the chief-ray equivalent motion has no rotation and no lateral shift.
    const SimTK::Transform X = chiefRayEquivalentMotion(m, kF, beamDeviationFactor(kF, kD, 0.36));
    EXPECT_NEAR(X.p()[0], 0, 1e-15);
    EXPECT_NEAR(X.p()[1], 0, 1e-15);
    EXPECT_NEAR((X.R().col(2).asVec3() - Vec3(0, 0, 1)).norm(), 0, 1e-15);
}

TEST(ParaboloidFit, ResidualIsTheWeightedRmsOfWhatTheFitCannotTake) {
    const std::vector<Vec3> p = polarGrid(5, 12);
    const ParaboloidFit fit = equalWeightFit(p);
    // Astigmatism, cos(2 phi) r^2: orthogonal (equal weights, whole rings)
    // to every fit parameter, so the fit returns zero and the residual is its RMS.
    std::vector<Vec3> u;
    double s2 = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double e = 1e-4 * (p[i][0] * p[i][0] - p[i][1] * p[i][1]) / (0.25 * kD * kD);
        u.push_back(e * fit.normal(static_cast<int>(i)));
        s2 += e * e;
    }
    const ParaboloidParameters b = fit.fit(u);
    EXPECT_LT(b.cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_NEAR(fit.residualRms(u, b), std::sqrt(s2 / p.size()), kExact * 1e-4);
}

TEST(ParaboloidFit, BeamDeviationFactorOfTheBrief) {
    // (1 + k (D/4f)^2) / (1 + (D/4f)^2): BRIEF.md quotes about 0.78 at f/D = 0.35.
    const double a2 = std::pow(kD / (4 * kF), 2);
    EXPECT_NEAR(beamDeviationFactor(kF, kD, 0.36), (1 + 0.36 * a2) / (1 + a2), 1e-15);
    EXPECT_NEAR(beamDeviationFactor(kF, kD, 0.36), 0.78, 0.01);
    EXPECT_NEAR(beamDeviationFactor(1e6, kD, 0.36), 1.0, 1e-8);  // a slow focus: geometric
}

TEST(ParaboloidFit, ChiefRayEquivalentMotionOfADecentreAndATilt) {
    const double bdf = 0.8;
    ParaboloidMotion m;
    m.translation = Vec3(1e-3, 0, 0);
    const SimTK::Transform X = chiefRayEquivalentMotion(m, kF, bdf);
    EXPECT_NEAR(X.p()[0], bdf * 1e-3, 1e-18);  // the trace turns by t / f: BDF t / f
    ParaboloidMotion tilt;
    tilt.tilt = SimTK::Vec2(0, 2e-5);          // about y: the axis leans towards +x
    const SimTK::Transform Y = chiefRayEquivalentMotion(tilt, kF, bdf);
    // 2 theta (trace) + x / f = (1 + BDF) theta  ->  x = -(1 - BDF) f theta.
    EXPECT_NEAR(Y.p()[0], -(1 - bdf) * kF * 2e-5, 1e-15);
    EXPECT_NEAR(Y.R().col(2)[0], 2e-5, 1e-12);
}

TEST(ParaboloidFit, AreaWeightsFollowTheAnnuli) {
    // Rings at radii R (k - 0.5) / n: each ring's cells are the annulus
    // between R (k - 1) / n and R k / n (nearest-point cells on whole rings).
    const int rings = 5, perRing = 24;
    std::vector<Vec3> p;
    for (int k = 1; k <= rings; ++k)
        for (int a = 0; a < perRing; ++a) {
            const double r = 0.5 * kD * (k - 0.5) / rings, phi = 2 * SimTK::Pi * a / perRing;
            p.emplace_back(r * std::cos(phi), r * std::sin(phi), 0);
        }
    const std::vector<double> w = apertureAreaWeights(p, kD);
    double total = 0;
    for (double x : w) total += x;
    EXPECT_NEAR(total, SimTK::Pi * 0.25 * kD * kD, kAreaTol * total);
    for (int k = 1; k <= rings; ++k) {
        double ring = 0;
        for (int a = 0; a < perRing; ++a) ring += w[(k - 1) * perRing + a];
        const double r0 = 0.5 * kD * (k - 1) / rings, r1 = 0.5 * kD * k / rings;
        EXPECT_NEAR(ring, SimTK::Pi * (r1 * r1 - r0 * r0), 2 * kAreaTol * ring) << "ring " << k;
    }
}

TEST(ParaboloidFit, UnderdeterminedPointSetsAreRefused) {
    EXPECT_THROW(equalWeightFit(polarGrid(1, 5)), std::invalid_argument);   // fewer than 6 points
    EXPECT_THROW(equalWeightFit(polarGrid(1, 12)), std::invalid_argument);  // one ring: tz, df and tilts/shifts confounded
    const std::vector<Vec3> p = polarGrid(3, 8);
    EXPECT_THROW(ParaboloidFit(p, std::vector<double>(p.size() - 1, 1.0), kF), std::invalid_argument);
    std::vector<double> w(p.size(), 1.0);
    w[3] = std::nan("");
    EXPECT_THROW(ParaboloidFit(p, w, kF), std::invalid_argument);
    EXPECT_NO_THROW(equalWeightFit(p));
}

}  // namespace
}  // namespace boresight::pointing
