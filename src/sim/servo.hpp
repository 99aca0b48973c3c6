#pragma once
// The sampled-data servo in the time domain: the drive torque stage as a force
// element and the controllers as a scheduled event handler. Exactly the
// system that linear::buildServoModel() linearises:
//   - controllers sampled at t_k = k T (zero-order hold);
//   - the torque command u_k takes effect after the transport delay
//     tau = (d + f) T: the drive input is u_{k-d} from t_k + f T on;
//   - the drive torque follows its input through a first-order lag, solved
//     exactly between input changes (piecewise-constant input).
//
// Model and run data are apart (as MuJoCo's mjModel/mjData): the force
// elements and handlers below belong to a built telescope system and are
// immutable after it is built; everything that belongs to one run lives in the
// Simbody State, in one discrete variable holding a RunState: a pointer to the
// run's immutable RunSetup (controller gains, delays, commands, wind, the
// recorder) and the run's evolving servo state (controller states, delay line,
// drive stage, sample counters) in fixed-size storage. Copying a State copies
// the whole servo state, so a saved State resumes the run exactly.
#include <Simbody.h>

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "controllers/axis_controller.hpp"
#include "src/model/builder.hpp"
#include "wind/aero.hpp"

namespace boresight::sim {

/// Storage bounds of the servo state (checked by prepareCase with a message
/// naming the controller file).
inline constexpr int kMaxFilterSections = 8;              // loop filter sections per axis
inline constexpr int kMaxPrefilterSections = 4;           // command shaper sections per axis
inline constexpr int kMaxControllerStates = 2 + 2 * kMaxFilterSections + 6 * kMaxPrefilterSections;
inline constexpr int kMaxDelaySamples = 254;            // transport delay <= 254 control periods

/// Commanded trajectory of both axes at time t: position, rate, acceleration.
struct AxisCommands {
    std::array<double, 2> position{{0, 0}}, rate{{0, 0}}, acc{{0, 0}};
};
using CommandSource = std::function<AxisCommands(double t)>;

/// Called at every sample with the state (realized to Velocity), the commands
/// and the torque commands just computed; returns false to stop the run.
using SampleObserver = std::function<bool(const SimTK::State&, long sample, const AxisCommands&,
                                          const std::array<double, 2>& torqueCommand)>;

/// A torque step on a link (test excitation): from `time` on, `torque` N m
/// about the unit `axis_B` of the link's frame.
struct TorqueStep {
    SimTK::MobilizedBodyIndex body;
    SimTK::Vec3 axis_B;
    double torque = 0, time = 0;
};

/// What one run adds to a built system and does not change during the run.
/// Owned by the run; States of the run point to it.
struct RunSetup {
    double samplePeriod = 0;                      // T, s
    std::vector<control::AxisController> controllers;    // az, el: gains and filters (states live in RunState)
    std::array<int, 2> delaySamples{{0, 0}};      // d
    std::array<double, 2> delayFraction{{0, 0}};  // f, 0 <= f < 1
    std::array<double, 2> lag{{0, 0}};            // drive time constants, s (0 = none)
    std::array<double, 2> ffLatency{{0, 0}};      // feedforward latency per axis, s
    /// Azimuth feedforward inertia against the commanded elevation when
    /// feedforward.inertia_follows_elevation is set: J(el) = c0 + c1 cos 2el
    /// + c2 sin 2el (exact for a rigid elevation structure); all zero: off.
    std::array<double, 3> azInertiaVsEl{{0, 0, 0}};
    // Drive and sensor non-idealities per axis (docs/control.md).
    std::array<control::FrictionConfig, 2> friction{};
    std::array<std::vector<control::RippleConfig>, 2> ripple;
    std::array<double, 2> torqueNoise{{0, 0}};    // N m RMS
    std::array<control::EncoderConfig, 2> encoder{};
    std::uint64_t seed = 1;                       // the case seed: the noise is a function of (seed, axis, sample)

    /// What the encoder of axis k reads at sample j for the true angle:
    /// noise added, then quantised.
    double measuredEncoder(int k, long j, double angle) const;
    /// What the motor-rate sensor of axis k reads at sample j.
    double measuredRate(int k, long j, double rate) const;
    /// Torque noise of axis k added to the command of sample j (N m).
    double torqueNoiseAt(int k, long j) const;
    CommandSource commands;
    SampleObserver observer;                      // may be empty
    std::vector<TorqueStep> torqueSteps;
    std::vector<double> markers;                  // sorted times the integrator must stop at
    wind::AeroInput aero;                         // aero.wind null: no wind

    /// Split a transport delay into d + f control periods (same rounding as
    /// lti::discretizeZoh).
    void setDelays(const std::array<double, 2>& delaysS);

    /// Whether axis k's delayed command must end an integrator step where it
    /// takes effect (t_k + f T): only when the torque jumps there (f > 0 and
    /// no lag). With a lag the torque is continuous at the switch and the
    /// switch is scheduled inside the sample (RunState::pendingTime), so the
    /// integrator steps across it.
    bool switchEndsStep(int k) const { return delayFraction[k] > 0 && !(lag[k] > 0); }

