// Rendering recorded runs (`boresight render RUN_DIR`): frame planning
// (decimation, interpolation, windows), coordinates from /frames, the PE
// trace, the camera that follows the model, video output, exaggeration in
// pixels, and the errors for directories that are not (complete) runs.
//
// One tiny run of the small model (models/mini, 1.5 s, a torque step on the
// dish and an elevation command step) is made in-process once for the suite.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/model/builder.hpp"
#include "src/sim/case_spec.hpp"
#include "src/sim/run_directory.hpp"
#include "src/sim/run_case.hpp"
#include "src/sim/run_output.hpp"
#include "support/test_util.hpp"
#include "viz/render_camera.hpp"
#include "viz/render_image.hpp"
#include "viz/render_run.hpp"
#include "viz/render_scene.hpp"
#include "viz/render_video.hpp"

namespace fs = std::filesystem;

namespace boresight::viz {
namespace {

// Gains that give the mini model about 0.6 Hz position bandwidth with > 75 deg
// phase margin on both axes (`boresight margins` on this file).
const char* kMiniControl = R"(sample_rate_hz: 200
axes:
  az:
    position: {kp: 3.0, ki: 2.0}
    velocity: {kp: 1.5e6, ki: 5}
    drive: {lag_s: 0.003, delay_s: 0.001, torque_limit_nm: model}
  el:
    position: {kp: 3.0, ki: 2.0}
    velocity: {kp: 1.0e6, ki: 5}
    drive: {lag_s: 0.003, delay_s: 0.001, torque_limit_nm: model}
)";

constexpr double kRunDurationS = 1.5;
constexpr double kFramesHz = 25;
constexpr double kFrameStepS = 1.0 / kFramesHz;
constexpr double kTorqueStepS = 0.3;

std::string caseText(const std::string& model, const std::string& extra = "") {
    return "name: mini-step\nmodel: " + model +
           "\ncontrol: control.yaml\ntype: tracking\npose: {azimuth_deg: 30, elevation_deg: 45}\n"
           "duration_s: 1.5\nsettling_s: 0.2\n"
           "excitation:\n"
           "  - {type: torque_step, link: bus, axis: [0, 0, 1], torque_nm: 5e4, time_s: 0.3}\n"
           "  - {type: command_step, axis: el, amplitude_arcsec: 60, time_s: 0.3}\n" +
           extra;
}

/// Run a case file in-process and write its run directory.
void makeRun(const fs::path& casePath, const fs::path& out) {
    const sim::CaseSpec c = sim::loadCase(casePath.string());
    const sim::CaseRun r = sim::runCase(c);
    ASSERT_TRUE(r.result.ok()) << r.result.error;
    sim::writeRunDirectory(out.string(), c, r.result, r.provenance);
}

class RenderRun : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = std::make_unique<testing::TempDir>();
        dir_->write("control.yaml", kMiniControl);
        const fs::path casePath = dir_->write("case.yaml", caseText(testing::sourcePath("models/mini/mini.urdf")));
        makeRun(casePath, runDir());
    }
    static void TearDownTestSuite() { dir_.reset(); }
    static fs::path runDir() { return *dir_ / "run"; }
    static const testing::TempDir& dir() { return *dir_; }
    static std::unique_ptr<testing::TempDir> dir_;
};
std::unique_ptr<testing::TempDir> RenderRun::dir_;

std::vector<double> uniformTimes(int n, double dt) {
    std::vector<double> t(n);
    for (int i = 0; i < n; ++i) t[i] = i * dt;
    return t;
}

// ------------------------------------------------------------- planning

