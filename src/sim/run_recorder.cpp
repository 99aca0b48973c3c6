#include "src/sim/run_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "src/common/units.hpp"

namespace boresight::sim {

namespace {

const std::vector<std::string> kChannelNames = {
    "t",         "az_cmd",        "el_cmd",        "az_enc",    "el_enc", "az_motor_rate",
    "el_motor_rate", "az_torque_cmd", "el_torque_cmd", "az_torque", "el_torque", "pe_xel",
    "pe_el",     "ctrl_xel",      "ctrl_el",       "res_xel",   "res_el", "pe_corrected_xel", "pe_corrected_el"};
const std::vector<std::string> kChannelUnits = {"s",   "rad", "rad", "rad", "rad", "rad/s", "rad/s", "N m", "N m",
                                                "N m", "N m", "rad", "rad", "rad", "rad",   "rad",   "rad",
                                                "rad", "rad"};
constexpr std::size_t kChannels = 19;

}  // namespace

SimTK::Vec3 windReferencePointOf(const model::BuiltSystem& sys) {
    const model::ModelSpec& spec = sys.spec();
    const model::AeroSpec* ref = nullptr;
    for (const model::AeroSpec& a : spec.aero)
        if (a.kind == model::AeroKind::Dish) {
            ref = &a;
            break;
        }
    if (!ref)
        for (const model::AeroSpec& a : spec.aero)
            if (a.kind != model::AeroKind::Member) {
                ref = &a;
                break;
            }
    SimTK::State s0 = sys.defaultState();   // a copy: the default state is shared between runs
    sys.system.realize(s0, SimTK::Stage::Position);
    if (ref) return (sys.matter.getMobilizedBody(sys.linkBodies.at(ref->link)).getBodyTransform(s0) * ref->X_LA).p();
    return SimTK::Vec3(0);
}

RunRecorder::RunRecorder(const PreparedCase& p, int frameNq)
    : p_(p), pointingModel_(p.telescope->pointingModel()), outputEvery_(p.outputEvery), frameEvery_(p.frameEvery) {
    const double fs = 1.0 / p.samplePeriod();
    Recording& rec = result_.recording;
    rec.names = kChannelNames;
    rec.units = kChannelUnits;
    baseChannels_ = kChannels;
    if (p.wind && !p.model->aero.empty()) {
        // The wind at the reference point and the loads of every loaded body.
        // output.aero_channels: false keeps the wind and drops the loads.
        const model::BuiltSystem& sys = p.telescope->built();
        wind_ = p.wind->field.get();
        windPoint_ = windReferencePointOf(sys);
        if (p.spec.output.aeroChannels) {
            aeroInput_ = std::make_unique<wind::AeroInput>();
            aeroInput_->wind = wind_;
            aeroInput_->settings = p.wind->aero;
            const wind::AeroInput* in = aeroInput_.get();   // stays put if the recorder is moved
            aeroLoads_ = std::make_unique<wind::AeroForce>(sys, [in](const SimTK::State&) { return in; });
            aeroGroups_ = aeroLoads_->loadGroups();
        }
        groupForce_.assign(aeroGroups_.size(), SimTK::Vec3(0));
        groupMoment_.assign(aeroGroups_.size(), SimTK::Vec3(0));
        for (const char* n : {"wind_speed", "wind_from_az", "wind_w"}) rec.names.push_back(n);
        for (const char* u : {"m/s", "rad", "m/s"}) rec.units.push_back(u);
        for (const std::string& g : aeroGroups_)
            for (const char* c : {"fx", "fy", "fz", "mx", "my", "mz"}) {
                rec.names.push_back("aero_" + g + "_" + c);
                rec.units.push_back(c[0] == 'f' ? "N" : "N m");
            }
    }
    rec.channels.assign(rec.names.size(), {});
    const std::size_t n = static_cast<std::size_t>(std::max(0.0, p.spec.durationS - p.spec.settlingS) * fs) + 2;
    statT_.reserve(n);
    for (auto& v : statX_) v.reserve(n);
    for (auto& v : statModel_) v.reserve(n);
    const std::size_t expected = static_cast<std::size_t>(p.spec.durationS * fs / p.outputEvery) + 2;
    for (auto& ch : rec.channels) ch.reserve(expected);
    rec.frameNq = frameNq;
    if (p.frameEvery > 0) {
        const std::size_t frames = static_cast<std::size_t>(p.spec.durationS * fs / p.frameEvery) + 2;
        rec.frameTime.reserve(frames);
        rec.frameQ.reserve(frames * static_cast<std::size_t>(rec.frameNq));
    }
}

std::string RunRecorder::runawayReason(const SampleValues& v, const std::string& where) {
    const double eAz = v.encoder[0] - v.cmd.position[0], eEl = v.encoder[1] - v.cmd.position[1];
    const double off = std::hypot(v.pe.xel, v.pe.el);
    if (std::isfinite(eAz) && std::isfinite(eEl) && std::isfinite(off) && std::abs(eAz) <= kRunawayAxisError &&
        std::abs(eEl) <= kRunawayAxisError && off <= kRunawayPointing)
        return "";
    std::ostringstream ss;
    if (!(std::abs(eAz) <= kRunawayAxisError))
        ss << "azimuth runaway: encoder " << units::radToDeg(eAz) << " deg from the command";
    else if (!(std::abs(eEl) <= kRunawayAxisError))
        ss << "elevation runaway: encoder " << units::radToDeg(eEl) << " deg from the command";
    else
        ss << "line of sight runaway: " << units::radToDeg(off) << " deg off the command";
    if (!where.empty()) ss << " (" << where << ")";
    return ss.str();
}

void RunRecorder::record(long k, const SampleValues& v, bool diverged) {
    const double T = p_.samplePeriod();
    const double ctrlXel = (v.encoder[0] - v.cmd.position[0]) * std::cos(v.cmd.position[1]);
    const double ctrlEl = v.encoder[1] - v.cmd.position[1];
    // The pointing model at the commanded elevation (no azimuth term).
    const pointing::SkyOffset model = pointingModel_.at(v.cmd.position[1]);
    if (!diverged && v.t >= p_.spec.settlingS - 1e-9 * T) {
        statT_.push_back(v.t);
        const double x[6] = {v.pe.xel, v.pe.el, ctrlXel, ctrlEl, v.pe.xel - ctrlXel, v.pe.el - ctrlEl};
        for (int i = 0; i < 6; ++i) statX_[i].push_back(x[i]);
        statModel_[0].push_back(model.xel);
        statModel_[1].push_back(model.el);
    }
    if (k % outputEvery_ == 0 || diverged) {
        const double vals[kChannels] = {v.t,
                                        v.cmd.position[0],
                                        v.cmd.position[1],
                                        v.encoder[0],
                                        v.encoder[1],
                                        v.motorRate[0],
                                        v.motorRate[1],
                                        v.torqueCommand[0],
                                        v.torqueCommand[1],
                                        v.torque[0],
                                        v.torque[1],
                                        v.pe.xel,
                                        v.pe.el,
                                        ctrlXel,
                                        ctrlEl,
                                        v.pe.xel - ctrlXel,
                                        v.pe.el - ctrlEl,
                                        v.pe.xel - model.xel,
                                        v.pe.el - model.el};
        std::vector<std::vector<double>>& ch = result_.recording.channels;
        for (std::size_t i = 0; i < kChannels; ++i) ch[i].push_back(vals[i]);
        if (wind_) recordWind(v, ch);
    }
}

void RunRecorder::recordWind(const SampleValues& v, std::vector<std::vector<double>>& ch) {
    std::size_t c = baseChannels_;
    const SimTK::Vec3 w = wind_->velocity(windPoint_, v.t);
    ch[c++].push_back(std::hypot(w[0], w[1]));
    ch[c++].push_back(std::atan2(-w[1], -w[0]));   // where the horizontal wind comes from
    ch[c++].push_back(w[2]);
    const std::size_t n = aeroGroups_.size();
    if (n == 0) return;   // output.aero_channels: false (or no loaded body)
    if (v.state) {
        aeroLoads_->calcGroupLoads(*v.state, groupForce_.data(), groupMoment_.data());
    } else if (v.aeroLoads) {
        for (std::size_t g = 0; g < n; ++g)
            for (int i = 0; i < 3; ++i) {
                groupForce_[g][i] = v.aeroLoads[6 * g + i];
                groupMoment_[g][i] = v.aeroLoads[6 * g + 3 + i];
            }
    } else {
        for (std::size_t g = 0; g < n; ++g) groupForce_[g] = groupMoment_[g] = SimTK::Vec3(NAN);
    }
    for (std::size_t g = 0; g < n; ++g) {
        for (int i = 0; i < 3; ++i) ch[c++].push_back(groupForce_[g][i]);
        for (int i = 0; i < 3; ++i) ch[c++].push_back(groupMoment_[g][i]);
    }
}

void RunRecorder::addFrame(double t, const double* q) {
    Recording& rec = result_.recording;
    rec.frameTime.push_back(t);
    rec.frameQ.insert(rec.frameQ.end(), q, q + rec.frameNq);
}

void RunRecorder::appendStats(const std::vector<double>& t, const std::array<std::vector<double>, 6>& x,
                              const std::array<std::vector<double>, 2>& model) {
    statT_.insert(statT_.end(), t.begin(), t.end());
    for (int i = 0; i < 6; ++i) statX_[i].insert(statX_[i].end(), x[i].begin(), x[i].end());
    for (int i = 0; i < 2; ++i) statModel_[i].insert(statModel_[i].end(), model[i].begin(), model[i].end());
}

RunResult RunRecorder::finish() {
    RunResult& r = result_;
    r.statsStart = p_.spec.settlingS;
    r.statsEnd = statT_.empty() ? p_.spec.settlingS : statT_.back();
    auto stats = [&](int i) { return computeStats(statT_, statX_[i], r.statsStart, r.statsEnd); };
    r.total = {stats(0), stats(1)};
    r.control = {stats(2), stats(3)};
    r.residual = {stats(4), stats(5)};
    // After the pointing model: the modelled static PE at each sample's
    // commanded elevation subtracted from the total and the residual (the
    // control contribution, encoder minus command, does not change).
    auto corrected = [&](int i, int m) {
        std::vector<double> x(statX_[i].size());
        for (std::size_t k = 0; k < x.size(); ++k) x[k] = statX_[i][k] - statModel_[m][k];
        return computeStats(statT_, x, r.statsStart, r.statsEnd);
    };
    r.totalCorrected = {corrected(0, 0), corrected(1, 1)};
    r.residualCorrected = {corrected(4, 0), corrected(5, 1)};
    r.pointingModel = pointingModel_;
    // The statistics samples are those of the window (recorded from settling on).
    r.spectra = calcRunSpectra(statT_, statX_);
    return std::move(r);
}

}  // namespace boresight::sim
