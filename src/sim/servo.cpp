#include "src/sim/servo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace boresight::sim {

void RunSetup::setDelays(const std::array<double, 2>& delays) {
    const double T = samplePeriod;
    for (int k = 0; k < 2; ++k) {
        delaySamples[k] = static_cast<int>(std::floor(delays[k] / T + 1e-12));
        delayFraction[k] = delays[k] / T - delaySamples[k];
        if (delayFraction[k] < 1e-12) delayFraction[k] = 0;
        if (delayFraction[k] > 1 - 1e-12) {
            delayFraction[k] = 0;
            ++delaySamples[k];
        }
    }
}

control::AxisInputs RunSetup::controllerInputs(int k, double t, const AxisCommands& atT) const {
    control::AxisInputs in;
    in.command = atT.position[k];
    const double L = ffLatency[k];
    const AxisCommands late = L > 0 ? commands(std::max(t - L, 0.0)) : atT;
    in.commandRate = late.rate[k];
    in.commandAcc = late.acc[k];
    if (k == 0 && (azInertiaVsEl[0] != 0 || azInertiaVsEl[1] != 0 || azInertiaVsEl[2] != 0)) {
        const double el = late.position[1];
        in.ffInertia = azInertiaVsEl[0] + azInertiaVsEl[1] * std::cos(2 * el) + azInertiaVsEl[2] * std::sin(2 * el);
    }
    return in;
}

namespace {
// Noise streams of the counter-based generator, per axis.
constexpr std::uint64_t kStreamEncoder = 1, kStreamRate = 2, kStreamTorque = 3;
std::uint64_t stream(int k, std::uint64_t s) { return 16 * static_cast<std::uint64_t>(k) + s; }
}  // namespace

double RunSetup::measuredEncoder(int k, long j, double angle) const {
    const control::EncoderConfig& e = encoder[k];
    if (e.noise > 0) angle += e.noise * control::gaussian(seed, stream(k, kStreamEncoder), j);
    return control::quantise(angle, e.bits);
}

double RunSetup::measuredRate(int k, long j, double rate) const {
    const control::EncoderConfig& e = encoder[k];
    return e.rateNoise > 0 ? rate + e.rateNoise * control::gaussian(seed, stream(k, kStreamRate), j) : rate;
}

double RunSetup::torqueNoiseAt(int k, long j) const {
    return torqueNoise[k] > 0 ? torqueNoise[k] * control::gaussian(seed, stream(k, kStreamTorque), j) : 0.0;
}

double RunState::applied(int k, double t) const {
    const double lag = setup->lag[k];
    if (lag <= 0) return input[k];
    const double tp = pendingTime[k];
    if (t < tp) return input[k] + (torqueAtSwitch[k] - input[k]) * std::exp(-(t - switchTime[k]) / lag);
    const double atSwitch = input[k] + (torqueAtSwitch[k] - input[k]) * std::exp(-(tp - switchTime[k]) / lag);
    return pendingInput[k] + (atSwitch - pendingInput[k]) * std::exp(-(t - tp) / lag);
}

void RunState::setInput(int k, double t, double value) {
    torqueAtSwitch[k] = applied(k, t);
    switchTime[k] = t;
    input[k] = value;
}

void RunState::commitPending(int k) {
    if (pendingTime[k] == kNoSwitch) return;
    const double tp = pendingTime[k];
    pendingTime[k] = kNoSwitch;
    setInput(k, tp, pendingInput[k]);
}

double RunState::command(int k, long j) const {
    // The delay line holds the commands of samples sample - cap .. sample - 1
    // (cap = d + 2); older ones read as the oldest kept.
    const long cap = setup->delaySamples[k] + 2;
    j = std::max(j, sample - cap);
    return history[k][static_cast<std::size_t>(((j % cap) + cap) % cap)];
}

void RunStateSlot::allocate(SimTK::State& s) const {
    // Changing the run state invalidates no stage by itself: it changes only
    // at events, where the applied drive torque is continuous (the lag starts
    // from the torque applied at that instant), so what the state has cached
    // at the event time stays valid and the integrator need not restart.
    // Where a torque does jump (an axis without lag), handleEvent invalidates
    // the dynamics itself.
    index_ = subsystem_.allocateDiscreteVariable(s, SimTK::Stage::Report, new SimTK::Value<RunState>());
}

const RunState& RunStateSlot::get(const SimTK::State& s) const {
    return SimTK::Value<RunState>::downcast(subsystem_.getDiscreteVariable(s, index_)).get();
}

RunState& RunStateSlot::upd(SimTK::State& s) const {
    return SimTK::Value<RunState>::updDowncast(subsystem_.updDiscreteVariable(s, index_)).upd();
}

void DriveForce::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                           SimTK::Vector& mobilityForces) const {
    const RunState& rs = slot_.get(s);
    if (!rs.setup) return;
    const RunSetup& su = *rs.setup;
    const double t = s.getTime();
    for (int k = 0; k < 2; ++k) {
        if (!drives_[k]) continue;
        const model::DriveInfo& d = *drives_[k];
        double tau = rs.applied(k, t);
        if (rs.running && !su.ripple[k].empty()) {
            const double motorAngle = sys_.matter.getMobilizedBody(d.rotor).getOneQ(s, 0);  // motor side
            tau += control::rippleTorque(su.ripple[k], motorAngle, t, tau);
        }
        sys_.addDriveTorque(s, d, tau, mobilityForces);
        // Bearing friction between the axis and its parent, against the axis rate.
        if (rs.running && su.friction[k].enabled())
            sys_.matter.getMobilizedBody(d.load).applyOneMobilityForce(
                s, 0, control::frictionTorque(su.friction[k], sys_.loadRate(s, d)), mobilityForces);
    }
}

