// boresight render-model / render-mode / render: off-screen renderings of a
// model at its equilibrium pose, animations of its mode shapes, and
// animations of recorded runs (docs/rendering.md).
#include <cstdio>
#include <iostream>
#include <memory>

#include "src/cli/common_options.hpp"
#include "src/cli/registry.hpp"
#include "src/cli/output_checks.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/linear/mechanics.hpp"
#include "src/linear/modes.hpp"
#include "viz/render_cli.hpp"
#include "viz/render_run.hpp"
#include "viz/render_sequence.hpp"
#include "viz/render_video.hpp"

namespace boresight::cli {
namespace {

std::string poseText(double azDeg, double elDeg) {
    char b[128];
    std::snprintf(b, sizeof b, "AZ %.4g\u00B0  EL %.4g\u00B0", azDeg, elDeg);
    return b;
}

// ------------------------------------------------------------- render-model

struct ModelArgs {
    ModelOptions model;
    viz::RenderCliOptions render;
    std::string out;
    double azimuthDeg = 0;
    double elevationDeg = 45;
    double exaggerate = 1;
    std::string title;
    bool noOverlay = false;
};

void runModel(const ModelArgs& a) {
    viz::outputFormatFor(a.out, "--out");
    checkOutputLocation(a.out, "--out", OutputKind::File);  // before any rendering
    if (viz::outputFormatFor(a.out, "--out") != viz::OutputFormat::Png)
        throw InputError("", "--out", "render-model writes a still image: use a .png file name, not '" + a.out + "'");
    viz::SequenceOptions opt = a.render.toSequenceOptions();
    model::ModelSpec spec = a.model.load();
    auto sys = model::buildSystem(spec);
    linear::AxisPose pose{units::degToRad(a.azimuthDeg), units::degToRad(a.elevationDeg)};
    linear::Equilibrium eq = linear::findEquilibrium(*sys, pose);
    opt.exaggeration = a.exaggerate;
    opt.reference = viz::DeformationReference::Rigid;
    opt.progressLabel = "render-model";
    if (!a.noOverlay) {
        opt.title = {a.title.empty() ? spec.name : a.title, poseText(a.azimuthDeg, a.elevationDeg) +
                                                                "  static equilibrium under gravity"};
        if (a.exaggerate != 1) opt.notes = {"elastic deformation from the rigid pose"};
    } else {
        opt.showExaggeration = false;
    }
    viz::FrameInput f;
    f.state = eq.state;
    viz::renderSequence(*sys, {f}, opt, a.out);
}

CommandRegistrar regModel(70, [](CLI::App& app) {
    auto args = std::make_shared<ModelArgs>();
    CLI::App* cmd = app.add_subcommand(
        "render-model",
        "Render a still PNG of the model at its static equilibrium under gravity at a pose: every link's visuals, "
        "flexible beams along their node chains, ground, sky and shadows. Off-screen (EGL surfaceless, no X "
        "display needed). See docs/rendering.md.");
    args->model.addTo(*cmd);
    cmd->add_option("--out", args->out, "Output PNG file (written atomically)")->required();
    cmd->add_option("--azimuth", args->azimuthDeg, "Azimuth of the pose, deg (default 0)");
    cmd->add_option("--elevation", args->elevationDeg, "Elevation of the pose, deg (default 45)");
    cmd->add_option("--exaggerate", args->exaggerate,
                    "Draw the elastic deformation (gravity sag) relative to the rigid pose scaled by this factor: "
                    "displacements x K, rotation angles x K (default 1 = true scale)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--title", args->title, "Title drawn top-left (default: the model's name)");
    cmd->add_flag("--no-overlay", args->noOverlay, "Draw no text on the image");
    args->render.addTo(*cmd, false);
    cmd->callback([args]() { runModel(*args); });
});

// -------------------------------------------------------------- render-mode

struct ModeArgs {
    ModelOptions model;
    viz::RenderCliOptions render;
    std::string out;
    int mode = 0;
    double azimuthDeg = 0;
    double elevationDeg = 90;
    std::optional<double> exaggerate;
    double amplitudeMm = 1.0;
    int cycles = 2;
    double cycleSeconds = 2.0;
    bool noOverlay = false;
};

void runMode(const ModeArgs& a) {
    const viz::OutputFormat format = viz::outputFormatFor(a.out, "--out");
    checkOutputLocation(a.out, "--out", OutputKind::File);  // before any rendering
    viz::SequenceOptions opt = a.render.toSequenceOptions();
    if (a.mode < 1) throw InputError("", "--mode", "modes are numbered from 1 (as `boresight modes` lists them)");
    model::ModelSpec spec = a.model.load();
    auto sys = model::buildSystem(spec);
    linear::ModalOptions mo;
    mo.pose.azimuth = units::degToRad(a.azimuthDeg);
    mo.pose.elevation = units::degToRad(a.elevationDeg);
    mo.drives = linear::DriveCondition::Locked;
    linear::ModalResult modes = linear::computeModes(*sys, mo);

    viz::SceneModel scene(*sys, opt.render.scene);
    viz::ModeAnimationOptions ao;
    ao.amplitude = a.amplitudeMm * 1e-3;
    ao.exaggeration = a.exaggerate;
    ao.cycles = a.cycles;
    ao.secondsPerCycle = a.cycleSeconds;
    ao.fps = opt.fps;
    ao.still = format == viz::OutputFormat::Png;
    viz::ModeAnimation anim = viz::makeModeAnimation(*sys, scene, modes, a.mode - 1, ao);

    const linear::Mode& m = modes.modes[a.mode - 1];
    opt.exaggeration = anim.exaggeration;
    opt.reference = viz::DeformationReference::Fixed;
    opt.referenceState = anim.equilibrium;
    opt.progressLabel = "render-mode";
    if (!a.noOverlay) {
        char head[256], sub[256], amp[128];
        std::snprintf(head, sizeof head, "Mode %d   %.3f Hz", a.mode, m.frequencyHz);
        std::snprintf(sub, sizeof sub, "%s   %s, locked drives", m.label.c_str(),
                      poseText(a.azimuthDeg, a.elevationDeg).c_str());
        std::snprintf(amp, sizeof amp, "true peak displacement %.3g mm", a.amplitudeMm);
        opt.title = {spec.name + "   " + head, sub};
        opt.notes = {amp};
    } else {
        opt.showExaggeration = false;
    }
    viz::renderSequence(*sys, anim.frames, opt, a.out);
}

CommandRegistrar regMode(71, [](CLI::App& app) {
    auto args = std::make_shared<ModeArgs>();
    CLI::App* cmd = app.add_subcommand(
        "render-mode",
        "Animate a mode shape (locked-rotor modes about the static equilibrium, numbered as `boresight modes` "
        "lists them) as MP4 or GIF, or draw its peak as a PNG. The mode oscillates with a true peak displacement "
        "of --amplitude at the point that moves most, drawn exaggerated by --exaggerate relative to the "
        "equilibrium. Off-screen (EGL surfaceless, no X display needed). See docs/rendering.md.");
    args->model.addTo(*cmd);
    cmd->add_option("--mode", args->mode, "Mode number, 1-based, in ascending frequency")->required();
    cmd->add_option("--out", args->out,
                    "Output file: .mp4 (H.264, yuv420p), .gif (animations) or .png (still at the peak); written "
                    "atomically")
        ->required();
    cmd->add_option("--azimuth", args->azimuthDeg, "Azimuth of the pose, deg (default 0)");
    cmd->add_option("--elevation", args->elevationDeg, "Elevation of the pose, deg (default 90 = zenith)");
    cmd->add_option("--exaggerate", args->exaggerate,
                    "Deformation exaggeration K: displacements and rotation angles away from the equilibrium "
                    "drawn x K (default: automatic, so that the drawn peak displacement is 5 % of the model's "
                    "largest dimension)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--amplitude", args->amplitudeMm,
                    "True peak displacement of the mode at the point that moves most, mm (default 1)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--cycles", args->cycles, "Number of oscillation cycles in the animation (default 2)")
        ->check(CLI::Range(1, 1000));
    cmd->add_option("--cycle-seconds", args->cycleSeconds,
                    "Duration of one cycle in the video, s (default 2; frames = cycles x cycle-seconds x fps)")
        ->check(CLI::PositiveNumber);
    cmd->add_flag("--no-overlay", args->noOverlay, "Draw no text on the frames");
    args->render.addTo(*cmd, true);
    cmd->callback([args]() { runMode(*args); });
});


// ------------------------------------------------------------------- render

struct RunRenderArgs {
    std::string runDir;
    viz::RenderCliOptions render;
    std::string out;
    double exaggerate = 1;
    std::optional<double> start, end;
    double speed = 1;
    std::string title;
    std::string modelFile;
    bool allowModelChange = false;
    bool noOverlay = false;
    bool noTrace = false;
};

void runRender(const RunRenderArgs& a) {
    viz::outputFormatFor(a.out, "--out");
    checkOutputLocation(a.out, "--out", OutputKind::File);  // before any rendering
    viz::RunRenderOptions o;
    o.sequence = a.render.toSequenceOptions();
    o.sequence.exaggeration = a.exaggerate;
    o.sequence.progressLabel = "render";
    o.sequence.showTime = !a.noOverlay;
    o.sequence.showPe = !a.noOverlay;
    o.sequence.showTrace = !a.noOverlay && !a.noTrace;
    o.start = a.start;
    o.end = a.end;
    o.speed = a.speed;
    const viz::RunRecord run = viz::loadRunRecord(a.runDir);
    if (run.status != "ok")
        std::cerr << "boresight: warning: " << a.runDir << ": the run " << run.status
                  << (run.error.empty() ? "" : " (" + run.error + ")") << "; rendering the "
                  << run.frames.count() << " frames it recorded"
                  << (run.droppedFrames ? " with finite coordinates" : "") << "\n";
    const viz::RunModel model = viz::loadRunModel(run, a.allowModelChange, a.modelFile);
    if (model.changed) {
        std::cerr << "boresight: warning: " << model.modelFile
                  << " changed since the run (SHA-256 differs from case.resolved.yaml); rendering anyway "
                     "(--allow-model-change), the frames say so\n";
        o.sequence.notes.push_back("model file changed since the run");
    }
    if (a.noOverlay) {
        o.showTitle = false;
        o.showSpeed = false;
        o.sequence.showExaggeration = false;
        o.sequence.notes.clear();
    } else if (!a.title.empty()) {
        o.sequence.title = {a.title};
    }
    viz::renderRun(*model.system, run, o, a.out);
}

CommandRegistrar regRun(72, [](CLI::App& app) {
    auto args = std::make_shared<RunRenderArgs>();
    CLI::App* cmd = app.add_subcommand(
        "render",
        "Animate a recorded run (a directory written by `boresight run`) as MP4 or GIF, or draw one frame of it as "
        "a PNG: the model at the recorded body coordinates, elastic deformation exaggerated by --exaggerate "
        "relative to each frame's rigid pose (axis rotations and other rigid motion at true scale), with the "
        "time, the pointing error (XEL, EL) and a live trace of it. The camera follows the telescope. Off-screen "
        "(EGL surfaceless, no X display needed). See docs/rendering.md.");
    cmd->add_option("RUN_DIR", args->runDir, "Run directory (summary.json, case.resolved.yaml, timeseries.h5)")
        ->required();
    cmd->add_option("--out", args->out,
                    "Output file: .mp4 (H.264, yuv420p), .gif (animations) or .png (one frame, at --start or the "
                    "last recorded frame); written atomically")
        ->required();
    cmd->add_option("--exaggerate", args->exaggerate,
                    "Draw the elastic deformation (relative to each frame's rigid counterpart: every elastic "
                    "coordinate zero, axes at their angles) scaled by K: displacements x K, rotation angles x K. "
                    "Rigid motion stays true to scale; gravity sag is exaggerated too (default 1 = true scale)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--start", args->start,
                    "Start of the window, s of simulated time (default: the first recorded frame); for .png the "
                    "time of the frame");
    cmd->add_option("--end", args->end, "End of the window, s of simulated time (default: the last recorded frame)");
    cmd->add_option("--speed", args->speed,
                    "Playback speed: simulated seconds per second of video (default 1 = real time; 0.25 = slow "
                    "motion). Frames are taken from the recorded ones (decimated to the nearest when the video "
                    "samples them more sparsely, linearly interpolated when more densely than output.frames_hz)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--title", args->title, "Title drawn top-left (default: the case name, then the model name "
                                            "and the encoder angles)");
    cmd->add_option("--model", args->modelFile,
                    "Model file to use instead of the one recorded in case.resolved.yaml (a run copied from another "
                    "machine); it must still match the recorded SHA-256 unless --allow-model-change");
    cmd->add_flag("--allow-model-change", args->allowModelChange,
                  "Render even if the model file changed since the run (its SHA-256 differs from the one recorded "
                  "in case.resolved.yaml); a warning is printed and the frames are marked. Without it such a run is "
                  "refused (exit code 2). A changed number of coordinates is always refused");
    cmd->add_flag("--no-trace", args->noTrace, "Do not draw the live pointing-error trace");
    cmd->add_flag("--no-overlay", args->noOverlay, "Draw no text or trace on the frames");
    args->render.addTo(*cmd, true);
    cmd->callback([args]() { runRender(*args); });
});

}  // namespace
}  // namespace boresight::cli
