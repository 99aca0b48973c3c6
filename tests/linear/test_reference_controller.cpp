// The reference controller (models/atlast50/control.yaml) against the
// published targets of BRIEF.md at EL 20/60/90: phase margin +-5 deg, gain
// margin +-2 dB, bandwidth +-10 %: all 18 targets (the elevation gain margin
// since the elevation velocity-loop integral corner was lowered, see
// models/atlast50/README.md, "Controller").
#include <gtest/gtest.h>

#include <cmath>

#include "controllers/control_config.hpp"
#include "src/linear/loop_analysis.hpp"
#include "src/model/parser.hpp"
#include "support/test_util.hpp"

namespace boresight::linear {
namespace {

constexpr double kResponseTolRel = 1e-8;  // closed loop from the loop analysis vs formed from L

struct Target {
    const char* axis;
    double el, pm, gm, bw;
};

const Target kTargets[] = {{"az", 20, 74.3, 12.4, 1.6},  {"az", 60, 73.0, 12.5, 1.6},  {"az", 90, 72.3, 11.5, 1.5},
                           {"el", 20, 61.9, 25.1, 1.18}, {"el", 60, 63.0, 25.7, 1.18}, {"el", 90, 63.0, 25.3, 1.18}};

constexpr double kPmTol = 5.0, kGmTol = 2.0, kBwTol = 0.10;

TEST(ReferenceController, MeetsThePublishedTargets) {
    model::ModelSpec spec = model::loadModelSpec(testing::sourcePath("models/atlast50/atlast50.urdf"));
    auto sys = model::buildSystem(spec);
    control::ControlConfig control = control::loadControlConfig(testing::sourcePath("models/atlast50/control.yaml"));
    for (const Target& t : kTargets) {
        LoopAnalysisOptions o;
        o.points = 10;
        LoopAnalysis a = analyzeAxisLoop(*sys, control, {0.0, t.el * M_PI / 180}, t.axis, o);
        ASSERT_TRUE(lti::isStable(a.closed.closedLoop)) << t.axis << " EL " << t.el;
        EXPECT_NEAR(a.margins.phaseMarginDeg, t.pm, kPmTol) << t.axis << " EL " << t.el;
        EXPECT_NEAR(a.bandwidthHz / t.bw, 1.0, kBwTol) << t.axis << " EL " << t.el;
        EXPECT_NEAR(a.margins.gainMarginDb, t.gm, kGmTol) << t.axis << " EL " << t.el;
    }
}

TEST(ReferenceController, ClosedLoopEqualsLOverOnePlusL) {
    // T is computed as L/(1+L) from the velocity-loop factorisation; check it
    // against the full closed-loop model.
    model::ModelSpec spec = model::loadModelSpec(testing::sourcePath("models/atlast50/atlast50.urdf"));
    auto sys = model::buildSystem(spec);
    control::ControlConfig control = control::loadControlConfig(testing::sourcePath("models/atlast50/control.yaml"));
    ServoPlant plant = buildServoPlant(*sys, control, {0.0, 0.5});
    ServoModel closed = closeServo(*sys, plant, control, "");
    lti::FrequencyResponder T(closed.closedLoop);
    for (const char* axis : {"az", "el"}) {
        LoopAnalysis a = analyzeAxisLoop(*sys, plant, control, axis);
        for (std::size_t i = 0; i < a.frequencyHz.size(); i += 97) {
            const std::complex<double> t =
                T(closed.input(std::string(axis) + ".command"), closed.output(std::string(axis) + ".encoder"), a.frequencyHz[i]);
            EXPECT_NEAR(std::abs(a.closedLoop[i] - t), 0, kResponseTolRel * std::max(1.0, std::abs(t))) << axis << " " << a.frequencyHz[i];
        }
    }
}

}  // namespace
}  // namespace boresight::linear
