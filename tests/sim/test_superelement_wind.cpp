// Wind on a flexible dish loaded at its superelement's output points
// (docs/wind-loads.md, "Panels on a superelement"), in the time domain: the
// 8 m dish of tests/support/dish_model.hpp on its elevation structure under a
// steady + turbulent wind. The wind excites the dish's modes (the residual
// grows against the same dish loaded by rigid-dish panels); the nonlinear run
// and the modal solver agree; a very stiff dish gives the loads and the
// pointing of the rigid-dish panels; a bad element stops the run with exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

#include "src/sim/run_case.hpp"
#include "support/dish_model.hpp"
#include "support/test_util.hpp"

namespace boresight {
namespace {

constexpr double kSolverTol = 0.02;       // nonlinear vs modal: dynamic PE and residual, relative
constexpr double kStiffLimitTol = 0.02;   // stiff dish vs rigid-dish panels: dynamic PE and loads, relative
constexpr double kStifferLimitTol = 0.002;  // the same at x1e4 (modal solver)
constexpr double kLoadTol = 1e-3;         // stiff dish vs rigid-dish panels: mean loads, relative

const char* const kTable = R"(<coefficients angle_deg="0 30 60 90 120 150 180" cx="-1.45 -1.30 -0.85 0.10 0.75 1.10 1.20"
                  cn="0 0.25 0.45 0.35 0.30 0.20 0" cm="0 0.06 0.12 0.05 -0.06 -0.05 0"/>)";

/// The dish of test_superelement_runs.cpp (5 t elevation structure, 1 %
/// modal damping) with a dish element of `layout` on the elevation link.
std::string model(const std::string& layout, double stiffness = 1) {
    testing::DishModelOptions o = testing::servoDishOptions();
    o.stiffness = stiffness;
    std::ostringstream ss;
    ss.precision(17);
    ss << "  <bs:aero link=\"el_structure\" model=\"dish\" area=\"" << M_PI * 16 << "\" length=\"8\" " << layout << ">"
       << kTable << "</bs:aero>\n";
    o.extraXml = ss.str();
    return testing::dishModel(o);
}

/// A tracking case at EL 45 under 12 m/s of synthetic wind from 40 deg off
/// the boresight; `wind` adds keys to the wind section.
std::string caseText(const std::string& solver, const std::string& wind = "", double duration = 20) {
    std::ostringstream ss;
    ss << "name: dish-wind\nmodel: dish.urdf\ntype: tracking\npose: {azimuth_deg: 0, elevation_deg: 45}\n"
       << "duration_s: " << duration << "\nsettling_s: " << std::min(6.0, duration / 2) << "\nseed: 5\nsolver: " << solver
       << "\nmodal: {cutoff_hz: 1000}\noutput: {frames_hz: 0}\n"
       << "wind: {source: synthetic, speed_ms: 12, angle_of_attack_deg: 40, ramp_s: 3" << wind << "}\n";
    return ss.str();
}

sim::CaseRun run(testing::TempDir& dir, const std::string& modelXml, const std::string& caseYaml,
                 const std::string& name) {
    dir.write("dish.urdf", modelXml);
    dir.write("control.yaml", testing::kDishControl);
    const auto path = dir.write(name + ".yaml", caseYaml);
    sim::CaseRun r = sim::runCase(sim::loadCase(path.string()));
    EXPECT_TRUE(r.result.ok()) << name << ": " << r.result.error;
    std::cout << "[ measured ] " << name << ": pe xel/el dynamic " << r.result.total.xel.dynamic * 206264.806 << " / "
              << r.result.total.el.dynamic * 206264.806 << " arcsec, residual " << r.result.residual.xel.dynamic * 206264.806
              << " / " << r.result.residual.el.dynamic * 206264.806 << " arcsec, wall " << r.result.wallS << " s for "
              << r.result.simulatedS << " s\n";
    return r;
}

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(a), std::abs(b)); }

double meanFrom(const std::vector<double>& x, const std::vector<double>& t, double t0) {
    double s = 0;
    int n = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (t[i] >= t0) {
            s += x[i];
            ++n;
        }
    return s / n;
}

double rmsFrom(const std::vector<double>& x, const std::vector<double>& t, double t0) {
    const double m = meanFrom(x, t, t0);
    double s = 0;
    int n = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (t[i] >= t0) {
            s += (x[i] - m) * (x[i] - m);
            ++n;
        }
    return std::sqrt(s / n);
}

