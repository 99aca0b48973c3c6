#pragma once
// One time-domain run: static equilibrium at the commanded pose, then the
// structure integrated with the sampled-data servo in the loop, recording the
// axis signals and the line-of-sight pointing error.
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "controllers/control_config.hpp"
#include "src/model/builder.hpp"
#include "src/sim/case_spec.hpp"
#include "src/sim/servo.hpp"
#include "src/sim/statistics.hpp"

namespace boresight::sim {

/// Recorded signals, one value per recorded sample. Angles rad, rates rad/s,
/// torques N m. Names and units: docs/case-format.md ("Outputs").
struct Recording {
    std::vector<std::string> names, units;
    std::vector<std::vector<double>> channels;
    std::vector<double> frameTime;               // s
    std::vector<std::vector<double>> frameQ;     // generalized coordinates per frame
    const std::vector<double>& channel(const std::string& name) const;
    std::size_t samples() const { return channels.empty() ? 0 : channels[0].size(); }
};

struct PointingStats {
    SeriesStats xel, el;
};

struct RunResult {
    std::string status = "ok";                   // ok | diverged (NaN, runaway state or integrator failure)
    std::string error;                           // for diverged: what, when, where
    Recording recording;
    PointingStats total, control, residual;      // rad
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
};

/// What the excitation modules add to a run.
struct SimulationInputs {
    /// Commanded trajectory; default: the case pose held, plus the case's
    /// command excitations.
    CommandSource trajectory;
    /// Pose at t = 0 (equilibrium); default: the case pose.
    std::optional<std::array<double, 2>> startPose;
    /// Extra force elements (wind loads).
    std::vector<std::function<void(model::BuiltSystem&)>> forces;
};

/// Progress callback: simulated time so far, total, wall seconds so far.
using ProgressCallback = std::function<void(double simT, double simTotal, double wallS)>;

/// Run a case. Never throws for a numerical failure: divergence and integrator
/// failures come back in RunResult::status/error with the partial recording.
/// Throws InputError for invalid inputs.
RunResult simulate(const CaseSpec& c, const model::ModelSpec& spec, const control::ControlConfig& control,
                   const SimulationInputs& inputs = {}, const ProgressCallback& progress = {});

/// The default trajectory of a case: pose held plus command excitations.
CommandSource caseCommands(const CaseSpec& c);

}  // namespace boresight::sim
