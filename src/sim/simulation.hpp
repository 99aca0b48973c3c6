#pragma once
// One time-domain run of a prepared case on a built telescope system: static
// equilibrium at the commanded pose, then the structure integrated with the
// sampled-data servo in the loop, recording the axis signals and the
// line-of-sight pointing error.
//
// Model vs run data: the TelescopeSystem is shared and immutable; a Run owns
// everything of one run (its RunSetup, recorder, integrator) and keeps the
// evolving servo state in the Simbody State. A run can be saved at any
// multiple of its progress chunk (snapshot()) and resumed from it (the
// resuming constructor) with bit-identical results.
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "src/linear/mechanics.hpp"
#include "src/sim/prepare.hpp"
#include "src/sim/servo.hpp"
#include "src/sim/spectra.hpp"
#include "src/sim/statistics.hpp"

namespace boresight::sim {

/// Recorded signals, one value per recorded sample. Angles rad, rates rad/s,
/// torques N m. Names and units: docs/case-format.md ("Outputs").
struct Recording {
    std::vector<std::string> names, units;
    std::vector<std::vector<double>> channels;
    std::vector<double> frameTime;               // s
    int frameNq = 0;                             // generalized coordinates per frame
    std::vector<double> frameQ;                  // frames x frameNq, row-major
    const std::vector<double>& channel(const std::string& name) const;
    std::size_t samples() const { return channels.empty() ? 0 : channels[0].size(); }
    std::size_t frames() const { return frameTime.size(); }
};

struct PointingStats {
    SeriesStats xel, el;
};

enum class RunStatus {
    Ok,
    Diverged   // NaN, runaway state or integrator failure
};
/// "ok" / "diverged" (summary.json, campaign database).
const char* runStatusName(RunStatus s);

/// What the modal solver's linear model kept and cost (docs/modal.md).
struct ModalRunInfo {
    double cutoffHz = 0;
    int modes = 0, rigidBodyModes = 0, truncatedModes = 0;
    double highestKeptHz = 0, lowestTruncatedHz = 0;   // 0: none
    int loadStations = 0;                  // wind-load and torque-step stations (6 inputs each)
    double maxEigenvalueShift = 0;         // from the dropped modal damping coupling
    double linearizeS = 0;                 // wall time of equilibrium + linearisation + reduction + discretisation
};

struct RunResult {
    RunStatus status = RunStatus::Ok;
    Solver solver = Solver::Nonlinear;
    ModalRunInfo modal;                          // solver == Modal only
    std::string error;                           // for diverged: what, when, where
    Recording recording;
    PointingStats total, control, residual;      // rad
    PointingStats totalCorrected, residualCorrected;  // rad, after the pointing model (docs/pointing.md)
    PointingModel pointingModel;                 // the one the corrected figures subtract
    double statsStart = 0, statsEnd = 0;         // s
    double simulatedS = 0, wallS = 0;
    long samples = 0;
    std::array<double, 2> holdingTorque{{0, 0}};
    double initialPeXel = 0, initialPeEl = 0;    // gravity sag of the line of sight at the start, rad
    std::string integratorDescription;
    long integratorSteps = 0, integratorRejected = 0;
    std::vector<std::string> warnings;           // things the user should know about the run
    std::string windDescription;                 // "" without wind
    double windRmsSpeedMs = 0;
    RunSpectra spectra;                          // of the statistics window (empty if too short)
    /// Locked-rotor modes of the structure at the run's start equilibrium, ascending
    /// (empty if the modal analysis failed: a warning says why).
    std::vector<RunMode> modes;
    bool ok() const { return status == RunStatus::Ok; }
};

/// Progress callback: simulated time so far, total, wall seconds so far.
using ProgressCallback = std::function<void(double simT, double simTotal, double wallS)>;

/// What a run needs to be continued later: the State (which carries the servo
/// state), what was recorded so far, and the integrator's step-size history.
struct RunSnapshot {
    SimTK::State state;
    RunResult partial;                           // recording, counters and fields so far
    std::vector<double> statT;                   // statistics samples so far
    std::array<std::vector<double>, 6> statX;
    std::array<std::vector<double>, 2> statModel;  // the pointing model at the statistics samples
    double nextStepSize = 0;                     // the integrator's predicted next step
    std::array<double, 2> inertia{{0, 0}};       // feedforward axis inertias of the run, kg m^2
    double wallS = 0;
};

/// The run's immutable servo data of a prepared case: sample period, delays
/// and lags, controllers (with placeholder feedforward inertias: the axis
/// inertias need the equilibrium), commands, torque steps, wind. No observer.
RunSetup makeRunSetup(const PreparedCase& p);

/// The static equilibrium a run starts from: the start pose of the run's
/// commands, with the run's forces at t = 0 acting (a torque step at t = 0,
/// the wind at t = 0) as they act on the run. The state carries `setup`.
linear::Equilibrium findRunEquilibrium(const TelescopeSystem& tel, const RunSetup& setup);

/// The structure alone at a run's equilibrium: the same configuration with
/// no run bound (no drive torque, wind or torque step acting), realized to
/// Velocity at t = 0; what the linearisation of a run is taken about.
linear::Equilibrium structureAlone(const TelescopeSystem& tel, const linear::Equilibrium& runEquilibrium);

/// The locked-rotor modes (as `boresight modes` lists them) of the structure
/// alone at `eq` from its linearised mechanics `mech` (no second
/// linearisation). RunError if the eigenproblem fails.
std::vector<RunMode> calcRunModes(const TelescopeSystem& tel, const linear::Equilibrium& eq,
                                  const linear::MechanicalModel& mech);

class Run {
public:
    /// Start a run: equilibrium at the start pose, servo preloaded.
    /// `p` and its telescope must outlive the run.
    explicit Run(const PreparedCase& p);
    /// Continue a saved run of the same prepared case.
    Run(const PreparedCase& p, const RunSnapshot& saved);
    ~Run();
    Run(const Run&) = delete;
    Run& operator=(const Run&) = delete;

    /// Integrate to time t (<= the case duration), in progress chunks; stops
    /// early if the run diverges. Never throws for a numerical failure.
    void advanceTo(double t, const ProgressCallback& progress = {});
    double time() const;
    bool diverged() const;
    RunSnapshot snapshot() const;
    /// Take the last sample (at t = duration), compute the statistics and
    /// hand over the result. Call once.
    RunResult finish();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// prepareCase on a model and controller in memory, then simulate (tests and
/// studies built in code). InputError for an invalid case.
RunResult simulate(const CaseSpec& c, const model::ModelSpec& spec, const control::ControlConfig& control,
                   const ProgressCallback& progress = {});

/// Run a prepared case from start to end. Never throws for a numerical
/// failure: divergence and integrator failures come back in
/// RunResult::status/error with the partial recording.
RunResult simulate(const PreparedCase& p, const ProgressCallback& progress = {});

}  // namespace boresight::sim
