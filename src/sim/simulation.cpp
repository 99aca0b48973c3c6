#include "src/sim/simulation.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/linear/mechanics.hpp"
#include "src/linear/modes.hpp"
#include "src/linear/servo_model.hpp"
#include "src/pointing/optics.hpp"
#include "src/sim/modal_run.hpp"
#include "src/sim/run_recorder.hpp"

namespace boresight::sim {

const std::vector<double>& Recording::channel(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return channels[i];
    throw std::invalid_argument("recording has no channel '" + name + "'");
}

const char* runStatusName(RunStatus s) { return s == RunStatus::Ok ? "ok" : "diverged"; }

namespace {

std::unique_ptr<SimTK::Integrator> makeIntegrator(const IntegratorSettings& in, const SimTK::MultibodySystem& sys,
                                                  double samplePeriod, std::string& description) {
    std::unique_ptr<SimTK::Integrator> integ;
    if (in.method == "rk3") integ = std::make_unique<SimTK::RungeKutta3Integrator>(sys);
    else if (in.method == "rk-merson") integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(sys);
    else if (in.method == "rk-feldberg") integ = std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(sys);
    else if (in.method == "semi-explicit-euler2") integ = std::make_unique<SimTK::SemiExplicitEuler2Integrator>(sys);
    else if (in.method == "verlet") integ = std::make_unique<SimTK::VerletIntegrator>(sys);
    else if (in.method == "cpodes") integ = std::make_unique<SimTK::CPodesIntegrator>(sys);
    else throw InputError("", "integrator.method", "unknown integrator '" + in.method + "'");
    integ->setAccuracy(in.accuracy);
    const double maxStep = in.maxStepS > 0 ? in.maxStepS : samplePeriod;
    integ->setMaximumStepSize(maxStep);
    integ->setAllowInterpolation(false);
    integ->setProjectEveryStep(false);
    std::ostringstream ss;
    ss << in.method << ", accuracy " << in.accuracy << ", max step " << maxStep << " s";
    description = ss.str();
    return integ;
}

/// "" or which body has a non-finite position or velocity. Allocates only
/// when it finds one.
std::string describeNonFinite(const model::BuiltSystem& sys, const SimTK::State& s) {
    // Once per sample: the whole q and u first (cheap); the body only if one is not finite.
    bool finite = true;
    for (const SimTK::Vector* v : {&s.getQ(), &s.getU()})
        for (int i = 0; i < v->size() && finite; ++i) finite = std::isfinite((*v)[i]);
    if (finite) return "";
    for (const auto& b : sys.bodies) {
        const SimTK::MobilizedBody& mb = sys.matter.getMobilizedBody(b.mobod);
        for (int i = 0; i < mb.getNumQ(s); ++i)
            if (!std::isfinite(mb.getOneQ(s, i))) return "body '" + b.name + "' has a non-finite position";
        for (int i = 0; i < mb.getNumU(s); ++i)
            if (!std::isfinite(mb.getOneU(s, i))) return "body '" + b.name + "' has a non-finite velocity";
    }
    return "a generalized coordinate of no named body is not finite";
}

/// The body moving fastest relative to its rigid counterpart (for messages).
std::string fastestBody(const model::BuiltSystem& sys, const SimTK::State& s) {
    double best = -1;
    std::string name;
    for (const auto& b : sys.bodies) {
        const SimTK::MobilizedBody& mb = sys.matter.getMobilizedBody(b.mobod);
        const double v = mb.getBodyOriginVelocity(s).norm();
        if (v > best) {
            best = v;
            name = b.name;
        }
    }
    std::ostringstream ss;
    ss << "fastest body '" << name << "' at " << best << " m/s";
    return ss.str();
}

}  // namespace

struct Run::Impl {
    const PreparedCase& p;
    const TelescopeSystem& tel;
    const model::BuiltSystem& sys;
    RunSetup setup;
    RunRecorder recorder;
    RunResult& result;
    std::string divergence;
    std::unique_ptr<SimTK::Integrator> integ;
    std::unique_ptr<SimTK::TimeStepper> ts;
    std::chrono::steady_clock::time_point wall0;
    double wallBefore = 0;   // wall time of the part of the run before a resume
    long stepsBefore = 0, rejectedBefore = 0;
    bool freshIntegrator = false;  // just initialised: the next chunk needs no restart