TEST(RenderRunPlan, DecimationTakesTheNearestRecordedFrame) {
    constexpr double kTol = 1e-12;
    const std::vector<double> t = uniformTimes(26, 0.04);  // 0 .. 1 s at 25 Hz
    RunWindow w;
    w.fps = 25;
    w.speed = 1;  // exactly the recorded rate: every frame once
    RunFramePlan p = planRunFrames(t, w);
    EXPECT_FALSE(p.interpolated);
    ASSERT_EQ(p.frames.size(), 26u);
    for (std::size_t i = 0; i < p.frames.size(); ++i) {
        EXPECT_EQ(p.frames[i].lower, i);
        EXPECT_EQ(p.frames[i].weight, 0);
    }
    w.speed = 4;  // 0.16 s of simulated time per video frame: every 4th recorded frame
    p = planRunFrames(t, w);
    EXPECT_FALSE(p.interpolated);
    ASSERT_EQ(p.frames.size(), 7u);  // floor(1 / 0.16) + 1
    for (std::size_t i = 0; i < p.frames.size(); ++i) {
        EXPECT_EQ(p.frames[i].lower, 4 * i);
        EXPECT_NEAR(p.frames[i].time, t[4 * i], kTol);
    }
    w.speed = 1;
    w.fps = 7;  // 1/7 s = 3.57 recorded steps: nearest recorded frame, shown at its own time
    p = planRunFrames(t, w);
    ASSERT_EQ(p.frames.size(), 8u);  // 0, 1/7, ..., 7/7 s
    for (std::size_t i = 0; i < p.frames.size(); ++i) {
        const std::size_t nearest = static_cast<std::size_t>(std::lround((i / 7.0) / 0.04));
        EXPECT_EQ(p.frames[i].lower, nearest) << i;
        EXPECT_EQ(p.frames[i].weight, 0);
        EXPECT_NEAR(p.frames[i].time, t[nearest], kTol);
    }
}

TEST(RenderRunPlan, DenserOutputInterpolatesBetweenRecordedFrames) {
    constexpr double kTol = 1e-9;
    const std::vector<double> t = uniformTimes(26, 0.04);
    RunWindow w;
    w.fps = 30;  // 1/30 s < 0.04 s
    RunFramePlan p = planRunFrames(t, w);
    EXPECT_TRUE(p.interpolated);
    ASSERT_EQ(p.frames.size(), 31u);  // floor(1 * 30) + 1
    for (std::size_t i = 0; i < p.frames.size(); ++i) {
        const double nominal = i / 30.0;
        EXPECT_NEAR(p.frames[i].time, nominal, kTol);
        // The interpolated time reproduces the nominal one.
        const double tl = t[p.frames[i].lower];
        const double th = p.frames[i].lower + 1 < t.size() ? t[p.frames[i].lower + 1] : tl;
        EXPECT_NEAR((1 - p.frames[i].weight) * tl + p.frames[i].weight * th, nominal, kTol) << i;
        EXPECT_GE(p.frames[i].weight, 0);
        EXPECT_LT(p.frames[i].weight, 1);
    }
    EXPECT_NEAR(p.frames[1].weight, (1 / 30.0) / 0.04, kTol);
    // Slow motion: half real time at 25 fps = every recorded frame and every midpoint.
    w.fps = 25;
    w.speed = 0.5;
    p = planRunFrames(t, w);
    ASSERT_EQ(p.frames.size(), 51u);
    for (std::size_t i = 0; i < p.frames.size(); ++i) {
        EXPECT_EQ(p.frames[i].lower, i / 2) << i;
        EXPECT_NEAR(p.frames[i].weight, i % 2 ? 0.5 : 0.0, kTol) << i;
    }
}

TEST(RenderRunPlan, WindowsStillsAndErrors) {
    const std::vector<double> t = uniformTimes(26, 0.04);
    RunWindow w;
    w.fps = 25;
    w.start = 0.2;
    w.end = 0.6;
    RunFramePlan p = planRunFrames(t, w);
    ASSERT_EQ(p.frames.size(), 11u);
    EXPECT_EQ(p.frames.front().lower, 5u);
    EXPECT_EQ(p.frames.back().lower, 15u);
    RunWindow still;
    still.still = true;  // default: the last frame
    p = planRunFrames(t, still);
    ASSERT_EQ(p.frames.size(), 1u);
    EXPECT_EQ(p.frames[0].lower, 25u);
    still.start = 0.5;  // between frames 12 and 13: interpolated at exactly 0.5 s
    p = planRunFrames(t, still);
    ASSERT_EQ(p.frames.size(), 1u);
    EXPECT_EQ(p.frames[0].lower, 12u);
    EXPECT_NEAR(p.frames[0].weight, 0.5, 1e-9);
    EXPECT_DOUBLE_EQ(p.frames[0].time, 0.5);

    auto whereOf = [&](const RunWindow& bad) {
        try {
            planRunFrames(t, bad);
        } catch (const InputError& e) {
            return e.where();
        }
        return std::string("no error");
    };
    RunWindow bad;
    bad.start = -0.1;
    EXPECT_EQ(whereOf(bad), "--start");
    bad = {};
    bad.end = 1.2;
    EXPECT_EQ(whereOf(bad), "--end");
    bad = {};
    bad.start = 0.6;
    bad.end = 0.4;
    EXPECT_EQ(whereOf(bad), "--end");
    bad = {};
    bad.speed = 0;
    EXPECT_EQ(whereOf(bad), "--speed");
    bad = {};
    bad.still = true;
    bad.end = 0.5;
    EXPECT_EQ(whereOf(bad), "--end");
}