void ExternalTorques::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    const RunState& rs = slot_.get(s);
    if (!rs.setup) return;
    for (const TorqueStep& st : rs.setup->torqueSteps) {
        if (s.getTime() < st.time) continue;
        const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(st.body);
        mb.applyBodyTorque(s, mb.getBodyRotation(s) * (st.torque * st.axis_B), bodyForces);
    }
}

SimTK::Real TimeMarkers::getNextEventTime(const SimTK::State& s, bool includeCurrentTime) const {
    const RunState& rs = slot_.get(s);
    if (!rs.setup) return SimTK::Infinity;
    for (double t : rs.setup->markers)
        if (t > s.getTime() || (includeCurrentTime && t == s.getTime())) return t;
    return SimTK::Infinity;
}

std::array<bool, 2> ServoEventHandler::start(SimTK::State& s, const RunSetup& setup,
                                             const std::array<double, 2>& hold, double t0) const {
    RunState& rs = slot_.upd(s);
    rs = RunState();
    rs.setup = &setup;
    std::array<bool, 2> ok{{true, true}};
    const AxisCommands cmd0 = setup.commands(t0);
    for (int k = 0; k < 2; ++k) {
        ok[k] = setup.controllers[k].preloadTorque(hold[k], rs.controller[k].data());
        setup.controllers[k].preloadReference(setup.controllerInputs(k, t0, cmd0), rs.controller[k].data());
        rs.history[k].fill(hold[k]);  // commands of samples -d-2 .. -1
        rs.input[k] = hold[k];
        rs.torqueAtSwitch[k] = hold[k];
        rs.switchTime[k] = t0;
    }
    rs.sample = static_cast<long>(std::ceil(t0 / setup.samplePeriod - 1e-9));
    rs.running = true;
    rs.switched = {rs.sample - 1, rs.sample - 1};
    return ok;
}

SimTK::Real ServoEventHandler::getNextEventTime(const SimTK::State& s, bool) const {
    const RunState& rs = slot_.get(s);
    if (!rs.setup) return SimTK::Infinity;
    // Everything due up to now has been handled, so the earliest pending
    // sample or delayed-command switch is the next event.
    const RunSetup& su = *rs.setup;
    const double T = su.samplePeriod;
    double next = rs.sample * T;
    for (int k = 0; k < 2; ++k) {
        if (!su.switchEndsStep(k)) continue;
        const long j = rs.switched[k] + 1;
        if (j < rs.sample) next = std::min(next, j * T + su.delayFraction[k] * T);
    }
    return next;
}

void ServoEventHandler::handleEvent(SimTK::State& s, SimTK::Real, bool& shouldTerminate) const {
    sys_.system.realize(s, SimTK::Stage::Velocity);
    RunState& rs = slot_.upd(s);
    const RunSetup& su = *rs.setup;
    const double t = s.getTime();
    const double T = su.samplePeriod;
    const double eps = 1e-9 * T;
    // Delayed commands whose fraction of a sample has elapsed: a scheduled
    // switch (lagged axis) becomes the current input; an unlagged one is
    // applied now (the integrator stopped here for it).
    for (int k = 0; k < 2; ++k) {
        if (rs.pendingTime[k] <= t + eps) rs.commitPending(k);
        const double f = su.switchEndsStep(k) ? su.delayFraction[k] : 0;
        while (f > 0 && rs.switched[k] + 1 < rs.sample && (rs.switched[k] + 1) * T + f * T <= t + eps) {
            const long j = ++rs.switched[k];
            rs.setInput(k, t, rs.command(k, j - su.delaySamples[k]));
        }
    }
    while (rs.sample * T <= t + eps) {
        const long kSample = rs.sample;
        const AxisCommands cmd = su.commands(kSample * T);
        std::array<double, 2> tau{{0, 0}};
        for (int k = 0; k < 2; ++k) {
            const model::DriveInfo& d = *drives_[k];
            control::AxisInputs in = su.controllerInputs(k, kSample * T, cmd);
            in.encoder = su.measuredEncoder(k, kSample, sys_.encoderAngle(s, d));
            in.motorRate = su.measuredRate(k, kSample, sys_.motorRate(s, d));
            bool sat = false;
            tau[k] = su.controllers[k].step(in, rs.controller[k].data(), &sat);
            rs.saturated[k] = sat;
            const long cap = su.delaySamples[k] + 2;
            rs.history[k][static_cast<std::size_t>(((kSample % cap) + cap) % cap)] = tau[k] + su.torqueNoiseAt(k, kSample);
        }
        ++rs.sample;
        for (int k = 0; k < 2; ++k) {
            if (su.delayFraction[k] == 0) {
                rs.switched[k] = kSample;
                rs.setInput(k, t, rs.command(k, kSample - su.delaySamples[k]));
            } else if (!su.switchEndsStep(k)) {
                // Takes effect at t_k + f T, inside this sample, continuously.
                rs.commitPending(k);
                rs.switched[k] = kSample;
                rs.pendingTime[k] = (kSample + su.delayFraction[k]) * T;
                rs.pendingInput[k] = rs.command(k, kSample - su.delaySamples[k]);
            }
        }
        if (su.observer && !su.observer(s, kSample, cmd, tau)) shouldTerminate = true;
    }
    // Without a lag the applied torque jumps with its input: the cached
    // dynamics of this instant are stale.
    if (su.lag[0] <= 0 || su.lag[1] <= 0) s.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
}

}  // namespace boresight::sim
