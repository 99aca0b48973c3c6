// The reference controller (models/atlast50/control.yaml) against the
// published targets of BRIEF.md at EL 20/60/90: phase margin +-5 deg, gain
// margin +-2 dB, bandwidth +-10 %: all 18 targets (the elevation gain margin
// since the elevation velocity-loop integral corner was lowered, see
// models/atlast50/README.md, "Controller"). The as-built file
// (control-asbuilt.yaml) has the same loops and meets them too.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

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

/// All 18 targets for the controller file `relPath` on the model `modelPath`.
void expectPublishedTargets(const std::string& relPath,
                            const std::string& modelPath = "models/atlast50/atlast50.urdf") {
    model::ModelSpec spec = model::loadModelSpec(testing::sourcePath(modelPath));
    auto sys = model::buildSystem(spec);
    control::ControlConfig control = control::loadControlConfig(testing::sourcePath(relPath));
    for (const Target& t : kTargets) {
        LoopAnalysisOptions o;
        o.points = 10;
        LoopAnalysis a = analyzeAxisLoop(*sys, control, {0.0, t.el * M_PI / 180}, t.axis, o);
        ASSERT_TRUE(lti::isStable(a.closed.closedLoop)) << relPath << " " << t.axis << " EL " << t.el;
        EXPECT_NEAR(a.margins.phaseMarginDeg, t.pm, kPmTol) << relPath << " " << t.axis << " EL " << t.el;
        EXPECT_NEAR(a.bandwidthHz / t.bw, 1.0, kBwTol) << relPath << " " << t.axis << " EL " << t.el;
        EXPECT_NEAR(a.margins.gainMarginDb, t.gm, kGmTol) << relPath << " " << t.axis << " EL " << t.el;
    }
}

TEST(ReferenceController, MeetsThePublishedTargets) { expectPublishedTargets("models/atlast50/control.yaml"); }

// The as-built file sees the viscous friction in its margins (the rest of its
// imperfections are not linear).
TEST(ReferenceController, AsBuiltMeetsThePublishedTargets) {
    expectPublishedTargets("models/atlast50/control-asbuilt.yaml");
}

// The lumped model (rigid BUS) keeps copies of both files: the same loops
// meet the same targets there.
TEST(ReferenceController, LumpedModelsCopiesMeetThePublishedTargets) {
    const std::string lumped = "models/atlast50-lumped/atlast50-lumped.urdf";
    expectPublishedTargets("models/atlast50-lumped/control.yaml", lumped);
    expectPublishedTargets("models/atlast50-lumped/control-asbuilt.yaml", lumped);
}

// The copies are the reference model's files, byte for byte.
TEST(ReferenceController, LumpedModelsFilesAreTheReferenceModelsCopies) {
    for (const char* f : {"control.yaml", "control-asbuilt.yaml"})
        EXPECT_EQ(testing::readText(testing::sourcePath(std::string("models/atlast50/") + f)),
                  testing::readText(testing::sourcePath(std::string("models/atlast50-lumped/") + f)))
            << f;
}

// control-asbuilt.yaml is control.yaml plus imperfections: the loops (rate,
// gains, limits, filters, feedforward gains and inertia, drive stage) must be
// the design's, so that a retune of one file without the other fails here.
TEST(ReferenceController, AsBuiltHasTheDesignLoops) {
    const control::ControlConfig d = control::loadControlConfig(testing::sourcePath("models/atlast50/control.yaml"));
    const control::ControlConfig b =
        control::loadControlConfig(testing::sourcePath("models/atlast50/control-asbuilt.yaml"));
    EXPECT_EQ(d.sampleRateHz, b.sampleRateHz);
    for (const char* axis : {"az", "el"}) {
        const control::AxisConfig& x = d.axis(axis);
        const control::AxisConfig& y = b.axis(axis);
        SCOPED_TRACE(axis);
        EXPECT_EQ(x.positionKp, y.positionKp);
        EXPECT_EQ(x.positionKi, y.positionKi);
        EXPECT_EQ(x.rateLimit, y.rateLimit);
        EXPECT_EQ(x.velocityKp, y.velocityKp);
        EXPECT_EQ(x.velocityKi, y.velocityKi);
        ASSERT_EQ(x.filters.size(), y.filters.size());
        for (std::size_t i = 0; i < x.filters.size(); ++i) {
            EXPECT_EQ(x.filters[i].type, y.filters[i].type);
            EXPECT_EQ(x.filters[i].frequencyHz, y.filters[i].frequencyHz);
            EXPECT_EQ(x.filters[i].damping, y.filters[i].damping);
            EXPECT_EQ(x.filters[i].widthHz, y.filters[i].widthHz);
            EXPECT_EQ(x.filters[i].depthDb, y.filters[i].depthDb);
        }
        EXPECT_EQ(x.ffVelocity, y.ffVelocity);
        EXPECT_EQ(x.ffAcceleration, y.ffAcceleration);
        EXPECT_EQ(x.inertia, y.inertia);
        EXPECT_EQ(x.lagS, y.lagS);
        EXPECT_EQ(x.delayS, y.delayS);
        EXPECT_EQ(x.torqueLimit, y.torqueLimit);
        // and the imperfections are on
        EXPECT_GT(y.ffInertiaError, 0);
        EXPECT_GT(y.ffLatencyS, 0);
        EXPECT_TRUE(y.friction.enabled());
        EXPECT_FALSE(y.ripple.empty());
        EXPECT_GT(y.torqueNoiseNm, 0);
        EXPECT_GT(y.encoder.bits, 0);
        EXPECT_GT(y.encoder.noise, 0);
        EXPECT_FALSE(x.friction.enabled());
        EXPECT_EQ(x.encoder.bits, 0);
    }
    EXPECT_TRUE(b.az.ffInertiaFollowsElevation);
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