TEST(RenderRunPlan, SeriesInterpolation) {
    const std::vector<double> t = {0, 1, 2, 4};
    const std::vector<double> v = {1, 3, 2, 6};
    EXPECT_DOUBLE_EQ(interpolateSeries(t, v, 0.5), 2);
    EXPECT_DOUBLE_EQ(interpolateSeries(t, v, 3), 4);
    EXPECT_DOUBLE_EQ(interpolateSeries(t, v, 4), 6);
    EXPECT_DOUBLE_EQ(interpolateSeries(t, v, 1), 3);
    EXPECT_TRUE(std::isnan(interpolateSeries(t, v, -0.1)));
    EXPECT_TRUE(std::isnan(interpolateSeries(t, v, 4.1)));
}

// ------------------------------------------------------------- the recorded run

TEST_F(RenderRun, RecordReadsFramesAndSeries) {
    const RunRecord run = loadRunRecord(runDir().string());
    EXPECT_EQ(run.caseName, "mini-step");
    EXPECT_EQ(run.status, "ok");
    EXPECT_EQ(run.droppedFrames, 0u);
    // Frames every 1/25 s from t = 0 (the last before the end of the run).
    const std::size_t expected = static_cast<std::size_t>(std::floor(kRunDurationS * kFramesHz - 1e-9)) + 1;
    ASSERT_EQ(run.frames.count(), expected);
    for (std::size_t i = 0; i < run.frames.count(); ++i) EXPECT_NEAR(run.frames.time[i], i * kFrameStepS, 1e-9);
    EXPECT_EQ(run.t.size(), run.peXel.size());
    EXPECT_GT(run.t.size(), run.frames.count());
    const RunModel m = loadRunModel(run, false);
    EXPECT_FALSE(m.changed);
    EXPECT_EQ(m.system->defaultState().getNQ(), run.frames.nq);
}

TEST_F(RenderRun, FrameStatesInterpolateTheRecordedCoordinates) {
    const RunRecord run = loadRunRecord(runDir().string());
    const RunModel m = loadRunModel(run, false);
    const std::size_t k = 12;  // t = 0.48 s, after the step: the structure moves
    RunFramePlan::Frame exact{run.frames.time[k], k, 0.0};
    const SimTK::State a = calcRunFrameState(*m.system, run.frames, exact);
    for (int i = 0; i < run.frames.nq; ++i) EXPECT_EQ(a.getQ()[i], run.frames.row(k)[i]);
    RunFramePlan::Frame mid{0.5 * (run.frames.time[k] + run.frames.time[k + 1]), k, 0.5};
    const SimTK::State b = calcRunFrameState(*m.system, run.frames, mid);
    double moved = 0;
    for (int i = 0; i < run.frames.nq; ++i) {
        EXPECT_NEAR(b.getQ()[i], 0.5 * (run.frames.row(k)[i] + run.frames.row(k + 1)[i]), 1e-15);
        moved = std::max(moved, std::abs(run.frames.row(k + 1)[i] - run.frames.row(k)[i]));
    }
    EXPECT_GT(moved, 1e-7);  // the two frames differ, so the midpoint test means something
    EXPECT_DOUBLE_EQ(b.getTime(), mid.time);
}

