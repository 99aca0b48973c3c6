#include "viz/render_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>

#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/model/parser.hpp"
#include "src/sim/run_directory.hpp"
#include "viz/render_video.hpp"

namespace fs = std::filesystem;

namespace boresight::viz {

using SimTK::Vec3;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Largest number of frames one rendering may ask for (a typo in --speed
/// should not start a week-long render).
constexpr std::size_t kMaxFrames = 1000000;
/// Camera fitting: sampled frames per second of video, and their maximum.
constexpr double kCameraSamplesPerVideoSecond = 2.0;
constexpr std::size_t kMaxCameraSamples = 240;
/// Smoothing of the followed target: Gaussian, sigma in seconds of video.
constexpr double kCameraSmoothingS = 1.0;

std::string formatNumber(double v) {
    char b[64];
    if (std::abs(v) >= 100) std::snprintf(b, sizeof b, "%.0f", v);
    else std::snprintf(b, sizeof b, "%.3g", v);
    return b;
}

std::string formatDeg(double rad) {
    double deg = units::radToDeg(rad);
    if (std::abs(deg) < 5e-4) deg = 0;  // no "-0.000"
    char b[64];
    std::snprintf(b, sizeof b, "%.3f\u00B0", deg);
    std::string s = b;
    if (s[0] == '-') s = "\u2212" + s.substr(1);
    return s;
}

}  // namespace

// ------------------------------------------------------------- run record

RunRecord makeRunRecord(const sim::RunDirectory& d) {
    RunRecord r;
    r.dir = d.dir;
    r.resolvedPath = d.resolvedPath;
    r.caseName = d.summary.caseName;
    r.status = d.summary.status;
    r.error = d.summary.error;
    r.modelFile = d.resolved.provenance.modelFile;
    r.modelSha256 = d.resolved.provenance.modelSha256;
    r.overrides = d.resolved.overrides;
    r.frames = d.readFrames();
    const std::size_t finite = sim::firstNonFiniteFrame(r.frames);
    if (finite == 0)
        throw InputError(d.timeseriesPath, "/frames/q",
                         "the first frame already has non-finite coordinates: nothing can be drawn");
    if (finite < r.frames.count()) {
        r.droppedFrames = r.frames.count() - finite;
        r.frames.time.resize(finite);
        r.frames.q.resize(finite * static_cast<std::size_t>(r.frames.nq));
    }
    r.t = d.readChannel("t");
    r.peXel = d.readChannel("pe_xel");
    r.peEl = d.readChannel("pe_el");
    r.azEnc = d.readChannel("az_enc");
    r.elEnc = d.readChannel("el_enc");
    for (const auto* v : {&r.peXel, &r.peEl, &r.azEnc, &r.elEnc})
        if (v->size() != r.t.size())
            throw InputError(d.timeseriesPath, "/timeseries",
                             "channels of different lengths (t has " + std::to_string(r.t.size()) + " samples)");
    return r;
}

RunRecord loadRunRecord(const std::string& dir) { return makeRunRecord(sim::readRunDirectory(dir)); }

RunModel loadRunModel(const RunRecord& run, bool allowChanged, const std::string& modelFile) {
    RunModel m;
    const std::string& resolvedPath = run.resolvedPath;
    m.modelFile = modelFile.empty() ? run.modelFile : modelFile;
    if (!fs::exists(m.modelFile)) {
        if (modelFile.empty())
            throw InputError(resolvedPath, "provenance.model_file",
                             "the run's model file " + m.modelFile +
                                 " does not exist (moved, or the run came from another machine?); give it with "
                                 "--model FILE");
        throw InputError(m.modelFile, "", "no such model file (--model)");
    }
    m.sha256 = sha256File(m.modelFile);
    m.changed = m.sha256 != run.modelSha256;
    if (m.changed && !allowChanged)
        throw InputError(m.modelFile, "",
                         "changed since the run (SHA-256 " + m.sha256.substr(0, 12) + "..., the run recorded " +
                             run.modelSha256.substr(0, 12) + "... in " + resolvedPath +
                             "): the recorded coordinates may not fit this model. Rerun the case, or pass "
                             "--allow-model-change to render anyway");
    const model::ModelSpec spec = model::loadModel(m.modelFile, run.overrides, resolvedPath + ": case: overrides");
    m.system = model::buildSystem(spec);
    const int nq = m.system->defaultState().getNQ();
    if (nq != run.frames.nq)
        throw InputError(m.modelFile, "",
                         "has " + std::to_string(nq) + " generalized coordinates but the run recorded " +
                             std::to_string(run.frames.nq) + " per frame: it is not the model of this run");
    return m;
}

// ------------------------------------------------------------- planning

RunFramePlan planRunFrames(const std::vector<double>& times, const RunWindow& w) {
    if (times.empty()) throw InputError("", "", "the run recorded no frames");
    if (!(w.speed > 0) || !std::isfinite(w.speed))
        throw InputError("", "--speed", "playback speed must be a finite number > 0 (1 = real time)");
    if (!(w.fps > 0) || !std::isfinite(w.fps)) throw InputError("", "--fps", "frame rate must be > 0");
    const double t0 = times.front(), t1 = times.back();
    const double eps = 1e-9 * std::max(1.0, std::max(std::abs(t0), std::abs(t1)));
    char span[128];
    std::snprintf(span, sizeof span, "the recorded frames span t = %.6g .. %.6g s", t0, t1);
    auto checkInside = [&](double t, const char* option) {
        if (!std::isfinite(t) || t < t0 - eps || t > t1 + eps) {
            char b[64];
            std::snprintf(b, sizeof b, "t = %.6g s", t);
            throw InputError("", option, std::string(b) + " is outside the run: " + span);
        }
        return std::min(std::max(t, t0), t1);
    };
    // Recorded frame bracketing time t (t in [t0, t1]): lower index and weight.
    auto bracket = [&](double t) {
        RunFramePlan::Frame f;
        f.time = t;
        auto it = std::upper_bound(times.begin(), times.end(), t);
        std::size_t hi = static_cast<std::size_t>(it - times.begin());
        if (hi == 0) hi = 1;
        if (hi >= times.size()) {
            f.lower = times.size() - 1;
            f.weight = 0;
            return f;
        }
        f.lower = hi - 1;
        f.weight = (t - times[f.lower]) / (times[hi] - times[f.lower]);
        if (f.weight < 1e-12) f.weight = 0;
        if (f.weight > 1 - 1e-12) {
            f.lower = hi;
            f.weight = 0;
        }
        return f;
    };

    RunFramePlan plan;
    if (w.still) {
        if (w.end)
            throw InputError("", "--end",
                             "a PNG is a single frame: choose its time with --start (default: the last frame)");
        const double t = w.start ? checkInside(*w.start, "--start") : t1;
        plan.frames.push_back(bracket(t));
        plan.interpolated = plan.frames[0].weight != 0;
        plan.start = plan.end = t;
        return plan;
    }
    const double start = w.start ? checkInside(*w.start, "--start") : t0;
    const double end = w.end ? checkInside(*w.end, "--end") : t1;
    if (times.size() < 2)
        throw InputError("", "", "the run recorded a single frame (t = " + formatNumber(t0) +
                                     " s): render it as a .png");
    if (!(end > start)) {
        char b[160];
        std::snprintf(b, sizeof b, "the window must end after it starts (start %.6g s, end %.6g s)", start, end);
        throw InputError("", w.end ? "--end" : "--start", b);
    }
    const double dtOut = w.speed / w.fps;
    const double nReal = std::floor((end - start) / dtOut + 1e-9) + 1;
    if (nReal > double(kMaxFrames))
        throw InputError("", "--speed",
                         "the window of " + formatNumber(end - start) + " s at " + formatNumber(w.speed) +
                             "x real time and " + formatNumber(w.fps) + " fps would be " + formatNumber(nReal) +
                             " frames (at most " + std::to_string(kMaxFrames) + "); raise --speed or shorten the "
                             "window");
    const std::size_t n = static_cast<std::size_t>(nReal);
    const double dtRec = (t1 - t0) / double(times.size() - 1);
    plan.interpolated = dtOut < dtRec * (1 - 1e-6);
    plan.start = start;
    plan.end = end;
    plan.frames.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double nominal = std::min(start + double(i) * dtOut, end);
        RunFramePlan::Frame f = bracket(nominal);
        if (!plan.interpolated && f.weight != 0) {
            // Decimation: the nearest recorded frame, shown at its own time.
            if (f.weight >= 0.5) ++f.lower;
            f.weight = 0;
            f.time = times[f.lower];
        }
        plan.frames.push_back(f);
    }
    return plan;
}

