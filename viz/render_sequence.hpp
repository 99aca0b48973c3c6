#pragma once
// High-level rendering: a sequence of model states (a run, a mode animation)
// or a single still to PNG / MP4 / GIF, with exaggerated deformation, camera
// presets, overlays and progress. The render commands are thin wrappers.
#include <Eigen/Dense>
#include <SimTKcommon.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "src/linear/modes.hpp"
#include "src/model/builder.hpp"
#include "viz/render_camera.hpp"
#include "viz/render_scene.hpp"
#include "viz/renderer.hpp"
#include "viz/render_video.hpp"

namespace boresight::viz {

/// One frame to draw. Give either a state (realized or not) or q, the
/// generalized coordinates of the system (length nq), e.g. as stored by a run.
struct FrameInput {
    double time = 0;                       // s (shown with showTime)
    SimTK::State state;                    // used when it belongs to a system (getNumSubsystems() > 0)
    Eigen::VectorXd q;                     // else: generalized coordinates (u = 0)
    std::optional<double> peXelArcsec;     // pointing error for the overlay and the trace
    std::optional<double> peElArcsec;
};

/// Pointing-error series for the live trace overlay (arcsec; NaN = no value).
struct PeTrace {
    std::vector<double> time, xelArcsec, elArcsec;
};

/// Frames produced on demand (long runs: no need to hold every state).
/// frame(i) is called once per frame, in order 0..count-1.
struct FrameSource {
    int count = 0;
    std::function<FrameInput(int index)> frame;
};

struct SequenceOptions {
    RenderSettings render;
    CameraSettings camera;
    double exaggeration = 1.0;             // k (1 = true scale)
    DeformationReference reference = DeformationReference::Rigid;
    std::optional<SimTK::State> referenceState;  // required for DeformationReference::Fixed
    double fps = 30;                       // frames per second of the video
    std::vector<std::string> title;        // overlay lines, top-left
    std::vector<std::string> notes;        // extra lines, bottom-right
    bool showTime = false;
    bool showPe = true;                    // if the frames carry pointing error
    bool showTrace = true;                 // live XEL/EL trace (drawn up to each frame's time)
    PeTrace trace;                         // its data; empty: taken from the frames' PE (vector overloads)
    bool showExaggeration = true;          // note "deformation ×k" when k != 1
    std::string progressLabel = "render";
};

struct RenderStats {
    int frames = 0;
    int width = 0, height = 0;
    double seconds = 0;                    // wall time of rendering and encoding
    double framesPerSecond = 0;
    std::string glRenderer;
    std::string output;
};

/// The output stage shared by every renderer: frames that `draw` hands to
/// `emit` go to `outputPath` in `format` (MP4/GIF through ffmpeg at `fps`, or a PNG) with a
/// progress bar over `count` frames; the timing and output of the returned
/// stats are filled in.
RenderStats writeRendered(const std::string& outputPath, OutputFormat format, int width, int height, double fps, int count,
                          const std::string& progressLabel,
                          const std::function<RenderStats(const std::function<void(const Image&)>& emit,
                                                          ProgressBar& progress)>& draw);

/// Render frames to `outputPath` (.png: exactly one frame; .mp4, .gif: a
/// video at options.fps). The camera is framed on the first frame's drawn
/// bounds and kept (orbit and follow-boresight turn about it). Throws
/// InputError for bad options (extension, odd MP4 size, empty sequence,
/// q of the wrong length) and RunError if rendering or encoding fails.
RenderStats renderSequence(const model::BuiltSystem& sys, const std::vector<FrameInput>& frames,
                           const SequenceOptions& options, const std::string& outputPath);

/// The same with frames produced on demand. The trace comes only from
/// options.trace.
RenderStats renderSequence(const model::BuiltSystem& sys, const FrameSource& source, const SequenceOptions& options,
                           const std::string& outputPath);

/// The same, returning images instead of writing a file (tests, custom
/// encoders). Each call creates a rendering context.
std::vector<Image> renderFrames(const model::BuiltSystem& sys, const std::vector<FrameInput>& frames,
                                const SequenceOptions& options, Camera* cameraUsed = nullptr);

/// Boresight direction in G for a state: +z of the M1 vertex frame, or
/// nullopt if the model has no optics. `poses` from calcBodyPoses.
std::optional<SimTK::Vec3> boresightDirection(const model::BuiltSystem& sys, const BodyPoses& poses);

/// Largest extent (m) of the drawn model's bounding box at a state.
double calcModelSize(const SceneModel& scene, const BodyPoses& poses);

/// A mode-shape animation: states eq + a sin(phase) shape, exaggerated
/// relative to the equilibrium.
struct ModeAnimation {
    std::vector<FrameInput> frames;
    SimTK::State equilibrium;
    double amplitude = 0;        // m: true peak displacement of the point that moves most
    double exaggeration = 1;     // k
    double modelSize = 0;        // m
    double shapeScale = 0;       // scale applied to the mass-normalised shape for `amplitude`
};

struct ModeAnimationOptions {
    double amplitude = 1e-3;             // m, true peak displacement of the largest-moving point
    std::optional<double> exaggeration;  // default: the drawn peak displacement is 5 % of the model size
    int cycles = 2;
    double secondsPerCycle = 2.0;        // of video
    double fps = 30;
    bool still = false;                  // one frame at the peak (phase 90 deg)
};

/// The fraction of the model size that the automatic exaggeration aims at.
inline constexpr double kAutoExaggerationFraction = 0.05;

/// Frames of mode `index` (0-based into modes.modes). Throws InputError if
/// the index is out of range or options are out of range.
ModeAnimation makeModeAnimation(const model::BuiltSystem& sys, const SceneModel& scene,
                                const linear::ModalResult& modes, int index, const ModeAnimationOptions& options);

}  // namespace boresight::viz
