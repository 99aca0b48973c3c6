#pragma once
// The guided tour (`boresight tour`): a few-minute run of the whole analysis
// on a model (by default the bundled 50 m reference model). Each step writes
// its outputs into the tour folder and a section of OUT/README.md that says
// what was computed and how to read it: the model, its modes, the servo loops
// (margins table and Bode plots), tracking in wind, the fast scan with and
// without feedforward (and as built, when the model has an as-built
// controller file), a wind sweep as a campaign, and an animation.
// Outputs: OUT/README.md explains each (README.md, "A 5-minute tour").
#include <iosfwd>
#include <string>

#include "src/model/spec.hpp"

namespace boresight::campaign {

/// What the tour shows while a case simulates (the CLI draws a progress bar).
class TourMonitor {
public:
    virtual ~TourMonitor() = default;
    virtual void caseStarted(const std::string& name) = 0;
    /// simT of totalS simulated after wallS seconds of wall time.
    virtual void caseProgress(double simT, double totalS, double wallS) = 0;
    virtual void caseFinished() = 0;
};

struct TourOptions {
    model::ModelSpec spec;           ///< the model as loaded (with its overrides): model, modes and control steps
    std::string modelPath;           ///< the model file as given: the tour's cases name it (absolute)
    std::string controlPath;         ///< "" = control.yaml next to the model
    /// Controller of a third scan run, the mount as built (feedforward on): ""
    /// = control-asbuilt.yaml beside the controller file when it exists (none
    /// otherwise), "none" = no such run.
    std::string asBuiltControlPath;
    std::string outDir = "tour";
    double windSpeedMs = 9.0;        ///< RMS wind speed of the tracking case
    double windDurationS = 120.0;    ///< simulated length of the wind case
    double sweepDurationS = 30.0;    ///< simulated length of each case of the wind sweep
    bool render = true;              ///< false: skip the animation (machines without EGL/OpenGL)
    std::ostream* log = nullptr;     ///< one line per step and result; nullptr = std::cout
    TourMonitor* monitor = nullptr;  ///< live progress of the simulated cases; nullptr = none
};

struct TourResult {
    int exitCode = 0;                ///< 0 done, 130 interrupted (Ctrl-C in the campaign step)
    std::string interruptedStep;     ///< the step that was interrupted ("" if none)
    std::string readmePath;          ///< OUT/README.md (written in both cases)
    double wallS = 0;
};

/// Run every step. Throws InputError for bad inputs (model, controller),
/// RunError when a case fails; an interrupted campaign step ends the tour
/// with exitCode 130 after writing what is done (rerunning finishes it).
TourResult runTour(const TourOptions& o);

/// The case files of the tour (written to OUT/cases/), emitted with yaml-cpp:
/// tracking at EL 20 deg in synthetic Kaimal wind, and the Lissajous-daisy
/// scan at EL 20 deg with feedforward off or on. Model and controller paths
/// are absolute.
std::string tourWindCaseYaml(const TourOptions& o);
std::string tourScanCaseYaml(const TourOptions& o, bool feedforward);
/// The same scan with feedforward on, named scan-el20-asbuilt, run with the
/// controller file `asBuiltControl` (absolute in the text).
std::string tourAsBuiltScanCaseYaml(const TourOptions& o, const std::string& asBuiltControl);

/// The controller file the tour uses: o.controlPath, or control.yaml next to the model.
std::string tourControlPath(const TourOptions& o);
/// The as-built controller file of the third scan run, "" for none (see
/// TourOptions::asBuiltControlPath). A named file that does not exist is an
/// InputError naming --asbuilt-control.
std::string tourAsBuiltControlPath(const TourOptions& o);

}  // namespace boresight::campaign
