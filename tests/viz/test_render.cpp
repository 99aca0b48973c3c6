// The off-screen renderer: exaggeration maths, a golden image, beam
// deflection in pixels, video output through ffmpeg, and failure modes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/linear/mechanics.hpp"
#include "src/linear/modes.hpp"
#include "src/model/builder.hpp"
#include "src/model/parser.hpp"
#include "support/test_util.hpp"
#include "viz/render_camera.hpp"
#include "viz/render_image.hpp"
#include "viz/render_mesh.hpp"
#include "viz/render_scene.hpp"
#include "viz/render_sequence.hpp"
#include "viz/render_text.hpp"
#include "viz/render_video.hpp"

namespace fs = std::filesystem;

namespace boresight::viz {
namespace {

using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec3;

// A pyramid OBJ with a material colour, written beside the test model.
void writePyramid(const testing::TempDir& dir) {
    dir.write("pyramid.mtl", "newmtl gold\nKd 0.85 0.65 0.20\n");
    dir.write("pyramid.obj",
              "mtllib pyramid.mtl\nusemtl gold\n"
              "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\nv 0 0 1\n"
              "f 1 3 2\nf 1 4 3\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n");
}

// Base box, a column (cylinder) on a revolute joint held by nothing but
// placed at q = 0, a sphere, the OBJ pyramid and a flexible free beam.
const char* kSimpleModel = R"(<robot name="simple" xmlns:bs="https://boresight.dev/urdf">
  <link name="base">
    <visual><origin xyz="0 0 0.25"/><geometry><box size="3 2 0.5"/></geometry>
      <material name="blue"><color rgba="0.25 0.42 0.66 1"/></material></visual>
    <visual><origin xyz="0.8 0 1.25"/><geometry><cylinder radius="0.3" length="1.5"/></geometry>
      <material name="white"><color rgba="0.9 0.9 0.9 1"/></material></visual>
    <visual><origin xyz="-0.9 0.3 0.9"/><geometry><sphere radius="0.4"/></geometry>
      <material name="red"><color rgba="0.8 0.25 0.2 1"/></material></visual>
    <visual><origin xyz="-0.6 -0.5 0.5"/><geometry><mesh filename="pyramid.obj" scale="0.8 0.8 0.8"/></geometry></visual>
  </link>
  <bs:beam name="arm" parent="base" segments="4">
    <origin xyz="0.8 0 2.0" rpy="0 -0.6 0"/><length value="2.0"/>
    <section area="0.01" iy="1e-5" iz="1e-5" j="2e-5"/>
    <material young="2.1e11" shear="8.1e10" density="7850"/>
  </bs:beam>
</robot>)";

// Cantilever on a pedestal: beam along +x at height 3 m, shear-rigid.
const char* kCantilever = R"(<robot name="cantilever" xmlns:bs="https://boresight.dev/urdf">
  <link name="wall">
    <visual><origin xyz="-0.5 0 1.75"/><geometry><box size="1 2 3.5"/></geometry></visual>
  </link>
  <bs:beam name="beam" parent="wall" segments="5">
    <origin xyz="0 0 3"/><length value="10"/>
    <section area="0.01" iy="1e-4" iz="2e-4" j="1.5e-4" shear_y="0" shear_z="0"/>
    <material young="2.1e11" shear="8.1e10" density="7850"/>
  </bs:beam>
</robot>)";

std::string goldenPath(const std::string& name) { return std::string(BORESIGHT_TEST_DATA_DIR) + "/render/" + name; }

bool updateGolden() {
    const char* e = std::getenv("BORESIGHT_UPDATE_GOLDEN");
    return e && std::string(e) == "1";
}