    explicit Impl(const PreparedCase& pc)
        : p(pc), tel(*pc.telescope), sys(tel.built()), setup(makeRunSetup(pc)),
          recorder(pc, sys.defaultState().getNQ()), result(recorder.result()) {
        wall0 = std::chrono::steady_clock::now();
        if (p.wind) {
            result.windDescription = p.wind->description;
            result.windRmsSpeedMs = p.wind->rmsSpeedMs;
        }
        setup.observer = [this](const SimTK::State& s, long k, const AxisCommands& cmd,
                                const std::array<double, 2>& tau) { return observe(s, k, cmd, tau); };
    }

    /// Per-sample recording; allocates nothing unless the run diverges.
    bool observe(const SimTK::State& s, long k, const AxisCommands& cmd, const std::array<double, 2>& tau) {
        const RunState& rs = tel.runState().get(s);
        const model::DriveInfo& dAz = sys.requireDrive("az");
        const model::DriveInfo& dEl = sys.requireDrive("el");
        SampleValues v;
        v.t = s.getTime();
        v.state = &s;   // for the aerodynamic load channels
        v.cmd = cmd;
        v.encoder = {sys.encoderAngle(s, dAz), sys.encoderAngle(s, dEl)};
        std::string why = describeNonFinite(sys, s);
        if (why.empty()) {
            try {
                const pointing::ChiefRay ray = pointing::traceChiefRay(sys, tel.optics(), s);
                v.pe = pointing::pointingError(ray.direction, cmd.position[0], cmd.position[1]);
            } catch (const RunError& e) {
                why = e.what();
            }
        }
        if (why.empty() && !RunRecorder::runawayReason(v).empty())
            why = RunRecorder::runawayReason(v, fastestBody(sys, s));
        v.motorRate = {sys.motorRate(s, dAz), sys.motorRate(s, dEl)};
        v.torqueCommand = tau;
        v.torque = {rs.applied(0, v.t), rs.applied(1, v.t)};
        recorder.record(k, v, !why.empty());
        if (recorder.wantsFrame(k)) recorder.addFrame(v.t, &s.getQ()[0]);
        if (!why.empty()) {
            std::ostringstream ss;
            ss << "diverged at t = " << v.t << " s: " << why;
            divergence = ss.str();
            return false;
        }
        return true;
    }

    /// Equilibrium, feedforward inertias, preload; returns the start state.
    SimTK::State start() {
        const linear::Equilibrium eq = findRunEquilibrium(tel, setup);
        try {
            const linear::Equilibrium alone = structureAlone(tel, eq);
            result.modes = calcRunModes(tel, alone, linear::linearizeMechanics(sys, alone.state));
        } catch (const RunError& e) {
            result.warnings.push_back(std::string("no modes to mark on the spectra: ") + e.what());
        }
        const AxisCommands startCmd = setup.commands(0.0);
        const linear::AxisPose pose{startCmd.position[0], startCmd.position[1]};
        result.holdingTorque = {eq.holdingTorqueAz, eq.holdingTorqueEl};
        SimTK::State s = eq.state;
        s.setTime(0.0);
        sys.system.realize(s, SimTK::Stage::Velocity);
        {
            const pointing::ChiefRay ray = pointing::traceChiefRay(sys, tel.optics(), s);
            const pointing::SkyOffset pe = pointing::pointingError(ray.direction, pose.azimuth, pose.elevation);
            result.initialPeXel = pe.xel;
            result.initialPeEl = pe.el;
        }
        // Controllers with the axis inertias at the start pose (feedforward).
        const control::ControlConfig& control = *p.control;
        setup.controllers = {
            linear::makeController(sys, control, "az", linear::axisInertia(sys, s, sys.requireDrive("az"))),
            linear::makeController(sys, control, "el", linear::axisInertia(sys, s, sys.requireDrive("el")))};
        if (control.az.ffInertiaFollowsElevation) setup.azInertiaVsEl = fitAzInertiaVsElevation(sys, s);
        const std::array<bool, 2> preloaded = tel.servo().start(s, setup, result.holdingTorque, 0.0);
        for (int k = 0; k < 2; ++k)
            if (!preloaded[k])
                result.warnings.push_back(std::string(k ? "el" : "az") +
                                          ": neither the velocity nor the position loop integrates (ki = 0), so the "
                                          "controller cannot start at the holding torque: the run starts with a "
                                          "transient and the axis holds with a steady position error");
        for (const auto& w : p.warnings) result.warnings.push_back(w);
        return s;
    }