SimTK::State calcRunFrameState(const model::BuiltSystem& sys, const sim::RecordedFrames& frames,
                               const RunFramePlan::Frame& f) {
    if (f.lower >= frames.count()) throw RunError("calcRunFrameState: frame index out of range");
    SimTK::State s = sys.defaultState();
    if (s.getNQ() != frames.nq)
        throw RunError("calcRunFrameState: the model has " + std::to_string(s.getNQ()) +
                       " coordinates, the frames " + std::to_string(frames.nq));
    const double* a = frames.row(f.lower);
    SimTK::Vector& q = s.updQ();
    if (f.weight == 0 || f.lower + 1 >= frames.count()) {
        for (int i = 0; i < frames.nq; ++i) q[i] = a[i];
    } else {
        const double* b = frames.row(f.lower + 1);
        for (int i = 0; i < frames.nq; ++i) q[i] = (1 - f.weight) * a[i] + f.weight * b[i];
        // Interpolated quaternions (ball and free mobilizers: one q more than u) are renormalised.
        for (SimTK::MobilizedBodyIndex ix(1); ix < sys.matter.getNumBodies(); ++ix) {
            const SimTK::MobilizedBody& mb = sys.matter.getMobilizedBody(ix);
            if (mb.getNumQ(s) != mb.getNumU(s) + 1) continue;
            SimTK::Vector v = mb.getQAsVector(s);
            double norm = 0;
            for (int k = 0; k < 4; ++k) norm += v[k] * v[k];
            norm = std::sqrt(norm);
            if (norm > 0)
                for (int k = 0; k < 4; ++k) v[k] /= norm;
            mb.setQFromVector(s, v);
        }
    }
    s.setTime(f.time);
    sys.system.realize(s, SimTK::Stage::Position);
    return s;
}

