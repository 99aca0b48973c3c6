#include "viz/render_sequence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "src/common/error.hpp"
#include "src/linear/mechanics.hpp"
#include "viz/render_video.hpp"

namespace boresight::viz {

using SimTK::Vec3;

namespace {

SimTK::State stateFor(const model::BuiltSystem& sys, const FrameInput& f, std::size_t index) {
    if (f.state.getNumSubsystems() > 0) {
        SimTK::State s = f.state;
        sys.system.realize(s, SimTK::Stage::Position);
        return s;
    }
    SimTK::State s = sys.defaultState();
    if (f.q.size() != s.getNQ())
        throw InputError("", "frame " + std::to_string(index),
                         "has " + std::to_string(f.q.size()) + " generalized coordinates, the model has " +
                             std::to_string(s.getNQ()));
    for (int i = 0; i < s.getNQ(); ++i) s.updQ()[i] = f.q(i);
    sys.system.realize(s, SimTK::Stage::Position);
    return s;
}

std::string formatExaggeration(double k) {
    char b[64];
    if (k >= 100) std::snprintf(b, sizeof b, "%.0f", k);
    else std::snprintf(b, sizeof b, "%.3g", k);
    return b;
}

using FrameSink = std::function<void(const Image&, int index)>;

/// The trace of a vector of frames (their PE values), if any carries one.
PeTrace traceOf(const std::vector<FrameInput>& frames) {
    PeTrace t;
    const bool anyPe = std::any_of(frames.begin(), frames.end(),
                                   [](const FrameInput& f) { return f.peXelArcsec || f.peElArcsec; });
    if (!anyPe) return t;
    for (const FrameInput& f : frames) {
        t.time.push_back(f.time);
        t.xelArcsec.push_back(f.peXelArcsec ? *f.peXelArcsec : NAN);
        t.elArcsec.push_back(f.peElArcsec ? *f.peElArcsec : NAN);
    }
    return t;
}

RenderStats renderImpl(const model::BuiltSystem& sys, const FrameSource& source, const SequenceOptions& opt,
                       const FrameSink& sink, Camera* cameraUsed, ProgressBar* progress) {
    if (source.count <= 0 || !source.frame) throw InputError("", "", "nothing to render: the frame sequence is empty");
    if (!(opt.exaggeration >= 0) || !std::isfinite(opt.exaggeration))
        throw InputError("", "--exaggerate", "deformation exaggeration must be a finite number >= 0");
    if (opt.reference == DeformationReference::Fixed && !opt.referenceState)
        throw RunError("renderSequence: a fixed deformation reference needs options.referenceState");
    Renderer renderer(sys, opt.render);
    RenderStats stats;
    stats.glRenderer = renderer.glDescription();
    stats.width = opt.render.width;
    stats.height = opt.render.height;

    SimTK::State reference;
    if (opt.referenceState) {
        reference = *opt.referenceState;
        sys.system.realize(reference, SimTK::Stage::Position);
    }
    const SimTK::State* refPtr = opt.referenceState ? &reference : nullptr;
    const double aspect = double(opt.render.width) / opt.render.height;

    // Framing from the first frame.
    FrameInput first = source.frame(0);
    Vec3 lo, hi;
    std::vector<Vec3> framing;
    {
        const SimTK::State s0 = stateFor(sys, first, 0);
        const BodyPoses p0 = calcDrawPoses(sys, s0, opt.reference, refPtr, opt.exaggeration);
        renderer.scene().calcBounds(p0, lo, hi);
        renderer.setSceneBounds(lo, hi);
        framing = renderer.scene().framingPoints(p0);
    }

    Overlay base;
    base.title = opt.title;
    base.notes = opt.notes;
    if (opt.showExaggeration && opt.exaggeration != 1.0)
        base.notes.insert(base.notes.begin(), "deformation \u00D7" + formatExaggeration(opt.exaggeration));
    const PeTrace& tr = opt.trace;
    if (opt.showTrace && tr.time.size() > 1) {
        if (tr.xelArcsec.size() != tr.time.size() || tr.elArcsec.size() != tr.time.size())
            throw RunError("renderSequence: the PE trace has time, XEL and EL series of different lengths");
        base.trace = {TraceSeries{"XEL", Vec3(0.12, 0.39, 0.75), tr.time, tr.xelArcsec},
                      TraceSeries{"EL", Vec3(0.84, 0.22, 0.17), tr.time, tr.elArcsec}};
        base.traceStart = tr.time.front();
        base.traceEnd = tr.time.back();
    }

    const int n = source.count;
    for (int i = 0; i < n; ++i) {
        const FrameInput f = i == 0 ? std::move(first) : source.frame(i);
        const SimTK::State s = stateFor(sys, f, i);
        const BodyPoses poses = calcDrawPoses(sys, s, opt.reference, refPtr, opt.exaggeration);
        std::optional<Vec3> boresight;
        if (opt.camera.preset == CameraPreset::FollowBoresight && !opt.camera.position) {
            boresight = boresightDirection(sys, calcBodyPoses(sys, s));
            if (!boresight)
                throw InputError(sys.spec().file, "bs:optics",
                                 "camera follow-boresight needs the model's optics (M1 frame); the model has none");
        }
        const Camera cam = resolveCamera(opt.camera, framing, aspect, n > 1 ? double(i) / n : 0.0, boresight);
        if (cameraUsed && i == 0) *cameraUsed = cam;
        Overlay ov = base;
        if (opt.showTime) ov.time = f.time;
        if (opt.showPe) {
            ov.peXelArcsec = f.peXelArcsec;
            ov.peElArcsec = f.peElArcsec;
        }
        ov.traceNow = f.time;
        const Image img = renderer.render(poses, cam, ov);
        sink(img, i);
        if (progress) progress->update(i + 1);
    }
    stats.frames = n;
    return stats;
}

}  // namespace

std::optional<Vec3> boresightDirection(const model::BuiltSystem& sys, const BodyPoses& poses) {
    const model::ModelSpec& spec = sys.spec();
    if (!spec.optics.present) return std::nullopt;
    auto it = sys.linkBodies.find(spec.optics.m1.link);
    if (it == sys.linkBodies.end()) return std::nullopt;
    const SimTK::Transform X_GS = poses[it->second] * spec.optics.m1.X_LS;
    return Vec3(X_GS.R().z());
}

double calcModelSize(const SceneModel& scene, const BodyPoses& poses) {
    Vec3 lo, hi;
    scene.calcBounds(poses, lo, hi);
    return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
}

namespace {
FrameSource sourceOf(const std::vector<FrameInput>& frames) {
    FrameSource src;
    src.count = static_cast<int>(frames.size());
    src.frame = [&frames](int i) { return frames[i]; };
    return src;
}
SequenceOptions withTrace(const std::vector<FrameInput>& frames, const SequenceOptions& options) {
    SequenceOptions o = options;
    if (o.trace.time.empty()) o.trace = traceOf(frames);
    return o;
}
}  // namespace

std::vector<Image> renderFrames(const model::BuiltSystem& sys, const std::vector<FrameInput>& frames,
                                const SequenceOptions& options, Camera* cameraUsed) {
    std::vector<Image> out;
    renderImpl(
        sys, sourceOf(frames), withTrace(frames, options), [&](const Image& img, int) { out.push_back(img); },
        cameraUsed, nullptr);
    return out;
}

RenderStats renderSequence(const model::BuiltSystem& sys, const std::vector<FrameInput>& frames,
                           const SequenceOptions& options, const std::string& outputPath) {
    return renderSequence(sys, sourceOf(frames), withTrace(frames, options), outputPath);
}

RenderStats renderSequence(const model::BuiltSystem& sys, const FrameSource& source, const SequenceOptions& options,
                           const std::string& outputPath) {
    const OutputFormat format = outputFormatFor(outputPath, "--out");
    if (format == OutputFormat::Png && source.count != 1)
        throw InputError("", "--out", "a PNG holds one frame but " + std::to_string(source.count) +
                                          " were requested; write .mp4 or .gif");
    return writeRendered(outputPath, format, options.render.width, options.render.height, options.fps, source.count,
                         options.progressLabel, [&](const auto& emit, ProgressBar& progress) {
                             return renderImpl(
                                 sys, source, options, [&](const Image& img, int) { emit(img); }, nullptr, &progress);
                         });
}

RenderStats writeRendered(const std::string& outputPath, OutputFormat format, int width, int height, double fps, int count,
                          const std::string& progressLabel,
                          const std::function<RenderStats(const std::function<void(const Image&)>& emit,
                                                          ProgressBar& progress)>& draw) {
    std::unique_ptr<VideoWriter> video;
    if (format != OutputFormat::Png) video = std::make_unique<VideoWriter>(outputPath, format, width, height, fps);
    ProgressBar progress(progressLabel, count);
    RenderStats stats = draw(
        [&](const Image& img) {
            if (video) video->addFrame(img);
            else writePng(img, outputPath);
        },
        progress);
    if (video) video->finish();
    stats.seconds = progress.elapsedSeconds();
    stats.framesPerSecond = stats.seconds > 0 ? stats.frames / stats.seconds : 0;
    stats.output = outputPath;
    progress.finish(stats.frames, stats.width, stats.height, outputPath);
    return stats;
}

ModeAnimation makeModeAnimation(const model::BuiltSystem& sys, const SceneModel& scene,
                                const linear::ModalResult& modes, int index, const ModeAnimationOptions& o) {
    if (index < 0 || index >= static_cast<int>(modes.modes.size()))
        throw InputError("", "--mode",
                         "mode " + std::to_string(index + 1) + " does not exist (the model has " +
                             std::to_string(modes.modes.size()) + " modes at this pose)");
    if (!(o.amplitude > 0)) throw InputError("", "--amplitude", "mode amplitude must be > 0 m");
    if (o.exaggeration && !(*o.exaggeration > 0)) throw InputError("", "--exaggerate", "exaggeration must be > 0");
    if (!o.still && (o.cycles < 1 || !(o.secondsPerCycle > 0) || !(o.fps > 0)))
        throw InputError("", "--cycles", "cycles must be >= 1, seconds per cycle and fps > 0");
    const linear::Mode& mode = modes.modes[index];
    ModeAnimation a;
    a.equilibrium = modes.equilibrium.state;
    sys.system.realize(a.equilibrium, SimTK::Stage::Position);
    const BodyPoses eqPoses = calcBodyPoses(sys, a.equilibrium);
    a.modelSize = calcModelSize(scene, eqPoses);

    // Displacement per unit shape, measured with a tiny (linear) probe.
    const double shapeMax = mode.shape.cwiseAbs().maxCoeff();
    if (!(shapeMax > 0)) throw RunError("mode " + std::to_string(index + 1) + " has an empty shape vector");
    const double probe = 1e-7 / shapeMax;
    SimTK::State ps = linear::perturbPositions(sys, a.equilibrium, probe * mode.shape);
    sys.system.realize(ps, SimTK::Stage::Position);
    const double dProbe = maxDisplacement(scene, calcBodyPoses(sys, ps), eqPoses);
    if (!(dProbe > 0))
        throw RunError("mode " + std::to_string(index + 1) + " moves no drawn geometry (only bodies without visuals)");
    a.shapeScale = o.amplitude * probe / dProbe;
    a.amplitude = o.amplitude;
    a.exaggeration = o.exaggeration ? *o.exaggeration : kAutoExaggerationFraction * a.modelSize / o.amplitude;

    const int n = o.still ? 1 : std::max(1, static_cast<int>(std::lround(o.cycles * o.secondsPerCycle * o.fps)));
    for (int i = 0; i < n; ++i) {
        const double phase = o.still ? SimTK::Pi / 2 : 2 * SimTK::Pi * o.cycles * double(i) / n;
        FrameInput f;
        f.time = o.still ? 0.0 : i / o.fps;
        f.state = linear::perturbPositions(sys, a.equilibrium, a.shapeScale * std::sin(phase) * mode.shape);
        a.frames.push_back(std::move(f));
    }
    return a;
}

}  // namespace boresight::viz