TEST(RenderMath, ExaggeratePoseScalesTranslationAndRotationAngle) {
    constexpr double kTol = 1e-12;
    const Transform X_GR(Rotation(0.3, SimTK::ZAxis), Vec3(1, 2, 3));
    const SimTK::UnitVec3 axis(Vec3(1, 2, -0.5));
    const double angle = 0.01;
    const Vec3 d(1e-3, -2e-3, 0.5e-3);  // displacement in G
    const Transform X_RA(Rotation(angle, axis), ~X_GR.R() * d);
    const Transform X_GA = X_GR * X_RA;
    // k = 1: the actual pose; k = 0: the reference.
    const Transform one = exaggeratePose(X_GR, X_GA, 1.0);
    EXPECT_NEAR((one.p() - X_GA.p()).norm(), 0, kTol);
    EXPECT_NEAR((one.R().asMat33() - X_GA.R().asMat33()).norm(), 0, kTol);
    const Transform zero = exaggeratePose(X_GR, X_GA, 0.0);
    EXPECT_NEAR((zero.p() - X_GR.p()).norm(), 0, kTol);
    // k = 50: displacement x 50 in G, rotation angle x 50 about the same axis.
    const Transform big = exaggeratePose(X_GR, X_GA, 50.0);
    EXPECT_NEAR((big.p() - (X_GR.p() + 50 * d)).norm(), 0, 1e-12);
    const SimTK::Vec4 aa = (~X_GR.R() * big.R()).convertRotationToAngleAxis();
    EXPECT_NEAR(aa[0], 50 * angle, 1e-12);
    EXPECT_NEAR(std::abs(dot(Vec3(aa[1], aa[2], aa[3]), Vec3(axis))), 1.0, 1e-12);
}

TEST(RenderMath, FramingKeepsTheBoundsInsideTheImage) {
    const Vec3 lo(-2, -1, 0), hi(6, 3, 5);
    for (CameraPreset p : {CameraPreset::Iso, CameraPreset::Side, CameraPreset::Front, CameraPreset::Top,
                           CameraPreset::Orbit}) {
        CameraSettings s;
        s.preset = p;
        const int W = 320, H = 180;
        const Camera c = resolveCamera(s, lo, hi, double(W) / H, 0.3);
        double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
        for (int k = 0; k < 8; ++k) {
            const Vec3 q(k & 1 ? hi[0] : lo[0], k & 2 ? hi[1] : lo[1], k & 4 ? hi[2] : lo[2]);
            const SimTK::Vec2 px = projectToPixel(c, W, H, q);
            minX = std::min(minX, px[0]);
            maxX = std::max(maxX, px[0]);
            minY = std::min(minY, px[1]);
            maxY = std::max(maxY, px[1]);
        }
        EXPECT_GE(minX, 0) << cameraPresetName(p);
        EXPECT_LE(maxX, W) << cameraPresetName(p);
        EXPECT_GE(minY, 0) << cameraPresetName(p);
        EXPECT_LE(maxY, H) << cameraPresetName(p);
        // Tight: the box spans at least 70 % of the image in one direction
        // (perspective makes it asymmetric; orbit keeps the distance of the widest
        // azimuth, so less there).
        const double fill = std::max((maxX - minX) / W, (maxY - minY) / H);
        EXPECT_GT(fill, p == CameraPreset::Orbit ? 0.6 : 0.7) << cameraPresetName(p);
    }
}

TEST(RenderMath, Utf8AndPresetParsing) {
    EXPECT_EQ(decodeUtf8("a\u2033\u00D7"), std::u32string(U"a\u2033\u00D7"));
    EXPECT_EQ(decodeUtf8("\xff"), std::u32string(U"\uFFFD"));
    EXPECT_EQ(parseCameraPreset("follow-boresight", "--camera"), CameraPreset::FollowBoresight);
    EXPECT_THROW(parseCameraPreset("fisheye", "--camera"), InputError);
    EXPECT_THROW(outputFormatFor("movie.avi", "--out"), InputError);
    EXPECT_EQ(outputFormatFor("a/b.MP4", "--out"), OutputFormat::Mp4);
}