    void initIntegrator(const SimTK::State& s, double initialStep) {
        integ = makeIntegrator(p.spec.integrator, sys.system, setup.samplePeriod, result.integratorDescription);
        if (initialStep > 0) integ->setInitialStepSize(initialStep);
        ts = std::make_unique<SimTK::TimeStepper>(sys.system, *integ);
        ts->setReportAllSignificantStates(false);
        ts->initialize(s);
        freshIntegrator = true;
    }

    /// Start the integrator afresh at a chunk boundary, as a resumed run does,
    /// keeping its step size: a run in one go and a run saved and resumed at
    /// a chunk boundary then take exactly the same steps.
    void restartIntegrator() {
        stepsBefore += integ->getNumStepsTaken();
        rejectedBefore += integ->getNumErrorTestFailures();
        const SimTK::State s = integ->getState();
        integ->setInitialStepSize(integ->getPredictedNextStepSize());
        ts->initialize(s);
    }

    double wallNow() const {
        return wallBefore + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    }

    void advanceTo(double tEnd, const ProgressCallback& progress) {
        const double total = p.spec.durationS;
        try {
            // Chunk boundaries at exact multiples of the chunk, whatever the
            // target, so that a run saved at a boundary and resumed steps
            // exactly as the run in one go.
            const double chunk = std::max(setup.samplePeriod, std::min(1.0, total / 50));
            double t = integ->getTime();
            while (t < tEnd - 1e-12 && divergence.empty()) {
                // Each chunk starts with an integrator initialised from the
                // state where the last one ended (as a resumed run starts).
                if (!freshIntegrator) restartIntegrator();
                freshIntegrator = false;
                const double next = (std::floor(t / chunk + 1e-9) + 1) * chunk;
                const double target = std::min(tEnd, next);
                SimTK::Integrator::SuccessfulStepStatus st = ts->stepTo(target);
                t = integ->getTime();
                if (st == SimTK::Integrator::EndOfSimulation || integ->isSimulationOver()) {
                    if (divergence.empty() && t < tEnd - 1e-9) {
                        divergence = "integrator stopped at t = " + std::to_string(t) + " s: " +
                                     SimTK::Integrator::getTerminationReasonString(integ->getTerminationReason());
                    }
                    break;
                }
                if (progress) progress(t, total, wallNow());
            }
        } catch (const std::exception& e) {
            std::ostringstream ss;
            ss << "integrator failure at t = " << integ->getTime() << " s: " << e.what();
            divergence = ss.str();
        }
    }

    RunResult finish() {
        const double tEnd = p.spec.durationS;
        const double T = setup.samplePeriod;
        // The sample at t = duration is due exactly at the end, where the
        // time stepper stops without handling it: take it here.
        // Samples handled: the next sample index of the latest state.
        result.samples = tel.runState().get(integ->getState()).sample;
        if (divergence.empty() && std::abs(integ->getTime() - tEnd) <= 1e-9 * T) {
            try {
                SimTK::State last = integ->getState();
                bool terminate = false;
                tel.servo().handleEvent(last, p.spec.integrator.accuracy, terminate);
                result.samples = tel.runState().get(last).sample;
            } catch (const std::exception& e) {
                std::ostringstream ss;
                ss << "integrator failure at t = " << integ->getTime() << " s: " << e.what();
                divergence = ss.str();
            }
        }
        result.simulatedS = integ->getTime();
        result.integratorSteps = stepsBefore + integ->getNumStepsTaken();
        result.integratorRejected = rejectedBefore + integ->getNumErrorTestFailures();
        if (!divergence.empty()) {
            result.status = RunStatus::Diverged;
            result.error = divergence;
        }
        result.wallS = wallNow();
        return recorder.finish();
    }