double interpolateSeries(const std::vector<double>& t, const std::vector<double>& v, double time) {
    if (t.empty() || v.size() != t.size() || !(time >= t.front()) || !(time <= t.back())) return kNaN;
    auto it = std::upper_bound(t.begin(), t.end(), time);
    std::size_t hi = static_cast<std::size_t>(it - t.begin());
    if (hi >= t.size()) return v.back();
    if (hi == 0) return v.front();
    const std::size_t lo = hi - 1;
    const double w = (time - t[lo]) / (t[hi] - t[lo]);
    if (w == 0) return v[lo];
    return (1 - w) * v[lo] + w * v[hi];
}

PeTrace makeRunTrace(const RunRecord& run, double start, double end, std::size_t maxPoints) {
    PeTrace tr;
    const auto& t = run.t;
    const std::size_t i0 = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), start) - t.begin());
    const std::size_t i1 = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), end) - t.begin());
    if (i1 <= i0) return tr;
    auto push = [&](std::size_t i) {
        tr.time.push_back(t[i]);
        tr.xelArcsec.push_back(units::radToArcsec(run.peXel[i]));
        tr.elArcsec.push_back(units::radToArcsec(run.peEl[i]));
    };
    const std::size_t count = i1 - i0;
    maxPoints = std::max<std::size_t>(maxPoints, 8);
    if (count <= maxPoints) {
        for (std::size_t i = i0; i < i1; ++i) push(i);
        return tr;
    }
    // Up to four samples per bin: the minimum and maximum of each series, in time order.
    const std::size_t bins = maxPoints / 4;
    for (std::size_t b = 0; b < bins; ++b) {
        const std::size_t a = i0 + count * b / bins, z = i0 + count * (b + 1) / bins;
        if (z <= a) continue;
        std::size_t picks[4] = {a, a, a, a};
        for (std::size_t i = a; i < z; ++i) {
            if (!(run.peXel[i] >= run.peXel[picks[0]])) picks[0] = i;
            if (!(run.peXel[i] <= run.peXel[picks[1]])) picks[1] = i;
            if (!(run.peEl[i] >= run.peEl[picks[2]])) picks[2] = i;
            if (!(run.peEl[i] <= run.peEl[picks[3]])) picks[3] = i;
        }
        std::sort(picks, picks + 4);
        for (int k = 0; k < 4; ++k)
            if (k == 0 || picks[k] != picks[k - 1]) push(picks[k]);
    }
    return tr;
}