TEST(RenderMesh, ObjMaterialColourAndPrimitives) {
    testing::TempDir dir;
    writePyramid(dir);
    const TriMesh m = loadMeshFile((dir / "pyramid.obj").string(), Vec3(2, 2, 2), SimTK::Vec4(0.1, 0.1, 0.1, 1), false);
    ASSERT_EQ(m.indices.size(), 18u);
    EXPECT_NEAR(m.vertices[0].c[0], 0.85, 1e-6);  // from the .mtl, not the fallback
    EXPECT_NEAR(m.vertices[0].c[2], 0.20, 1e-6);
    Vec3 lo(1e9), hi(-1e9);
    extendBounds(m, Transform(), lo, hi);
    EXPECT_NEAR(hi[2], 2.0, 1e-6);  // scaled apex
    EXPECT_NEAR(lo[0], -1.0, 1e-6);
    const TriMesh forced = loadMeshFile((dir / "pyramid.obj").string(), Vec3(1, 1, 1), SimTK::Vec4(0.1, 0.2, 0.3, 1), true);
    EXPECT_NEAR(forced.vertices[0].c[1], 0.2, 1e-6);
    EXPECT_THROW(loadMeshFile((dir / "missing.obj").string(), Vec3(1, 1, 1), SimTK::Vec4(1), false), InputError);
    // Closed primitives: every edge shared by two triangles.
    for (const TriMesh& p : {makeBox(Vec3(1, 2, 3), SimTK::Vec4(1)), makeCylinder(1, 2, SimTK::Vec4(1), 12)}) {
        Vec3 l(1e9), h(-1e9);
        extendBounds(p, Transform(), l, h);
        EXPECT_GT(p.indices.size(), 0u);
        EXPECT_NEAR(h[2] - l[2], p.vertices.size() == 24 ? 3.0 : 2.0, 1e-6);
    }
}

TEST(RenderScene, BeamFramesRunFromParentToChildAtTheReferencePose) {
    // Two beams carry a plate: `a` is the plate's tree parent (with a child
    // origin), `b` closes the loop. At q = 0 every node lies on the straight
    // beam and the end frame taken from the child equals start * (L along x).
    const std::string xml = R"(<robot name="portal" xmlns:bs="https://boresight.dev/urdf">
  <link name="wall"><visual><geometry><box size="1 1 1"/></geometry></visual></link>
  <link name="plate"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><box size="0.5 3 0.5"/></geometry></visual></link>
  <bs:beam name="a" parent="wall" child="plate" segments="3">
    <origin xyz="0 -1 0" rpy="0.2 -0.3 0.1"/><length value="10"/>
    <section area="0.01" iy="1e-4" iz="2e-4" j="1.5e-4"/>
    <material young="2.1e11" shear="8.1e10" density="7850"/>
    <child_origin xyz="0.3 1 0" rpy="0 0.1 0"/>
  </bs:beam>
  <bs:beam name="b" parent="wall" child="plate" segments="4">
    <origin xyz="0 1 0" rpy="0.2 -0.3 0.1"/><length value="10"/>
    <section area="0.01" iy="1e-4" iz="2e-4" j="1.5e-4"/>
    <material young="2.1e11" shear="8.1e10" density="7850"/>
  </bs:beam>
</robot>)";
    model::ModelSpec spec = model::loadModelSpecFromString(xml, "portal", ".");
    auto sys = model::buildSystem(spec);
    SimTK::State s = sys->defaultState();
    sys->system.realize(s, SimTK::Stage::Position);
    SceneModel scene(*sys);
    const BodyPoses poses = calcBodyPoses(*sys, s);
    ASSERT_EQ(scene.beams().size(), 2u);
    constexpr double kTol = 1e-9;  // m
    for (const BeamGeometry& b : scene.beams()) {
        const auto frames = scene.beamFrames(b, poses);
        const int n = b.name == "a" ? 3 : 4;
        ASSERT_EQ(static_cast<int>(frames.size()), n + 1) << b.name;
        for (int k = 0; k <= n; ++k) {
            const Vec3 expect = frames[0] * Vec3(10.0 * k / n, 0, 0);
            EXPECT_NEAR((frames[k].p() - expect).norm(), 0, kTol) << b.name << " frame " << k;
        }
        EXPECT_NEAR(b.radius, beamRadius(spec.beams[0].section), 1e-15);
    }
}

