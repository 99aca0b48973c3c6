#pragma once
// Rendering a recorded run (`boresight render RUN_DIR`): the run directory is
// read (summary.json, case.resolved.yaml, timeseries.h5 with /frames), the
// model rebuilt with the case's overrides and checked against the recorded
// SHA-256, output frames planned from the recorded ones (window, playback
// speed, frame rate; decimation or linear interpolation), and the frames drawn
// with the deformation exaggerated relative to each frame's rigid counterpart,
// a camera that follows the telescope, and time / pointing-error overlays.
// docs/rendering.md, "Rendering a run".
#include <SimTKcommon.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "src/model/builder.hpp"
#include "src/sim/run_directory.hpp"
#include "viz/render_image.hpp"
#include "viz/render_sequence.hpp"

namespace boresight::viz {

/// What a rendering needs of a run directory (sim::readRunDirectory). Angles
/// in rad, times in s.
struct RunRecord {
    std::string dir, resolvedPath;        // the run directory and its case.resolved.yaml
    std::string caseName, status, error;  // summary.json ("ok" | "diverged" | "failed")
    std::string modelFile, modelSha256;   // case.resolved.yaml provenance.model_file / model_sha256
    std::vector<std::string> overrides;   // the case's `overrides:` (model --set strings)
    sim::RecordedFrames frames;           // /frames, only the leading frames with finite coordinates
    std::size_t droppedFrames = 0;        // frames left out for non-finite coordinates (diverged run)
    std::vector<double> t, peXel, peEl;   // /timeseries t, pe_xel, pe_el (s, rad)
    std::vector<double> azEnc, elEnc;     // /timeseries az_enc, el_enc (rad)
};

/// The rendering's view of a run directory read by sim::readRunDirectory:
/// its frames (/frames) and the channels t, pe_xel, pe_el, az_enc, el_enc.
/// Throws InputError naming the file and dataset if the run has no frames,
/// its first frame is not finite, a channel is missing or the channels differ
/// in length.
RunRecord makeRunRecord(const sim::RunDirectory& run);

/// makeRunRecord(sim::readRunDirectory(dir)): InputError also for a
/// directory that is missing, incomplete or not a run directory.
RunRecord loadRunRecord(const std::string& dir);

/// The run's model, rebuilt for rendering.
struct RunModel {
    std::unique_ptr<model::BuiltSystem> system;
    std::string modelFile;       // the file used
    std::string sha256;          // its SHA-256 now
    bool changed = false;        // differs from the SHA-256 recorded with the run
};

/// Rebuild the model of a run with the case's overrides (model::parseOverride,
/// ParseOptions::overrides, as sim::runCase does). `modelFile` replaces the
/// recorded provenance.model_file if not empty (a run copied from another
/// machine). Throws InputError if the model file is missing, if its SHA-256
/// differs from the recorded one and !allowChanged (the message names
/// --allow-model-change), or if its number of generalized coordinates differs
/// from the recorded frames' (then the frames cannot be drawn on it at all).
RunModel loadRunModel(const RunRecord& run, bool allowChanged, const std::string& modelFile = "");

/// Output frames of a run rendering and how each comes from the recorded
/// frames: q = (1 - weight) q[lower] + weight q[lower + 1].
struct RunFramePlan {
    struct Frame {
        double time = 0;         // s, simulated time shown on the frame
        std::size_t lower = 0;   // recorded frame index
        double weight = 0;       // in [0, 1); 0 = exactly the recorded frame `lower`
    };
    std::vector<Frame> frames;
    bool interpolated = false;   // output frames denser than the recorded ones: linear interpolation
    double start = 0, end = 0;   // s, the window used
};

/// The window, playback speed and frame rate of a run rendering.
struct RunWindow {
    std::optional<double> start, end;  // s of simulated time; default: the recorded frames' span
    double speed = 1;                  // playback: simulated seconds per second of video
    double fps = 30;                   // video frame rate
    bool still = false;                // one frame: at `start`, else at the last recorded frame
};

/// Plan the output frames for recorded frame times `frameTimes` (strictly
/// increasing). Video: n = floor((end - start) fps / speed) + 1 frames at
/// nominal times start + i speed / fps. If that spacing is at least the
/// recorded spacing (decimation or exact), each output frame takes the
/// nearest recorded frame and shows its time; otherwise q is interpolated
/// linearly between the two recorded frames around the nominal time. A still
/// is drawn at exactly `start` (interpolated if between frames) or at the last
/// frame. Throws InputError (--start, --end, --speed, --fps) for a window
/// outside the recorded span, start >= end, speed or fps <= 0, or --end with a
/// still.
RunFramePlan planRunFrames(const std::vector<double>& frameTimes, const RunWindow& window);

/// The state of a planned frame: q interpolated as planned (quaternions of
/// ball/free mobilizers renormalised), u = 0, realized to Position.
SimTK::State calcRunFrameState(const model::BuiltSystem& sys, const sim::RecordedFrames& frames,
                               const RunFramePlan::Frame& frame);

/// Linear interpolation of a sampled series v(t) (t increasing) at `time`;
/// NaN outside [t.front(), t.back()] or if a neighbour is not finite.
double interpolateSeries(const std::vector<double>& t, const std::vector<double>& v, double time);

/// The pointing error of the run in [start, end] for the live trace, arcsec,
/// reduced to at most about `maxPoints` points by keeping each bin's minimum
/// and maximum (in the order they occur), so peaks survive.
PeTrace makeRunTrace(const RunRecord& run, double start, double end, std::size_t maxPoints = 1200);

struct RunRenderOptions {
    /// Image, camera, fps, exaggeration (relative to each frame's rigid
    /// counterpart; `reference` is ignored), title (default: case name, then
    /// the model name and the encoder AZ/EL of each frame), notes, showTime,
    /// showPe, showTrace, showExaggeration, progressLabel.
    SequenceOptions sequence;
    std::optional<double> start, end;    // s, simulated time
    double speed = 1;                    // simulated seconds per second of video
    bool still = false;                  // renderRunImages only (renderRun: from the extension)
    bool showTitle = true;               // false: no title at all
    bool showAxisAngles = true;          // encoder AZ/EL on the default title's second line
    bool showSpeed = true;               // note "playback ×X real time" when X != 1
};

/// Camera placement over a whole rendering (exposed for tests): the preset's
/// direction per frame (turning for orbit/follow-boresight), one distance for
/// all frames (the largest that any sampled frame needs, so the scale does not
/// pump), and a target that follows the centre of the drawn model, smoothed
/// over about a second of video. Explicit --camera-position/--camera-target
/// are kept fixed.
struct CameraPath {
    std::vector<Camera> cameras;         // one per planned frame
    SimTK::Vec3 lo{0}, hi{0};            // union of the sampled frames' drawn bounds, m in G
};

/// The camera of every planned frame; samples about two frames per second of
/// video (at most 240) to fit the view.
CameraPath planRunCamera(const model::BuiltSystem& sys, const SceneModel& scene, const sim::RecordedFrames& frames,
                         const RunFramePlan& plan, const SequenceOptions& options);

/// Render a run to `outputPath` (.png: one frame; .mp4/.gif: video at
/// options.sequence.fps). Throws InputError for bad options or windows and
/// RunError if rendering or encoding fails.
RenderStats renderRun(const model::BuiltSystem& sys, const RunRecord& run, const RunRenderOptions& options,
                      const std::string& outputPath);

/// The same, returning the images (tests). `planUsed` receives the plan.
std::vector<Image> renderRunImages(const model::BuiltSystem& sys, const RunRecord& run,
                                   const RunRenderOptions& options, RunFramePlan* planUsed = nullptr);

}  // namespace boresight::viz
