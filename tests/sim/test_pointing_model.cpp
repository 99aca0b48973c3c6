// The pointing model (docs/pointing.md, "Pointing model"): the gravity sag
// against elevation from equilibria, fitted by constant + cos + sin terms;
// what a run reports after it. Checks: the nodes; the fit follows the
// equilibria and azimuth does not matter; at a fixed pose the corrected
// dynamic PE equals the raw one and the corrected static PE is what the
// gravity sag leaves; a slow elevation sweep's dynamic PE, nearly all gravity
// sag, is removed to < 1 % (issue 15).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "src/common/units.hpp"
#include "src/linear/mechanics.hpp"
#include "src/model/parser.hpp"
#include "src/sim/pointing_model.hpp"
#include "src/sim/run_case.hpp"
#include "src/sim/telescope.hpp"
#include "support/test_util.hpp"

namespace boresight::sim {
namespace {

using units::arcsecToRad;
using units::degToRad;
using units::radToArcsec;

constexpr double kEquilibriumPe = 1e-10;     // rad: PE of two equilibria that should agree (Newton tolerance 1e-11)
constexpr double kSameFigure = 1e-9;         // relative: a constant subtracted leaves the RMS as it was
constexpr double kSweepRemoved = 0.01;       // the "< 1 % of the raw dynamic PE"

std::shared_ptr<const TelescopeSystem> miniTelescope() {
    return std::make_shared<const TelescopeSystem>(std::make_shared<const model::ModelSpec>(
        model::loadModelSpec(testing::sourcePath("models/mini/mini.urdf"))));
}

TEST(PointingModel, NodesSpanTheRangeAtMostTenDegreesApart) {
    const std::vector<double> n = pointingModelNodes(degToRad(5), degToRad(90));
    ASSERT_EQ(n.size(), 10u);
    EXPECT_DOUBLE_EQ(n.front(), degToRad(5));
    EXPECT_DOUBLE_EQ(n.back(), degToRad(90));
    for (std::size_t i = 1; i < n.size(); ++i) EXPECT_LE(n[i] - n[i - 1], degToRad(10) + 1e-12);
    EXPECT_EQ(pointingModelNodes(degToRad(0), degToRad(90)).size(), 10u);   // exactly 10 deg apart
    EXPECT_EQ(pointingModelNodes(degToRad(40), degToRad(45)).size(), 4u);   // at least four
}

TEST(PointingModel, FollowsTheEquilibriaAndNotTheAzimuth) {
    const auto tel = miniTelescope();
    const PointingModel& pm = tel->pointingModel();
    ASSERT_GE(pm.nodeElevation.size(), 4u);
    // The sag changes with elevation (else the checks below say nothing) ...
    double lo = 1e9, hi = -1e9;
    for (const auto& pe : pm.nodePe) {
        lo = std::min(lo, pe.el);
        hi = std::max(hi, pe.el);
    }
    ASSERT_GT(hi - lo, arcsecToRad(1.0));
    // ... and the three terms follow it (a linear-elastic structure: exact
    // but for geometric nonlinearity).
    EXPECT_LT(pm.maxFitResidual, 1e-3 * (hi - lo));
    for (std::size_t i = 0; i < pm.nodeElevation.size(); ++i) {
        EXPECT_NEAR(pm.at(pm.nodeElevation[i]).el, pm.nodePe[i].el, pm.maxFitResidual * (1 + 1e-9));
        EXPECT_NEAR(pm.at(pm.nodeElevation[i]).xel, pm.nodePe[i].xel, pm.maxFitResidual * (1 + 1e-9));
    }
    // Another azimuth: the same sag (vertical azimuth axis).
    const std::size_t k = pm.nodeElevation.size() / 2;
    linear::Equilibrium eq = linear::findEquilibrium(tel->built(), {degToRad(130), pm.nodeElevation[k]});
    tel->built().system.realize(eq.state, SimTK::Stage::Velocity);
    const pointing::SkyOffset pe = pointing::pointingError(
        pointing::traceChiefRay(tel->built(), tel->optics(), eq.state).direction, degToRad(130), pm.nodeElevation[k]);
    EXPECT_NEAR(pe.el, pm.nodePe[k].el, kEquilibriumPe);
    EXPECT_NEAR(pe.xel, pm.nodePe[k].xel, kEquilibriumPe);
}


RunResult runTracking(const testing::TempDir& dir, const std::string& name, const std::string& excitation) {
    const auto c = dir.write(name + ".yaml", "name: " + name + "\nmodel: sag.urdf\ntype: tracking\nduration_s: 4\n"
                                             "settling_s: 1\npose: {azimuth_deg: 10, elevation_deg: 40}\n"
                                             "output: {frames_hz: 0}\n" + excitation);
    CaseRun run = runCase(loadCase(c.string()));
    EXPECT_TRUE(run.result.ok()) << run.result.error;
    return std::move(run.result);
}

TEST(PointingModel, AtAFixedPoseOnlyTheStaticValueChanges) {
    testing::TempDir dir;
    testing::writeMiniWithoutLegs(dir, "sag.urdf", false);   // sags 4.6" cos EL on the BUS mount
    // Holding the pose: the static PE is the sag, and the pointing model
    // removes it to its fit residual.
    const RunResult hold = runTracking(dir, "hold", "");
    ASSERT_LT(hold.total.el.staticValue, arcsecToRad(-1.0));
    EXPECT_LT(std::abs(hold.totalCorrected.el.staticValue), hold.pointingModel.maxFitResidual + arcsecToRad(1e-4));
    EXPECT_LT(std::abs(hold.residualCorrected.el.staticValue), hold.pointingModel.maxFitResidual + arcsecToRad(1e-4));
    // A torque step on the BUS: a constant is subtracted, the RMS and the
    // peak are those of the raw PE.
    const RunResult step = runTracking(dir, "step", "excitation:\n  - {type: torque_step, link: bus, axis: [0, 1, 0], "
                                                    "torque_nm: 2.0e4, time_s: 1.5}\n");
    const pointing::SkyOffset model = step.pointingModel.at(degToRad(40));
    ASSERT_GT(step.total.el.dynamic, arcsecToRad(0.01));
    EXPECT_NEAR(step.totalCorrected.el.dynamic, step.total.el.dynamic, kSameFigure * step.total.el.dynamic);
    EXPECT_NEAR(step.totalCorrected.el.peak, step.total.el.peak, kSameFigure * step.total.el.peak);
    EXPECT_NEAR(step.totalCorrected.el.staticValue, step.total.el.staticValue - model.el, arcsecToRad(1e-9));
    EXPECT_NEAR(step.residualCorrected.el.staticValue, step.residual.el.staticValue - model.el, arcsecToRad(1e-9));
    // A 3" command sine: each sample's commanded elevation is what is
    // subtracted; over 3" the model moves by ~1e-4" (4.6" sin 40 x 1.5e-5).
    const RunResult sine = runTracking(dir, "sine", "excitation:\n  - {type: command_sine, axis: el, "
                                                    "amplitude_arcsec: 3, frequency_hz: 0.7, start_s: 0}\n");
    ASSERT_GT(sine.total.el.dynamic, arcsecToRad(0.1));
    EXPECT_NEAR(sine.totalCorrected.el.dynamic, sine.total.el.dynamic, 1e-3 * sine.total.el.dynamic);
    EXPECT_NEAR(sine.totalCorrected.el.staticValue, sine.total.el.staticValue - model.el, arcsecToRad(1e-3));
}

TEST(PointingModel, RemovesTheSagOfASlowElevationSweep) {
    testing::TempDir dir;
    testing::writeMiniWithoutLegs(dir, "sag.urdf", false);   // sags 4.6" cos EL on the BUS mount
    // 20 -> 60 deg at 0.1 deg/s, azimuth held.
    std::ostringstream csv;
    csv << "time_s,az_deg,el_deg\n";
    for (int i = 0; i <= 400; i += 5) csv << i << ",10," << 20.0 + 0.1 * i << "\n";
    dir.write("sweep.csv", csv.str());
    // The scan starts and ends at rest at the pose (40 deg), 20 deg from the
    // file's ends: the statistics window leaves out the ramp-in from the pose
    // to 20 deg (done by t = 8 s) and the run stops before the move back.
    const auto c = dir.write("sweep.yaml", "name: sweep\nmodel: sag.urdf\ntype: scan\nsettling_s: 15\nduration_s: 400\n"
                                           "pose: {azimuth_deg: 10, elevation_deg: 40}\n"
                                           "output: {frames_hz: 0, rate_hz: 10}\n"
                                           "scan: {pattern: file, file: sweep.csv, ramp_s: auto, feedforward: true}\n");
    const CaseRun run = runCase(loadCase(c.string()));
    const RunResult& r = run.result;
    ASSERT_TRUE(r.ok()) << r.error;
    // The raw dynamic PE is the sag's change over 40 deg of elevation ...
    ASSERT_GT(r.total.el.dynamic, arcsecToRad(0.3));
    // ... which the pointing model removes.
    EXPECT_LT(r.totalCorrected.el.dynamic, kSweepRemoved * r.total.el.dynamic)
        << "raw " << radToArcsec(r.total.el.dynamic) << "\", corrected " << radToArcsec(r.totalCorrected.el.dynamic);
    std::cout << "elevation sweep 20-60 deg at 0.1 deg/s: dynamic EL PE raw " << radToArcsec(r.total.el.dynamic)
              << "\", after the pointing model " << radToArcsec(r.totalCorrected.el.dynamic) << "\"\n";
}

}  // namespace
}  // namespace boresight::sim