    std::array<double, 2> inertias() const {
        return {setup.controllers[0].inertia(), setup.controllers[1].inertia()};
    }
};

// Three values (the state's elevation and 60 and 120 deg away) determine the
// three coefficients exactly.
std::array<double, 3> fitAzInertiaVsElevation(const model::BuiltSystem& sys, const SimTK::State& s0) {
    const model::DriveInfo& az = sys.requireDrive("az");
    const model::DriveInfo& el = sys.requireDrive("el");
    const double el0 = sys.loadAngle(s0, el), rotor0 = sys.matter.getMobilizedBody(el.rotor).getOneQ(s0, 0);
    Eigen::Matrix3d X;
    Eigen::Vector3d J;
    for (int i = 0; i < 3; ++i) {
        const double dEl = i * M_PI / 3;
        SimTK::State s = s0;
        sys.matter.getMobilizedBody(el.load).setOneQ(s, 0, el0 + dEl);
        sys.matter.getMobilizedBody(el.rotor).setOneQ(s, 0, rotor0 + el.spec.gearRatio * dEl);
        sys.system.realize(s, SimTK::Stage::Position);
        X.row(i) << 1.0, std::cos(2 * (el0 + dEl)), std::sin(2 * (el0 + dEl));
        J(i) = linear::axisInertia(sys, s, az);
    }
    const Eigen::Vector3d c = X.fullPivLu().solve(J);
    return {c(0), c(1), c(2)};
}

linear::Equilibrium findRunEquilibrium(const TelescopeSystem& tel, const RunSetup& setup) {
    const model::BuiltSystem& sys = tel.built();
    SimTK::State s0 = sys.defaultState();
    tel.runState().upd(s0).setup = &setup;
    const AxisCommands startCmd = setup.commands(0.0);
    linear::EquilibriumOptions eo;
    eo.initial = &s0;
    return linear::findEquilibrium(sys, {startCmd.position[0], startCmd.position[1]}, eo);
}

linear::Equilibrium structureAlone(const TelescopeSystem& tel, const linear::Equilibrium& runEquilibrium) {
    linear::Equilibrium lin = runEquilibrium;
    tel.runState().upd(lin.state).setup = nullptr;
    lin.state.setTime(0.0);
    tel.built().system.realize(lin.state, SimTK::Stage::Velocity);
    return lin;
}

std::vector<RunMode> calcRunModes(const TelescopeSystem& tel, const linear::Equilibrium& eq,
                                  const linear::MechanicalModel& mech) {
    const linear::ModalResult m = linear::calcModes(tel.built(), eq, mech, linear::DriveCondition::Locked);
    std::vector<RunMode> out;
    for (const linear::Mode& mode : m.modes) out.push_back({mode.frequencyHz, mode.dampingRatio, mode.label});
    return out;
}

RunSetup makeRunSetup(const PreparedCase& p) {
    const model::BuiltSystem& sys = p.telescope->built();
    const control::ControlConfig& control = *p.control;
    RunSetup setup;
    setup.samplePeriod = control.samplePeriod();
    setup.lag = {control.az.lagS, control.el.lagS};
    setup.ffLatency = {control.az.ffLatencyS, control.el.ffLatencyS};
    setup.friction = {control.az.friction, control.el.friction};
    setup.ripple = {control.az.ripple, control.el.ripple};
    setup.torqueNoise = {control.az.torqueNoiseNm, control.el.torqueNoiseNm};
    setup.encoder = {control.az.encoder, control.el.encoder};
    setup.seed = p.spec.seed;
    setup.setDelays({control.az.delayS, control.el.delayS});
    setup.controllers = {linear::makeController(sys, control, "az", 0.0),
                         linear::makeController(sys, control, "el", 0.0)};
    setup.commands = p.commands;
    for (const auto& e : p.spec.excitations) {
        if (e.kind != Excitation::Kind::TorqueStep) continue;
        setup.torqueSteps.push_back({sys.linkBodies.at(e.link),
                                     SimTK::Vec3(e.axisVector[0], e.axisVector[1], e.axisVector[2]), e.amplitude,
                                     e.timeS});
        setup.markers.push_back(e.timeS);
    }
    std::sort(setup.markers.begin(), setup.markers.end());
    if (p.wind) {
        setup.aero.wind = p.wind->field.get();
        setup.aero.settings = p.wind->aero;
    }
    return setup;
}

Run::Run(const PreparedCase& p) : impl_(std::make_unique<Impl>(p)) {
    const SimTK::State s = impl_->start();
    impl_->initIntegrator(s, 0.0);
}

Run::Run(const PreparedCase& p, const RunSnapshot& saved) : impl_(std::make_unique<Impl>(p)) {
    Impl& r = *impl_;
    // The recording so far, into the reserved storage.
    const RunResult& part = saved.partial;
    for (std::size_t i = 0; i < part.recording.channels.size(); ++i)
        r.result.recording.channels[i].insert(r.result.recording.channels[i].end(),
                                              part.recording.channels[i].begin(), part.recording.channels[i].end());
    r.result.recording.frameTime.insert(r.result.recording.frameTime.end(), part.recording.frameTime.begin(),
                                        part.recording.frameTime.end());
    r.result.recording.frameQ.insert(r.result.recording.frameQ.end(), part.recording.frameQ.begin(),
                                     part.recording.frameQ.end());
    r.recorder.appendStats(saved.statT, saved.statX, saved.statModel);
    r.result.holdingTorque = part.holdingTorque;
    r.result.initialPeXel = part.initialPeXel;
    r.result.initialPeEl = part.initialPeEl;
    r.result.warnings = part.warnings;
    r.result.modes = part.modes;
    r.divergence = part.error;
    r.wallBefore = saved.wallS;
    r.stepsBefore = part.integratorSteps;
    r.rejectedBefore = part.integratorRejected;
    // The feedforward inertias of the run, and the state bound to this run's setup.
    const control::ControlConfig& control = *p.control;
    r.setup.controllers = {linear::makeController(r.sys, control, "az", saved.inertia[0]),
                           linear::makeController(r.sys, control, "el", saved.inertia[1])};
    r.setup.azInertiaVsEl = saved.azInertiaVsEl;
    SimTK::State s = saved.state;
    r.tel.runState().upd(s).setup = &r.setup;
    r.initIntegrator(s, saved.nextStepSize);
}

Run::~Run() = default;

void Run::advanceTo(double t, const ProgressCallback& progress) { impl_->advanceTo(t, progress); }
double Run::time() const { return impl_->integ->getTime(); }
bool Run::diverged() const { return !impl_->divergence.empty(); }

RunSnapshot Run::snapshot() const {
    const Impl& r = *impl_;
    RunSnapshot snap;
    snap.state = r.integ->getState();
    snap.partial = r.result;
    snap.partial.error = r.divergence;
    snap.partial.integratorSteps = r.stepsBefore + r.integ->getNumStepsTaken();
    snap.partial.integratorRejected = r.rejectedBefore + r.integ->getNumErrorTestFailures();
    snap.statT = r.recorder.statT();
    snap.statX = r.recorder.statX();
    snap.statModel = r.recorder.statModel();
    snap.nextStepSize = r.integ->getPredictedNextStepSize();
    snap.inertia = r.inertias();
    snap.azInertiaVsEl = r.setup.azInertiaVsEl;
    snap.wallS = r.wallNow();
    return snap;
}

RunResult Run::finish() { return impl_->finish(); }

RunResult simulate(const CaseSpec& c, const model::ModelSpec& spec, const control::ControlConfig& control,
                   const ProgressCallback& progress) {
    const PreparedCase p = prepareCase(c, std::make_shared<const model::ModelSpec>(spec), control);
    return simulate(p, progress);
}

RunResult simulate(const PreparedCase& p, const ProgressCallback& progress) {
    if (p.spec.solver == Solver::Modal) return simulateModal(p, progress);
    Run run(p);
    run.advanceTo(p.spec.durationS, progress);
    return run.finish();
}

}  // namespace boresight::sim