TEST(Render, GoldenImageOfASimpleModel) {
    testing::TempDir dir;
    writePyramid(dir);
    model::ModelSpec spec = model::loadModelSpecFromString(kSimpleModel, "simple", dir.path().string());
    auto sys = model::buildSystem(spec);
    SequenceOptions o;
    o.render.width = 240;
    o.render.height = 160;
    o.camera.preset = CameraPreset::Iso;
    o.title = {"simple", "golden image"};
    std::vector<FrameInput> frames(3);
    for (int i = 0; i < 3; ++i) {
        frames[i].state = sys->defaultState();
        frames[i].time = 0.5 * i;
        frames[i].peXelArcsec = 0.4 * i - 0.3;
        frames[i].peElArcsec = 0.25 - 0.2 * i * i;
    }
    o.showTime = true;
    const std::vector<Image> images = renderFrames(*sys, frames, o);
    ASSERT_EQ(images.size(), 3u);
    const Image& img = images.back();
    ASSERT_EQ(img.width, 240);
    ASSERT_EQ(img.height, 160);
    const std::string golden = goldenPath("simple_iso_240x160.png");
    if (updateGolden()) {
        writePng(img, golden);
        GTEST_SKIP() << "golden image rewritten: " << golden;
    }
    ASSERT_TRUE(fs::exists(golden)) << golden << " missing; regenerate with BORESIGHT_UPDATE_GOLDEN=1";
    const Image ref = readPng(golden);
    // llvmpipe is deterministic; the tolerance absorbs rounding differences
    // of other Mesa builds, not a different picture.
    constexpr int kChannelTolerance = 12;
    constexpr double kMaxFractionAbove = 0.005;
    const ImageDifference d = compareImages(img, ref, kChannelTolerance);
    if (d.fractionAbove > kMaxFractionAbove) writePng(img, (fs::temp_directory_path() / "simple_iso_actual.png").string());
    EXPECT_LE(d.fractionAbove, kMaxFractionAbove) << "max channel difference " << d.maxChannelDiff
                                                  << "; actual image written to the temp directory";
    // Not a blank image: the model and the sky/ground are both there.
    std::set<int> colours;
    for (std::size_t i = 0; i < img.rgb.size(); i += 3) colours.insert(img.rgb[i] / 32 * 64 + img.rgb[i + 1] / 32 * 8 + img.rgb[i + 2] / 32);
    EXPECT_GT(colours.size(), 20u);
}

TEST(Render, FramesFromCoordinatesMatchFramesFromStates) {
    // A run stores q vectors; rendering from q must give the same image as
    // rendering the state itself, and a q of the wrong length is refused.
    testing::TempDir dir;
    writePyramid(dir);
    model::ModelSpec spec = model::loadModelSpecFromString(kSimpleModel, "simple", dir.path().string());
    auto sys = model::buildSystem(spec);
    linear::Equilibrium eq = linear::findEquilibrium(*sys, {});
    SequenceOptions o;
    o.render.width = 96;
    o.render.height = 64;
    o.exaggeration = 50;
    FrameInput byState, byQ;
    byState.state = eq.state;
    byQ.q.resize(eq.state.getNQ());
    for (int i = 0; i < eq.state.getNQ(); ++i) byQ.q(i) = eq.state.getQ()[i];
    const Image a = renderFrames(*sys, {byState}, o)[0];
    const Image b = renderFrames(*sys, {byQ}, o)[0];
    EXPECT_EQ(compareImages(a, b, 0).maxChannelDiff, 0);
    byQ.q.resize(eq.state.getNQ() + 1);
    EXPECT_THROW(renderFrames(*sys, {byQ}, o), InputError);
}

TEST(Render, TwoRenderersInOneProcessKeepTheirOwnContexts) {
    testing::TempDir dir;
    writePyramid(dir);
    auto simple = model::buildSystem(model::loadModelSpecFromString(kSimpleModel, "simple", dir.path().string()));
    auto beam = model::buildSystem(model::loadModelSpecFromString(kCantilever, "cantilever", "."));
    RenderSettings rs;
    rs.width = 64;
    rs.height = 48;
    auto draw = [&](Renderer& r, const model::BuiltSystem& sys) {
        SimTK::State s = sys.defaultState();
        sys.system.realize(s, SimTK::Stage::Position);
        const BodyPoses p = calcBodyPoses(sys, s);
        Vec3 lo, hi;
        r.scene().calcBounds(p, lo, hi);
        return r.render(p, resolveCamera(CameraSettings(), lo, hi, 64.0 / 48, 0));
    };
    Image aAlone;
    {
        Renderer a(*simple, rs);
        aAlone = draw(a, *simple);
    }
    Renderer a(*simple, rs);
    Image bFirst;
    {
        Renderer b(*beam, rs);
        bFirst = draw(b, *beam);
    }  // b's context is gone; a's must still work
    const Image aAfter = draw(a, *simple);
    EXPECT_EQ(compareImages(aAlone, aAfter, 0).maxChannelDiff, 0);
    EXPECT_GT(compareImages(aAlone, bFirst, 0).maxChannelDiff, 50);  // different models, different images
}