// ------------------------------------------------------------- camera

namespace {

double frameFraction(std::size_t i, std::size_t n) { return n > 1 ? double(i) / double(n) : 0.0; }

std::optional<Vec3> boresightFor(const model::BuiltSystem& sys, const SimTK::State& s, const CameraSettings& cam) {
    if (cam.preset != CameraPreset::FollowBoresight || cam.position) return std::nullopt;
    std::optional<Vec3> b = boresightDirection(sys, calcBodyPoses(sys, s));
    if (!b)
        throw InputError(sys.spec().file, "bs:optics",
                         "camera follow-boresight needs the model's optics (M1 frame); the model has none");
    return b;
}

Camera finishCamera(Camera cam, double distance, const Vec3& back, double radius) {
    cam.position = cam.target + distance * back;
    cam.up = std::abs(back[2]) > 0.999 ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
    cam.nearPlane = std::max(1e-3 * radius, 0.5 * (distance - 2 * radius));
    cam.farPlane = distance + 80 * radius;
    return cam;
}

}  // namespace

CameraPath planRunCamera(const model::BuiltSystem& sys, const SceneModel& scene, const sim::RecordedFrames& frames,
                         const RunFramePlan& plan, const SequenceOptions& opt) {
    const std::size_t n = plan.frames.size();
    if (n == 0) throw RunError("planRunCamera: no frames");
    const double aspect = double(opt.render.width) / opt.render.height;
    const CameraSettings& cs = opt.camera;
    CameraPath path;

    // Sampled frames for the fit.
    std::size_t K = 1;
    if (n > 1) {
        const double videoS = double(n) / opt.fps;
        K = static_cast<std::size_t>(std::ceil(videoS * kCameraSamplesPerVideoSecond)) + 1;
        K = std::min({std::max<std::size_t>(K, 2), kMaxCameraSamples, n});
    }
    std::vector<std::size_t> keys(K);
    for (std::size_t j = 0; j < K; ++j)
        keys[j] = K > 1 ? static_cast<std::size_t>(std::llround(double(j) * double(n - 1) / double(K - 1))) : 0;

    struct KeyData {
        std::vector<Vec3> points;
        std::optional<Vec3> boresight;
    };
    auto keyData = [&](std::size_t j, Vec3* lo, Vec3* hi) {
        const SimTK::State s = calcRunFrameState(sys, frames, plan.frames[keys[j]]);
        const BodyPoses poses =
            calcDrawPoses(sys, s, DeformationReference::Rigid, nullptr, opt.exaggeration);
        if (lo) scene.calcBounds(poses, *lo, *hi);
        return KeyData{scene.framingPoints(poses), boresightFor(sys, s, cs)};
    };

    // Pass 1: bounds and the target each sampled frame would be framed on.
    std::vector<Vec3> targets(K);
    Vec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (std::size_t j = 0; j < K; ++j) {
        Vec3 l, h;
        const KeyData d = keyData(j, &l, &h);
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], l[a]);
            hi[a] = std::max(hi[a], h[a]);
        }
        if (!cs.position) targets[j] = resolveCamera(cs, d.points, aspect, frameFraction(keys[j], n), d.boresight).target;
    }
    path.lo = lo;
    path.hi = hi;
    const double radius = std::max(0.5 * (hi - lo).norm(), 1e-3);

    if (cs.position) {
        // Explicit placement: one fixed camera (target given, or the centre of all frames' bounds).
        const Camera cam = resolveCamera(cs, lo, hi, aspect, 0.0);
        path.cameras.assign(n, cam);
        return path;
    }

    // Smooth the targets over about a second of video (centred Gaussian: no lag).
    std::vector<Vec3> smooth(K);
    const double keySpacingFrames = K > 1 ? double(n - 1) / double(K - 1) : 1.0;
    const double sigma = std::max(kCameraSmoothingS * opt.fps / keySpacingFrames, 1e-6);  // in samples
    for (std::size_t j = 0; j < K; ++j) {
        Vec3 acc(0);
        double wsum = 0;
        const long reach = static_cast<long>(std::ceil(3 * sigma));
        for (long d = -reach; d <= reach; ++d) {
            const long k = static_cast<long>(j) + d;
            if (k < 0 || k >= static_cast<long>(K)) continue;
            const double w = std::exp(-0.5 * (d / sigma) * (d / sigma));
            acc += w * targets[k];
            wsum += w;
        }
        smooth[j] = cs.target ? *cs.target : acc / wsum;
    }

    // Pass 2: one distance for all frames, the largest any sample needs with its smoothed target.
    double distance = 0;
    for (std::size_t j = 0; j < K; ++j) {
        const KeyData d = keyData(j, nullptr, nullptr);
        CameraSettings fixedTarget = cs;
        fixedTarget.target = smooth[j];
        const Camera c = resolveCamera(fixedTarget, d.points, aspect, frameFraction(keys[j], n), d.boresight);
        distance = std::max(distance, (c.position - c.target).norm());
    }

    // Every frame: the target interpolated between samples, the preset's direction at that frame.
    path.cameras.resize(n);
    std::size_t j = 0;
    for (std::size_t i = 0; i < n; ++i) {
        while (j + 1 < K && keys[j + 1] < i) ++j;
        Vec3 target = smooth[j];
        if (j + 1 < K && keys[j + 1] > keys[j]) {
            const double w = std::min(1.0, std::max(0.0, double(i - keys[j]) / double(keys[j + 1] - keys[j])));
            target = (1 - w) * smooth[j] + w * smooth[j + 1];
        }
        std::optional<Vec3> boresight;
        if (cs.preset == CameraPreset::FollowBoresight)
            boresight = boresightFor(sys, calcRunFrameState(sys, frames, plan.frames[i]), cs);
        const Vec3 back = presetDirection(cs.preset, frameFraction(i, n), boresight);
        Camera cam;
        cam.fovY = cs.fovY;
        cam.target = target;
        path.cameras[i] = finishCamera(cam, distance, back / back.norm(), radius);
    }
    return path;
}