TEST_F(RenderRun, RigidMotionStaysTrueToScaleAndDeformationIsScaled) {
    // In a recorded frame after the torque step: the azimuth structure (moved
    // only by the axis rotation) is drawn where it is; the M2 unit (on elastic
    // joints) is drawn at the rigid pose plus k times its elastic displacement.
    constexpr double kK = 300;
    const RunRecord run = loadRunRecord(runDir().string());
    const RunModel m = loadRunModel(run, false);
    const model::BuiltSystem& sys = *m.system;
    const SimTK::State s = calcRunFrameState(sys, run.frames, {0.6, 15, 0.0});
    const BodyPoses truth = calcBodyPoses(sys, s);
    const BodyPoses drawn = calcDrawPoses(sys, s, DeformationReference::Rigid, nullptr, kK);
    const SimTK::State r = model::rigidCounterpart(sys, s);
    const BodyPoses rigid = calcBodyPoses(sys, r);
    const auto az = sys.linkBodies.at("az_structure"), m2 = sys.linkBodies.at("m2_unit");
    // The azimuth axis turned under the step (since frame 0), and that rotation is not scaled.
    const BodyPoses start = calcBodyPoses(sys, calcRunFrameState(sys, run.frames, {0.0, 0, 0.0}));
    const double azTurn = std::abs((~start[az].R() * truth[az].R()).convertRotationToAngleAxis()[0]);
    EXPECT_GT(azTurn, units::arcsecToRad(10));
    EXPECT_NEAR((drawn[az].p() - truth[az].p()).norm(), 0, 1e-12);
    EXPECT_NEAR((drawn[az].R().asMat33() - truth[az].R().asMat33()).norm(), 0, 1e-12);
    const SimTK::Vec3 elastic = truth[m2].p() - rigid[m2].p();
    EXPECT_GT(elastic.norm(), 1e-6);
    EXPECT_NEAR((drawn[m2].p() - (rigid[m2].p() + kK * elastic)).norm(), 0, 1e-9 * kK);
}

TEST_F(RenderRun, TraceKeepsTheExtremesOfTheWindow) {
    const RunRecord run = loadRunRecord(runDir().string());
    const double start = 0.25, end = 1.25;
    constexpr std::size_t kMaxPoints = 40;
    const PeTrace tr = makeRunTrace(run, start, end, kMaxPoints);
    ASSERT_GT(tr.time.size(), 4u);
    EXPECT_LE(tr.time.size(), kMaxPoints);
    double xmax = -1e300, xmin = 1e300, emax = -1e300, emin = 1e300;
    for (std::size_t i = 0; i < run.t.size(); ++i) {
        if (run.t[i] < start || run.t[i] > end) continue;
        xmax = std::max(xmax, units::radToArcsec(run.peXel[i]));
        xmin = std::min(xmin, units::radToArcsec(run.peXel[i]));
        emax = std::max(emax, units::radToArcsec(run.peEl[i]));
        emin = std::min(emin, units::radToArcsec(run.peEl[i]));
    }
    EXPECT_DOUBLE_EQ(*std::max_element(tr.xelArcsec.begin(), tr.xelArcsec.end()), xmax);
    EXPECT_DOUBLE_EQ(*std::min_element(tr.xelArcsec.begin(), tr.xelArcsec.end()), xmin);
    EXPECT_DOUBLE_EQ(*std::max_element(tr.elArcsec.begin(), tr.elArcsec.end()), emax);
    EXPECT_DOUBLE_EQ(*std::min_element(tr.elArcsec.begin(), tr.elArcsec.end()), emin);
    for (std::size_t i = 1; i < tr.time.size(); ++i) EXPECT_GT(tr.time[i], tr.time[i - 1]);
    EXPECT_GE(tr.time.front(), start);
    EXPECT_LE(tr.time.back(), end);
}

TEST_F(RenderRun, CameraKeepsEveryFrameOfTheMovingModelInTheImage) {
    // Exaggerated so that the drawn model moves a lot; every framing point of
    // every frame must project inside the image, with one distance throughout.
    const RunRecord run = loadRunRecord(runDir().string());
    const RunModel m = loadRunModel(run, false);
    SequenceOptions o;
    o.render.width = 160;
    o.render.height = 90;
    o.exaggeration = 1500;
    o.fps = 10;
    RunWindow w;
    w.fps = o.fps;
    const RunFramePlan plan = planRunFrames(run.frames.time, w);
    const SceneModel scene(*m.system);
    for (CameraPreset preset : {CameraPreset::Iso, CameraPreset::Side, CameraPreset::FollowBoresight}) {
        o.camera.preset = preset;
        const CameraPath path = planRunCamera(*m.system, scene, run.frames, plan, o);
        ASSERT_EQ(path.cameras.size(), plan.frames.size());
        const double d0 = (path.cameras[0].position - path.cameras[0].target).norm();
        for (std::size_t i = 0; i < plan.frames.size(); ++i) {
            const Camera& c = path.cameras[i];
            EXPECT_NEAR((c.position - c.target).norm(), d0, 1e-9 * d0);
            const SimTK::State s = calcRunFrameState(*m.system, run.frames, plan.frames[i]);
            const auto pts = scene.framingPoints(calcDrawPoses(*m.system, s, DeformationReference::Rigid, nullptr,
                                                               o.exaggeration));
            for (const SimTK::Vec3& p : pts) {
                const SimTK::Vec2 px = projectToPixel(c, o.render.width, o.render.height, p);
                ASSERT_GE(px[0], 0) << cameraPresetName(preset) << " frame " << i;
                ASSERT_LE(px[0], o.render.width) << cameraPresetName(preset) << " frame " << i;
                ASSERT_GE(px[1], 0) << cameraPresetName(preset) << " frame " << i;
                ASSERT_LE(px[1], o.render.height) << cameraPresetName(preset) << " frame " << i;
            }
        }
    }
}