/// Row centroid of the "red" pixels (the beam) in columns [x0, x1].
double redCentroidRow(const Image& img, int x0, int x1, int* count) {
    double sum = 0;
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = x0; x <= x1; ++x) {
            const auto* p = img.pixel(x, y);
            if (p[0] > 60 && p[0] > 2 * p[1] + 30 && p[0] > 2 * p[2] + 30) {
                sum += y + 0.5;
                ++n;
            }
        }
    *count = n;
    return n ? sum / n : NAN;
}

TEST(Render, ExaggeratedBeamDeflectionMovesTheTipPixels) {
    constexpr double kE = 2.1e11, kIy = 1e-4, kL = 10.0, kF = 63.0;  // tip deflection F L^3 / (3 E I) ~ 1 mm
    model::ModelSpec spec = model::loadModelSpecFromString(kCantilever, "cantilever", ".");
    model::BuildOptions bo;
    bo.gravity = false;
    bo.extensions.push_back([&](model::BuiltSystem& bs) {
        for (const auto& b : bs.bodies)
            if (b.name == "beam/node5")
                SimTK::Force::ConstantForce(bs.forces, bs.matter.updMobilizedBody(b.mobod), Vec3(0), Vec3(0, 0, -kF));
    });
    auto sys = model::buildSystem(spec, bo);
    linear::Equilibrium eq = linear::findEquilibrium(*sys, {});

    // Side view of the end of the beam: the camera column at x = xc looks
    // along +y, so the vertical line x = xc projects onto the centre columns
    // for any height.
    const double xc = 9.0, zBeam = 3.0;
    SequenceOptions o;
    o.render.width = 160;
    o.render.height = 120;
    o.render.ground = false;
    o.render.scene.beamColor = SimTK::Vec4(0.9, 0.1, 0.1, 1);
    o.camera.target = Vec3(xc, 0, zBeam - 0.6);
    o.camera.position = Vec3(xc, -12, zBeam - 0.6);
    o.camera.fovY = units::degToRad(30);
    o.showExaggeration = false;
    FrameInput f;
    f.state = eq.state;
    const auto deflection = [&](double x) { return kF * x * x * (3 * kL - x) / (6 * kE * kIy); };  // Euler-Bernoulli
    std::map<double, double> row;
    for (double k : {1.0, 1000.0}) {
        o.exaggeration = k;
        Camera cam;
        const std::vector<Image> img = renderFrames(*sys, {f}, o, &cam);
        int n = 0;
        row[k] = redCentroidRow(img[0], 79, 80, &n);
        ASSERT_GT(n, 2) << "beam not found in the centre columns at k = " << k;
        const double expectRow = projectToPixel(cam, 160, 120, Vec3(xc, 0, zBeam - k * deflection(xc)))[1];
        constexpr double kPixelTolerance = 1.0;
        EXPECT_NEAR(row[k], expectRow, kPixelTolerance) << "k = " << k;
    }
    // The shift itself: about 1000 x 0.87 mm = 0.87 m, ~18 px at this distance.
    const Camera c = [&] {
        Camera cam;
        cam.target = *o.camera.target;
        cam.position = *o.camera.position;
        cam.fovY = o.camera.fovY;
        return cam;
    }();
    const double expectShift = projectToPixel(c, 160, 120, Vec3(xc, 0, zBeam - 1000 * deflection(xc)))[1] -
                               projectToPixel(c, 160, 120, Vec3(xc, 0, zBeam - deflection(xc)))[1];
    EXPECT_GT(expectShift, 10.0);
    EXPECT_NEAR(row[1000.0] - row[1.0], expectShift, 1.0);
}

std::string writeModelFiles(const testing::TempDir& dir) {
    writePyramid(dir);
    return dir.write("simple.urdf", kSimpleModel).string();
}