    /// The inputs of controller k at sample time t from the commands at t
    /// (position) and at t - latency (rate, acceleration, and the elevation
    /// the azimuth inertia follows), not before the start of the commands.
    control::AxisInputs controllerInputs(int k, double t, const AxisCommands& atT) const;
};

/// The evolving servo state of a run, and its setup. Trivially copyable, so
/// copying a State copies it without further allocation.
struct RunState {
    const RunSetup* setup = nullptr;              // null: no run (equilibrium, linearisation): no drive torque
    long sample = 0;                              // index of the next sample
    std::array<long, 2> switched{{-1, -1}};       // last sample whose delayed command was applied
    std::array<std::array<double, kMaxControllerStates>, 2> controller{};  // AxisController states
    std::array<std::array<double, kMaxDelaySamples + 2>, 2> history{};      // torque commands, ring by sample index
    // Drive stage per axis: current (delayed) input, applied torque when the
    // input last changed, and when.
    std::array<double, 2> input{{0, 0}}, torqueAtSwitch{{0, 0}}, switchTime{{0, 0}};
    // A switch scheduled inside the current sample (lagged axes with f > 0):
    // from pendingTime on, the input is pendingInput. Committed at the next
    // sample event; infinity: none.
    static constexpr double kNoSwitch = std::numeric_limits<double>::infinity();
    std::array<double, 2> pendingTime{{kNoSwitch, kNoSwitch}}, pendingInput{{0, 0}};
    std::array<bool, 2> saturated{{false, false}};
    bool running = false;                         // started: friction and ripple act (not while finding the equilibrium)

    /// Applied drive torque of axis k at time t (exact lag response,
    /// through a scheduled switch if t is past it).
    double applied(int k, double t) const;
    /// Make a scheduled switch of axis k the current input (its time is not
    /// after now); the applied torque does not change.
    void commitPending(int k);
    /// Change the input of axis k at time t, keeping the torque continuous.
    void setInput(int k, double t, double value);
    /// Torque command of sample j of axis k from the delay line.
    double command(int k, long j) const;
};

/// Where the RunState of a system's States is (allocated at realizeTopology).
class RunStateSlot {
public:
    explicit RunStateSlot(const SimTK::Subsystem& subsystem) : subsystem_(subsystem) {}
    void allocate(SimTK::State& s) const;
    const RunState& get(const SimTK::State& s) const;
    /// Writable run state. Invalidates no stage (see allocate()): callers that
    /// change what the forces of the current instant see must invalidate the
    /// dynamics themselves.
    RunState& upd(SimTK::State& s) const;

private:
    const SimTK::Subsystem& subsystem_;
    mutable SimTK::DiscreteVariableIndex index_;  // set once, at realizeTopology
};

/// Force element applying the drive torques to the rotors (reaction on the
/// joint's parent link). Allocates the RunState variable.
class DriveForce : public SimTK::Force::Custom::Implementation {
public:
    DriveForce(const model::BuiltSystem& sys, const RunStateSlot& slot)
        : sys_(sys), slot_(slot), drives_{{sys.drive("az"), sys.drive("el")}} {}
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }
    void realizeTopology(SimTK::State& s) const override { slot_.allocate(s); }

private:
    const model::BuiltSystem& sys_;
    const RunStateSlot& slot_;
    std::array<const model::DriveInfo*, 2> drives_{{nullptr, nullptr}};
};

/// Torque steps of the run on links.
class ExternalTorques : public SimTK::Force::Custom::Implementation {
public:
    ExternalTorques(const SimTK::SimbodyMatterSubsystem& m, const RunStateSlot& slot) : matter_(m), slot_(slot) {}
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector_<SimTK::Vec3>&,
                   SimTK::Vector&) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return true; }

private:
    const SimTK::SimbodyMatterSubsystem& matter_;
    const RunStateSlot& slot_;
};

/// Makes the integrator stop at the run's marker times (discontinuities of
/// excitations).
class TimeMarkers : public SimTK::ScheduledEventHandler {
public:
    explicit TimeMarkers(const RunStateSlot& slot) : slot_(slot) {}
    SimTK::Real getNextEventTime(const SimTK::State& s, bool includeCurrentTime) const override;
    void handleEvent(SimTK::State&, SimTK::Real, bool&) const override {}

private:
    const RunStateSlot& slot_;
};

/// The controllers of both axes as a scheduled event handler.
class ServoEventHandler : public SimTK::ScheduledEventHandler {
public:
    /// InputError if the model lacks an az or el drive.
    ServoEventHandler(const model::BuiltSystem& sys, const RunStateSlot& slot)
        : sys_(sys), slot_(slot), drives_{{&sys.requireDrive("az"), &sys.requireDrive("el")}} {}

    /// Start a run from a static equilibrium in `s`: bind `setup`, and set
    /// every buffered and applied torque and the controller integrators at
    /// the holding torques, the next sample at t0. Returns per axis whether
    /// the controller could be preloaded (AxisController::preloadTorque).
    std::array<bool, 2> start(SimTK::State& s, const RunSetup& setup, const std::array<double, 2>& holdingTorque,
                              double t0) const;

    SimTK::Real getNextEventTime(const SimTK::State& s, bool includeCurrentTime) const override;
    void handleEvent(SimTK::State& s, SimTK::Real accuracy, bool& shouldTerminate) const override;

private:
    const model::BuiltSystem& sys_;
    const RunStateSlot& slot_;
    std::array<const model::DriveInfo*, 2> drives_;
};

}  // namespace boresight::sim