// ------------------------------------------------------------- the command

TEST_F(RenderRun, Mp4HasThePlannedFramesSizeAndCodec) {
    if (!ffmpegAvailable()) GTEST_SKIP() << "ffmpeg not installed";
    const std::string out = (dir() / "run.mp4").string();
    // Window 0.2 .. 1.2 s at twice real time and 20 fps: floor(1.0 / 0.1) + 1 = 11 frames.
    auto r = testing::runCli({"render", runDir().string(), "--out", out, "--size", "160x96", "--fps", "20",
                              "--speed", "2", "--start", "0.2", "--end", "1.2", "--samples", "1", "--no-shadows"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("11 frames 160x96"), std::string::npos) << r.err;
    std::string codec;
    testing::ffprobeInt(out, "codec_name", &codec);
    EXPECT_EQ(codec, "h264");
    EXPECT_EQ(testing::ffprobeInt(out, "width"), 160);
    EXPECT_EQ(testing::ffprobeInt(out, "height"), 96);
    EXPECT_EQ(testing::ffprobeInt(out, "nb_read_frames"), 11);
    // The whole run at 10 fps, real time: frames 0 .. 1.48 s -> floor(14.8) + 1 = 15.
    const std::string gif = (dir() / "run.gif").string();
    r = testing::runCli({"render", runDir().string(), "--out", gif, "--size", "96x64", "--fps", "10", "--samples",
                         "1", "--no-shadows"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    testing::ffprobeInt(gif, "codec_name", &codec);
    EXPECT_EQ(codec, "gif");
    EXPECT_EQ(testing::ffprobeInt(gif, "nb_read_frames"), 15);
}

TEST_F(RenderRun, ExaggerationVisiblyChangesADeformedFrame) {
    // A fixed camera, so only the drawn deformation can change the pixels. At
    // true scale the deformation (below a millimetre on a 6 m model) moves
    // nothing visibly: k = 0 (rigid counterpart) and k = 1 agree except for a
    // few edge pixels; k = 2000 turns the dish on its compliant mount by about
    // 6 deg (5e4 N m on 1e9 N m/rad, x 2000) and bends the M2 legs.
    constexpr int kTolerance = 40;            // channel levels
    constexpr double kInvisible = 0.002;      // share of pixels: at most edge noise
    constexpr double kVisible = 0.01;         // share of pixels that must change at k = 2000 (measured 3 %)
    auto render = [&](const std::string& k, const std::string& name) {
        const std::string out = (dir() / name).string();
        auto r = testing::runCli({"render", runDir().string(), "--out", out, "--start", "0.6", "--exaggerate", k,
                                  "--size", "240x160", "--no-overlay", "--camera-position", "9,-12,7",
                                  "--camera-target", "0.5,0,3.5"});
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return readPng(out);
    };
    const Image k0 = render("0", "k0.png"), k1 = render("1", "k1.png"), k1b = render("1", "k1b.png"),
                k2000 = render("2000", "k2000.png");
    EXPECT_EQ(compareImages(k1, k1b, 0).maxChannelDiff, 0);  // deterministic
    const ImageDifference trueScale = compareImages(k0, k1, kTolerance);
    const ImageDifference exaggerated = compareImages(k1, k2000, kTolerance);
    EXPECT_LE(trueScale.fractionAbove, kInvisible);
    EXPECT_GE(exaggerated.fractionAbove, kVisible) << "max diff " << exaggerated.maxChannelDiff;
}

TEST_F(RenderRun, NotARunDirectoryIsAnInputError) {
    testing::TempDir d;
    const std::string png = (d / "x.png").string();
    auto r = testing::runCli({"render", d.path().string(), "--out", png});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("not a run directory"), std::string::npos) << r.err;
    r = testing::runCli({"render", (d / "nothing").string(), "--out", png});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("no such run directory"), std::string::npos) << r.err;
    const fs::path file = d.write("file.txt", "x");
    r = testing::runCli({"render", file.string(), "--out", png});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("not a directory"), std::string::npos) << r.err;
    // An incomplete run: everything but summary.json.
    const fs::path partial = d / "partial";
    fs::create_directories(partial);
    for (const char* f : {"timeseries.h5", "case.resolved.yaml"}) fs::copy_file(runDir() / f, partial / f);
    r = testing::runCli({"render", partial.string(), "--out", png});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("incomplete"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("summary.json"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(png));
}

TEST_F(RenderRun, BadWindowsAreInputErrors) {
    const std::string png = (dir() / "w.png").string(), mp4 = (dir() / "w.mp4").string();
    auto r = testing::runCli({"render", runDir().string(), "--out", mp4, "--start", "5"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--start"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("outside the run"), std::string::npos) << r.err;
    r = testing::runCli({"render", runDir().string(), "--out", mp4, "--start", "1", "--end", "0.5"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("must end after it starts"), std::string::npos) << r.err;
    r = testing::runCli({"render", runDir().string(), "--out", png, "--end", "1"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("single frame"), std::string::npos) << r.err;
    r = testing::runCli({"render", runDir().string(), "--out", mp4, "--speed", "0"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_FALSE(fs::exists(png));
    EXPECT_FALSE(fs::exists(mp4));
}

TEST_F(RenderRun, ChangedModelIsRefusedUnlessAllowed) {
    // A run of a copy of the model; the copy is then edited.
    testing::TempDir d;
    d.write("control.yaml", kMiniControl);
    fs::copy_file(testing::sourcePath("models/mini/mini.urdf"), d / "mini.urdf");
    makeRun(d.write("case.yaml", caseText("mini.urdf")), d / "run");
    const std::string png = (d / "x.png").string();
    auto r = testing::runCli({"render", (d / "run").string(), "--out", png, "--size", "64x48"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ofstream(d / "mini.urdf", std::ios::app) << "<!-- edited after the run -->\n";
    fs::remove(png);
    r = testing::runCli({"render", (d / "run").string(), "--out", png, "--size", "64x48"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("changed since the run"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--allow-model-change"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(png));
    r = testing::runCli({"render", (d / "run").string(), "--out", png, "--size", "64x48", "--allow-model-change"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(png));
    // A different model (other coordinates) is refused even when allowed.
    r = testing::runCli({"render", (d / "run").string(), "--out", (d / "y.png").string(), "--size", "64x48",
                         "--allow-model-change", "--model", testing::sourcePath("models/atlast50/atlast50.urdf")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("generalized coordinates"), std::string::npos) << r.err;
    // A model that moved: the recorded path is gone, --model gives the file (same content: accepted).
    fs::rename(d / "mini.urdf", d / "moved.urdf");
    r = testing::runCli({"render", (d / "run").string(), "--out", (d / "z.png").string(), "--size", "64x48"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--model"), std::string::npos) << r.err;
}

TEST_F(RenderRun, RunWithoutFramesIsAnInputError) {
    testing::TempDir d;
    d.write("control.yaml", kMiniControl);
    makeRun(d.write("case.yaml", caseText(testing::sourcePath("models/mini/mini.urdf"), "output: {frames_hz: 0}\n")),
            d / "run");
    auto r = testing::runCli({"render", (d / "run").string(), "--out", (d / "x.png").string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("recorded no frames"), std::string::npos) << r.err;
}

TEST(RenderRunCli, HelpExplainsTheOptions) {
    auto r = testing::runCli({"render", "--help"});
    EXPECT_EQ(r.exitCode, 0);
    for (const char* opt : {"RUN_DIR", "--exaggerate", "--start", "--end", "--speed", "--fps", "--size", "--camera",
                            "--allow-model-change", "--model", "--samples", "--no-shadows", "interpolated"})
        EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

}  // namespace
}  // namespace boresight::viz