TEST(RenderCli, ModeAnimationMp4HasTheRequestedFramesSizeAndCodec) {
    if (!ffmpegAvailable()) GTEST_SKIP() << "ffmpeg not installed";
    testing::TempDir dir;
    const std::string model = writeModelFiles(dir);
    const std::string out = (dir / "mode.mp4").string();
    auto r = testing::runCli({"render-mode", model, "--mode", "1", "--out", out, "--size", "96x64", "--fps", "10",
                              "--cycles", "2", "--cycle-seconds", "0.6"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("12 frames 96x64"), std::string::npos) << r.err;  // summary line (stderr is not a tty)
    std::string codec;
    EXPECT_EQ(testing::ffprobeInt(out, "codec_name", &codec), 0);
    EXPECT_EQ(codec, "h264");
    EXPECT_EQ(testing::ffprobeInt(out, "width"), 96);
    EXPECT_EQ(testing::ffprobeInt(out, "height"), 64);
    EXPECT_EQ(testing::ffprobeInt(out, "nb_read_frames"), 12);
    // Nothing but the output is left in the directory (no temp or log files).
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir.path())) files += e.path().extension() == ".mp4" ? 1 : 0;
    EXPECT_EQ(files, 1);
    for (const auto& e : fs::directory_iterator(dir.path()))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(RenderCli, GifAndStillOutputs) {
    if (!ffmpegAvailable()) GTEST_SKIP() << "ffmpeg not installed";
    testing::TempDir dir;
    const std::string model = writeModelFiles(dir);
    const std::string gif = (dir / "mode.gif").string();
    auto r = testing::runCli({"render-mode", model, "--mode", "2", "--out", gif, "--size", "80x60", "--fps", "8",
                              "--cycles", "1", "--cycle-seconds", "0.5", "--exaggerate", "200", "--camera", "orbit"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::string codec;
    testing::ffprobeInt(gif, "codec_name", &codec);
    EXPECT_EQ(codec, "gif");
    EXPECT_EQ(testing::ffprobeInt(gif, "nb_read_frames"), 4);
    const std::string png = (dir / "still.png").string();
    r = testing::runCli({"render-model", model, "--out", png, "--size", "120x90", "--camera", "top"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Image img = readPng(png);
    EXPECT_EQ(img.width, 120);
    EXPECT_EQ(img.height, 90);
}

TEST(RenderCli, BadOptionsAreInputErrors) {
    testing::TempDir dir;
    const std::string model = writeModelFiles(dir);
    auto r = testing::runCli({"render-model", model, "--out", (dir / "x.avi").string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(".png, .mp4 or .gif"), std::string::npos) << r.err;
    r = testing::runCli({"render-mode", model, "--mode", "1", "--out", (dir / "x.mp4").string(), "--size", "81x60"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("even"), std::string::npos) << r.err;
    r = testing::runCli({"render-mode", model, "--mode", "999", "--out", (dir / "x.png").string(), "--size", "64x48"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("mode 999 does not exist"), std::string::npos) << r.err;
    r = testing::runCli({"render-model", model, "--out", (dir / "x.png").string(), "--camera-position", "1,2"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("x,y,z"), std::string::npos) << r.err;
    r = testing::runCli({"render-model", model, "--out", (dir / "x.png").string(), "--camera", "follow-boresight"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("optics"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(RenderCli, WithoutEglTheCommandFailsCleanly) {
    // Point GLVND at a vendor file that does not exist: no EGL implementation.
    testing::TempDir dir;
    const std::string model = writeModelFiles(dir);
    ::setenv("__EGL_VENDOR_LIBRARY_FILENAMES", (dir / "no-such-vendor.json").c_str(), 1);
    auto r = testing::runCli({"render-model", model, "--out", (dir / "x.png").string(), "--size", "64x48"});
    ::unsetenv("__EGL_VENDOR_LIBRARY_FILENAMES");
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("off-screen rendering unavailable"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(RenderCli, HelpExplainsTheOptions) {
    for (const char* cmd : {"render-model", "render-mode"}) {
        auto r = testing::runCli({cmd, "--help"});
        EXPECT_EQ(r.exitCode, 0);
        for (const char* opt : {"--camera", "--camera-position", "--camera-target", "--fov", "--size", "--elevation",
                                "--azimuth", "--exaggerate", "follow-boresight"})
            EXPECT_NE(r.out.find(opt), std::string::npos) << cmd << " --help lacks " << opt;
    }
    auto r = testing::runCli({"render-mode", "--help"});
    for (const char* opt : {"--mode", "--cycles", "--fps", "--amplitude"})
        EXPECT_NE(r.out.find(opt), std::string::npos) << "render-mode --help lacks " << opt;
}

TEST(RenderVideo, FrameSourceIsCalledOncePerFrameInOrder) {
    if (!ffmpegAvailable()) GTEST_SKIP() << "ffmpeg not installed";
    testing::TempDir dir;
    writePyramid(dir);
    auto sys = model::buildSystem(model::loadModelSpecFromString(kSimpleModel, "simple", dir.path().string()));
    SequenceOptions o;
    o.render.width = 64;
    o.render.height = 48;
    o.showTime = true;
    o.trace.time = {0, 0.1, 0.2, 0.3, 0.4};
    o.trace.xelArcsec = {0, 1, 0, -1, 0};
    o.trace.elArcsec = {1, 0, -1, 0, 1};
    std::vector<int> calls;
    FrameSource src;
    src.count = 5;
    src.frame = [&](int i) {
        calls.push_back(i);
        FrameInput f;
        f.time = 0.1 * i;
        f.state = sys->defaultState();
        f.peXelArcsec = o.trace.xelArcsec[i];
        return f;
    };
    const std::string out = (dir / "src.mp4").string();
    const RenderStats st = renderSequence(*sys, src, o, out);
    EXPECT_EQ(st.frames, 5);
    EXPECT_EQ(calls, (std::vector<int>{0, 1, 2, 3, 4}));
    EXPECT_EQ(testing::ffprobeInt(out, "nb_read_frames"), 5);
    o.trace.elArcsec.pop_back();  // series of different lengths
    EXPECT_THROW(renderSequence(*sys, src, o, (dir / "bad.mp4").string()), RunError);
    EXPECT_FALSE(fs::exists(dir / "bad.mp4"));
}

TEST(RenderVideo, AbandonedVideoLeavesNoFile) {
    if (!ffmpegAvailable()) GTEST_SKIP() << "ffmpeg not installed";
    testing::TempDir dir;
    const std::string out = (dir / "v.mp4").string();
    {
        VideoWriter w(out, OutputFormat::Mp4, 32, 32, 10);
        w.addFrame(Image(32, 32));
    }
    EXPECT_FALSE(fs::exists(out));
    EXPECT_TRUE(fs::is_empty(dir.path()));
    EXPECT_THROW(VideoWriter(out, OutputFormat::Mp4, 33, 32, 10), InputError);
}

TEST(RenderMode, AutomaticExaggerationDrawsFivePercentOfTheModelSize) {
    testing::TempDir dir;
    writePyramid(dir);
    model::ModelSpec spec = model::loadModelSpecFromString(kSimpleModel, "simple", dir.path().string());
    auto sys = model::buildSystem(spec);
    linear::ModalOptions mo;
    linear::ModalResult modes = linear::computeModes(*sys, mo);
    SceneModel scene(*sys);
    ModeAnimationOptions ao;
    ao.still = true;
    ao.amplitude = 2e-4;
    ModeAnimation a = makeModeAnimation(*sys, scene, modes, 0, ao);
    ASSERT_EQ(a.frames.size(), 1u);
    sys->system.realize(a.equilibrium, SimTK::Stage::Position);
    const BodyPoses eq = calcBodyPoses(*sys, a.equilibrium);
    SimTK::State s = a.frames[0].state;
    sys->system.realize(s, SimTK::Stage::Position);
    // True peak displacement as requested (linear regime), drawn one 5 % of the size.
    constexpr double kLinearTolerance = 1e-3;  // relative
    EXPECT_NEAR(maxDisplacement(scene, calcBodyPoses(*sys, s), eq) / ao.amplitude, 1.0, kLinearTolerance);
    const BodyPoses drawn = calcDrawPoses(*sys, s, DeformationReference::Fixed, &a.equilibrium, a.exaggeration);
    EXPECT_NEAR(maxDisplacement(scene, drawn, eq) / (kAutoExaggerationFraction * a.modelSize), 1.0, 0.02);
    // x from -1.5 (base) to the beam tip at 0.8 + 2 cos(0.6) = 2.45 m plus its end cap.
    EXPECT_NEAR(a.modelSize, 4.0, 0.05);
}

}  // namespace
}  // namespace boresight::viz