// ------------------------------------------------------------- rendering

namespace {

using FrameSink = std::function<void(const Image&, std::size_t index)>;

RenderStats renderRunImpl(const model::BuiltSystem& sys, const RunRecord& run, const RunRenderOptions& o,
                          bool still, const FrameSink& sink, ProgressBar* progress, RunFramePlan* planUsed) {
    const SequenceOptions& opt = o.sequence;
    if (!(opt.exaggeration >= 0) || !std::isfinite(opt.exaggeration))
        throw InputError("", "--exaggerate", "deformation exaggeration must be a finite number >= 0");
    RunWindow w;
    w.start = o.start;
    w.end = o.end;
    w.speed = o.speed;
    w.fps = opt.fps;
    w.still = still;
    const RunFramePlan plan = planRunFrames(run.frames.time, w);
    if (planUsed) *planUsed = plan;

    Renderer renderer(sys, opt.render);
    RenderStats stats;
    stats.glRenderer = renderer.glDescription();
    stats.width = opt.render.width;
    stats.height = opt.render.height;
    const CameraPath path = planRunCamera(sys, renderer.scene(), run.frames, plan, opt);
    renderer.setSceneBounds(path.lo, path.hi);

    Overlay base;
    const bool defaultTitle = o.showTitle && opt.title.empty();
    if (defaultTitle) base.title = {run.caseName, sys.spec().name};
    else if (o.showTitle) base.title = opt.title;
    if (opt.showExaggeration && opt.exaggeration != 1.0)
        base.notes.push_back("deformation \u00D7" + formatNumber(opt.exaggeration) + ", rigid motion true scale");
    if (o.showSpeed && !still && o.speed != 1.0)
        base.notes.push_back("playback " + formatNumber(o.speed) + "\u00D7 real time");
    base.notes.insert(base.notes.end(), opt.notes.begin(), opt.notes.end());
    if (run.status != "ok") base.notes.push_back("run " + run.status + (run.droppedFrames ? " (partial)" : ""));
    if (opt.showTrace) {
        const double ts = still ? (run.t.empty() ? plan.start : run.t.front()) : plan.start;
        const double te = still ? (run.t.empty() ? plan.end : run.t.back()) : plan.end;
        const PeTrace tr = makeRunTrace(run, ts, te);
        if (tr.time.size() > 1) {
            base.trace = {TraceSeries{"XEL", Vec3(0.12, 0.39, 0.75), tr.time, tr.xelArcsec},
                          TraceSeries{"EL", Vec3(0.84, 0.22, 0.17), tr.time, tr.elArcsec}};
            base.traceStart = ts;
            base.traceEnd = te > ts ? te : ts + 1;
        }
    }

    for (std::size_t i = 0; i < plan.frames.size(); ++i) {
        const RunFramePlan::Frame& f = plan.frames[i];
        const SimTK::State s = calcRunFrameState(sys, run.frames, f);
        const BodyPoses poses = calcDrawPoses(sys, s, DeformationReference::Rigid, nullptr, opt.exaggeration);
        Overlay ov = base;
        if (defaultTitle && o.showAxisAngles) {
            const double az = interpolateSeries(run.t, run.azEnc, f.time), el = interpolateSeries(run.t, run.elEnc, f.time);
            if (std::isfinite(az) && std::isfinite(el))
                ov.title[1] += "   AZ " + formatDeg(az) + "  EL " + formatDeg(el) + " (encoders)";
        }
        if (opt.showTime) ov.time = f.time;
        if (opt.showPe) {
            const double xel = interpolateSeries(run.t, run.peXel, f.time), el = interpolateSeries(run.t, run.peEl, f.time);
            // Values that print as zero are zero (no "-0.000").
            auto shown = [](double rad) {
                const double a = units::radToArcsec(rad);
                return std::abs(a) < 5e-4 ? 0.0 : a;
            };
            if (std::isfinite(xel)) ov.peXelArcsec = shown(xel);
            if (std::isfinite(el)) ov.peElArcsec = shown(el);
        }
        ov.traceNow = f.time;
        sink(renderer.render(poses, path.cameras[i], ov), i);
        if (progress) progress->update(static_cast<int>(i + 1));
    }
    stats.frames = static_cast<int>(plan.frames.size());
    return stats;
}

}  // namespace

