// Model vs run data: one built telescope system serves many runs, all run
// data lives in the State and the Run, so
//   - a run saved half-way and resumed equals, bit for bit, the run in one go;
//   - cases run back to back on one built system equal the same cases on
//     fresh systems;
//   - a copied State carries the servo state (the copy resumes the run).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "src/sim/run_case.hpp"
#include "support/test_util.hpp"

namespace fs = std::filesystem;
using namespace boresight;

namespace {

/// A wind case on the reference model: every part of the run data is used
/// (servo, delay line, drive lag, wind field, torque step and its marker).
sim::CaseSpec windCase(const boresight::testing::TempDir& dir, const std::string& name, double elevationDeg,
                       unsigned seed) {
    const fs::path p = dir.write(
        name + ".yaml",
        "name: " + name + "\nmodel: " + boresight::testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf") +
            "\npose: {azimuth_deg: 10, elevation_deg: " + std::to_string(elevationDeg) +
            "}\nduration_s: 2\nsettling_s: 0.5\nseed: " + std::to_string(seed) +
            "\noutput: {frames_hz: 25}\n"
            "excitation:\n  - {type: torque_step, link: m2_unit, axis: [0, 0, 1], torque_nm: 1e5, time_s: 0.73}\n"
            "wind: {source: synthetic, speed_ms: 12, spectrum: kaimal, angle_of_attack_deg: 30}\n");
    return sim::loadCase(p.string());
}

void expectSameRecording(const sim::RunResult& a, const sim::RunResult& b) {
    ASSERT_TRUE(a.ok()) << a.error;
    ASSERT_TRUE(b.ok()) << b.error;
    ASSERT_EQ(a.recording.names, b.recording.names);
    ASSERT_EQ(a.recording.samples(), b.recording.samples());
    for (std::size_t i = 0; i < a.recording.channels.size(); ++i) {
        const auto& x = a.recording.channels[i];
        const auto& y = b.recording.channels[i];
        std::size_t first = x.size();
        for (std::size_t k = 0; k < x.size(); ++k)
            if (x[k] != y[k]) {
                first = k;
                break;
            }
        EXPECT_EQ(first, x.size()) << a.recording.names[i] << ": first difference at sample " << first << " (t = "
                                   << (first < x.size() ? a.recording.channels[0][first] : 0.0) << " s): "
                                   << (first < x.size() ? x[first] : 0.0) << " vs "
                                   << (first < x.size() ? y[first] : 0.0);  // bit for bit
    }
    EXPECT_EQ(a.recording.frameTime, b.recording.frameTime);
    EXPECT_EQ(a.recording.frameQ, b.recording.frameQ);
    for (auto [x, y] : {std::pair{&a.total, &b.total}, {&a.control, &b.control}, {&a.residual, &b.residual}}) {
        EXPECT_EQ(x->xel.dynamic, y->xel.dynamic);
        EXPECT_EQ(x->el.dynamic, y->el.dynamic);
        EXPECT_EQ(x->xel.staticValue, y->xel.staticValue);
        EXPECT_EQ(x->el.peak, y->el.peak);
    }
    EXPECT_EQ(a.samples, b.samples);
    EXPECT_EQ(a.integratorSteps, b.integratorSteps);
}

TEST(RunReuse, ARunSavedHalfWayAndResumedEqualsTheRunInOneGo) {
    boresight::testing::TempDir dir;
    const sim::PreparedCase p = sim::prepareCase(windCase(dir, "resume", 20, 3));
    const sim::RunResult whole = sim::simulate(p);

    sim::RunSnapshot saved;
    {
        sim::Run first(p);
        first.advanceTo(0.5 * p.spec.durationS);  // a chunk boundary: 25 of 50 chunks
        saved = first.snapshot();
        // The first run is gone before the second starts: nothing but the
        // snapshot carries the run over.
    }
    EXPECT_EQ(saved.state.getTime(), 0.5 * p.spec.durationS);
    sim::Run second(p, saved);
    second.advanceTo(p.spec.durationS);
    const sim::RunResult resumed = second.finish();
    expectSameRecording(whole, resumed);
    EXPECT_GT(whole.total.xel.dynamic, 0);
}

TEST(RunReuse, CasesBackToBackOnOneBuiltSystemEqualFreshSystems) {
    boresight::testing::TempDir dir;
    sim::ModelCache cache;
    sim::PrepareOptions shared;
    shared.cache = &cache;
    const sim::CaseSpec a = windCase(dir, "a", 20, 1), b = windCase(dir, "b", 60, 2);
    const sim::CaseRun a1 = sim::runCase(a, {}, shared);
    const sim::CaseRun b1 = sim::runCase(b, {}, shared);
    EXPECT_EQ(cache.systemsBuilt(), 1);
    EXPECT_EQ(a1.prepared.telescope.get(), b1.prepared.telescope.get());
    const sim::CaseRun a2 = sim::runCase(a), b2 = sim::runCase(b);  // each on a system of its own
    EXPECT_NE(a2.prepared.telescope.get(), a1.prepared.telescope.get());
    expectSameRecording(a1.result, a2.result);
    expectSameRecording(b1.result, b2.result);
    EXPECT_NE(a1.result.total.el.dynamic, b1.result.total.el.dynamic);  // different cases indeed
}

TEST(RunReuse, ACopiedStateCarriesTheServoState) {
    boresight::testing::TempDir dir;
    const sim::PreparedCase p = sim::prepareCase(windCase(dir, "copy", 20, 5));
    sim::Run run(p);
    run.advanceTo(1.0);
    const sim::RunSnapshot snap = run.snapshot();
    const sim::RunStateSlot& slot = p.telescope->runState();
    const sim::RunState copied = slot.get(SimTK::State(snap.state));
    const sim::RunState& live = slot.get(snap.state);
    EXPECT_EQ(copied.sample, live.sample);
    EXPECT_EQ(copied.sample, 200);  // 1 s at 200 Hz: samples 0..199 handled, the one at 1 s pending
    EXPECT_EQ(copied.controller, live.controller);
    EXPECT_EQ(copied.history, live.history);
    EXPECT_EQ(copied.input, live.input);
    EXPECT_NE(copied.controller[0][0], 0.0);  // integrators moved under the wind
}

}  // namespace