TEST(SuperelementWind, OutputPointLoadsExciteTheDishAndBothSolversAgree) {
    testing::TempDir dir;
    const std::string points = "superelement=\"bus\" outputs=\"m1_*\"";
    const sim::CaseRun nl = run(dir, model(points), caseText("nonlinear"), "points-nonlinear");
    const sim::CaseRun md = run(dir, model(points), caseText("modal"), "points-modal");
    for (const auto& [what, a, b] :
         {std::tuple<const char*, double, double>{"pe xel", nl.result.total.xel.dynamic, md.result.total.xel.dynamic},
          {"pe el", nl.result.total.el.dynamic, md.result.total.el.dynamic},
          {"residual xel", nl.result.residual.xel.dynamic, md.result.residual.xel.dynamic},
          {"residual el", nl.result.residual.el.dynamic, md.result.residual.el.dynamic}}) {
        ASSERT_GT(a, 0) << what;
        EXPECT_LT(rel(a, b), kSolverTol) << what << ": nonlinear " << a << ", modal " << b;
    }
    // The same dish loaded by rigid-dish panels (forces on the elevation
    // link only, none on the modes): the residual of the wind-driven
    // deformation is far smaller.
    const sim::CaseRun rigid = run(dir, model("rings=\"4\" sectors=\"8\""), caseText("nonlinear"), "rings-nonlinear");
    EXPECT_GT(nl.result.residual.el.dynamic, 3 * rigid.result.residual.el.dynamic);
    EXPECT_GT(nl.result.residual.xel.dynamic, 3 * rigid.result.residual.xel.dynamic);
}

TEST(SuperelementWind, AStiffDishGivesTheLoadsAndPointingOfRigidDishPanels) {
    // A wind uniform over the structure (no shear, no frozen-turbulence
    // delay), steady + turbulent: at rest the output points and the rigid
    // panels give the same loads exactly; the stiff dish hardly deforms, so
    // the recorded loads and the pointing error agree.
    testing::TempDir dir;
    const std::string uniform = ", shear_exponent: 0, frozen_turbulence: false";
    const double stiffness = 100;
    const sim::CaseRun a = run(dir, model("superelement=\"bus\" outputs=\"m1_*\"", stiffness),
                               caseText("nonlinear", uniform, 12), "stiff-points");
    const sim::CaseRun b = run(dir, model("rings=\"4\" sectors=\"8\"", stiffness), caseText("nonlinear", uniform, 12),
                               "stiff-rings");
    const auto& ta = a.result.recording.channel("t");
    for (const char* c : {"fx", "fz", "my"}) {
        const std::string name = std::string("aero_el_structure_") + c;
        const auto& xa = a.result.recording.channel(name);
        const auto& xb = b.result.recording.channel(name);
        ASSERT_EQ(xa.size(), xb.size());
        const double ma = meanFrom(xa, ta, 6), mb = meanFrom(xb, ta, 6);
        const double ra = rmsFrom(xa, ta, 6), rb = rmsFrom(xb, ta, 6);
        std::cout << "[ measured ] " << name << ": mean " << ma << " vs " << mb << ", rms " << ra << " vs " << rb << "\n";
        EXPECT_LT(rel(ma, mb), kLoadTol) << name;
        EXPECT_LT(rel(ra, rb), kStiffLimitTol) << name;
    }
    // Measured: 1.7 % (xel) and 0.4 % (el) apart: the dish at x100 still
    // deforms (residual 0.03 arcsec against 0.001 for the rigid panels).
    EXPECT_LT(rel(a.result.total.xel.dynamic, b.result.total.xel.dynamic), kStiffLimitTol);
    EXPECT_LT(rel(a.result.total.el.dynamic, b.result.total.el.dynamic), kStiffLimitTol);
    EXPECT_LT(rel(a.result.total.el.staticValue, b.result.total.el.staticValue), kStiffLimitTol);
    // Stiffer still, with the modal solver (its modes above the cut-off
    // enter by their static correction): the gap closes as 1 / stiffness.
    const sim::CaseRun am = run(dir, model("superelement=\"bus\" outputs=\"m1_*\"", 1e4),
                                caseText("modal", uniform, 12), "stiffer-points-modal");
    const sim::CaseRun bm = run(dir, model("rings=\"4\" sectors=\"8\"", 1e4), caseText("modal", uniform, 12),
                                "stiffer-rings-modal");
    EXPECT_LT(rel(am.result.total.xel.dynamic, bm.result.total.xel.dynamic), kStifferLimitTol);
    EXPECT_LT(rel(am.result.total.el.dynamic, bm.result.total.el.dynamic), kStifferLimitTol);
    EXPECT_LT(rel(am.result.total.el.staticValue, bm.result.total.el.staticValue), kStifferLimitTol);
}

TEST(SuperelementWind, ABadElementStopsTheRunWithExitTwoNamingTheFileAndLine) {
    testing::TempDir dir;
    dir.write("dish.urdf", model("superelement=\"bus\" outputs=\"panel_*\""));
    dir.write("control.yaml", testing::kDishControl);
    const auto path = dir.write("case.yaml", caseText("nonlinear", "", 1));
    const testing::CliResult r = testing::runCli({"run", path.string(), "--out", (dir / "out").string()});
    EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("dish.urdf: line "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("no output point of superelement 'bus' matches outputs=\"panel_*\""), std::string::npos)
        << r.err;
}

}  // namespace
}  // namespace boresight