std::vector<Image> renderRunImages(const model::BuiltSystem& sys, const RunRecord& run, const RunRenderOptions& o,
                                   RunFramePlan* planUsed) {
    std::vector<Image> out;
    renderRunImpl(
        sys, run, o, o.still, [&](const Image& img, std::size_t) { out.push_back(img); }, nullptr, planUsed);
    return out;
}

RenderStats renderRun(const model::BuiltSystem& sys, const RunRecord& run, const RunRenderOptions& o,
                      const std::string& outputPath) {
    const OutputFormat format = outputFormatFor(outputPath, "--out");
    const bool still = format == OutputFormat::Png;
    // Plan first (cheap) so that window errors come before ffmpeg starts.
    RunWindow w;
    w.start = o.start;
    w.end = o.end;
    w.speed = o.speed;
    w.fps = o.sequence.fps;
    w.still = still;
    const std::size_t n = planRunFrames(run.frames.time, w).frames.size();
    return writeRendered(outputPath, format, o.sequence.render.width, o.sequence.render.height, o.sequence.fps,
                         static_cast<int>(n), o.sequence.progressLabel, [&](const auto& emit, ProgressBar& progress) {
                             return renderRunImpl(
                                 sys, run, o, still, [&](const Image& img, std::size_t) { emit(img); }, &progress,
                                 nullptr);
                         });
}

}  // namespace boresight::viz
