#include "src/sim/prepare.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "controllers/control_overrides.hpp"
#include "src/model/parser.hpp"

namespace fs = std::filesystem;

namespace boresight::sim {
namespace {

/// Most samples one run records (docs/case-format.md, docs/reliability.md).
constexpr double kMaxRecordedSamples = 2e7;

std::string num(double v) {
    char b[48];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

std::string modelKey(const CaseSpec& c) {
    std::string key = c.modelPath;
    for (const auto& o : c.overrides) key += '\n' + o;
    return key;
}

/// The controller file and its overrides: a campaign varies the gains of one file.
std::string controlKey(const CaseSpec& c) {
    std::string key = c.controlPath;
    for (const auto& o : c.controlOverrides) key += '\n' + o;
    return key;
}

control::ControlConfig loadCaseControl(const CaseSpec& c) {
    return control::loadControlConfig(c.controlPath, c.controlOverrides, c.file + ": control_overrides");
}

model::ModelSpec loadCaseModel(const CaseSpec& c) { return model::loadModel(c.modelPath, c.overrides, c.file + ": overrides"); }

/// The pose within the drive joints' limits (scans check their whole range).
void checkPose(const CaseSpec& c, const model::ModelSpec& spec) {
    for (const char* axis : {"az", "el"}) {
        const model::JointSpec* j = spec.driveJoint(axis);
        const bool az = std::string(axis) == "az";
        const double angle = az ? c.azimuth : c.elevation;
        if (j && j->hasLimits && (angle < j->lower - 1e-12 || angle > j->upper + 1e-12))
            throw InputError(c.file, az ? "pose.azimuth_deg" : "pose.elevation_deg",
                             num(units::radToDeg(angle)) + " deg is outside the limits [" +
                                 num(units::radToDeg(j->lower)) + ", " + num(units::radToDeg(j->upper)) +
                                 "] deg of the " + axis + " joint '" + j->name + "' of " + spec.file);
    }
}

/// Storage bounds of the servo state in the Simbody State (servo.hpp).
void checkControllerBounds(const control::ControlConfig& cfg, const std::string& file) {
    for (const control::AxisConfig* a : {&cfg.az, &cfg.el}) {
        if (static_cast<int>(a->filters.size()) > kMaxFilterSections)
            throw InputError(file, a->axis + ".filters",
                             std::to_string(a->filters.size()) + " filter sections; at most " +
                                 std::to_string(kMaxFilterSections) + " are supported");
        if (static_cast<int>(a->prefilter.size()) > kMaxPrefilterSections)
            throw InputError(file, a->axis + ".feedforward.prefilter",
                             std::to_string(a->prefilter.size()) + " prefilter sections; at most " +
                                 std::to_string(kMaxPrefilterSections) + " are supported");
        const double periods = a->delayS / cfg.samplePeriod();
        if (periods > kMaxDelaySamples)
            throw InputError(file, a->axis + ".delay_s",
                             num(a->delayS) + " s is " + num(periods) + " control periods; at most " +
                                 std::to_string(kMaxDelaySamples) + " are supported");
    }
}

}  // namespace

CommandSource caseCommands(const CaseSpec& c) {
    const double az0 = c.azimuth, el0 = c.elevation;
    std::vector<Excitation> ex;
    for (const auto& e : c.excitations)
        if (e.kind != Excitation::Kind::TorqueStep) ex.push_back(e);
    return [az0, el0, ex](double t) {
        AxisCommands a;
        a.position = {az0, el0};
        for (const auto& e : ex) {
            const int k = e.axis == "az" ? 0 : 1;
            if (t < e.timeS) continue;
            if (e.kind == Excitation::Kind::CommandStep) {
                a.position[k] += e.amplitude;
            } else {
                const double w = 2 * M_PI * e.frequencyHz, ph = w * (t - e.timeS);
                a.position[k] += e.amplitude * std::sin(ph);
                a.rate[k] += e.amplitude * w * std::cos(ph);
                a.acc[k] -= e.amplitude * w * w * std::sin(ph);
            }
        }
        return a;
    };
}

std::shared_ptr<const model::ModelSpec> ModelCache::model(const CaseSpec& c, const std::string& stamp) {
    const std::string key = modelKey(c);
    auto it = models_.find(key);
    if (!stamp.empty() && it != models_.end() && it->second.stamp == stamp) {
        ++hits_;
        return it->second.value;
    }
    ++misses_;
    auto spec = std::make_shared<const model::ModelSpec>(loadCaseModel(c));
    if (!stamp.empty()) {
        if (models_.size() >= kMaxModels) models_.clear();  // an override sweep: each model once, memory bounded
        models_[key] = {stamp, spec};
    }
    return spec;
}

std::shared_ptr<const TelescopeSystem> ModelCache::telescope(const CaseSpec& c, const std::string& stamp) {
    const std::string key = modelKey(c);
    auto it = systems_.find(key);
    if (!stamp.empty() && it != systems_.end() && it->second.stamp == stamp) return it->second.value;
    // The parsed model as model() gave it for this case (not counted again).
    auto m = models_.find(key);
    auto spec = !stamp.empty() && m != models_.end() && m->second.stamp == stamp ? m->second.value : model(c, stamp);
    auto sys = std::make_shared<const TelescopeSystem>(spec);
    ++systemsBuilt_;
    if (!stamp.empty()) {
        if (systems_.size() >= kMaxModels) systems_.clear();
        systems_[key] = {stamp, sys};
    }
    return sys;
}

std::shared_ptr<const control::ControlConfig> ModelCache::control(const CaseSpec& c, const std::string& stamp) {
    const std::string key = controlKey(c);
    auto it = controls_.find(key);
    if (!stamp.empty() && it != controls_.end() && it->second.stamp == stamp) {
        ++hits_;
        return it->second.value;
    }
    ++misses_;
    auto cfg = std::make_shared<const control::ControlConfig>(loadCaseControl(c));
    if (!stamp.empty()) {
        if (controls_.size() >= kMaxModels) controls_.clear();
        controls_[key] = {stamp, cfg};
    }
    return cfg;
}

namespace {

/// Everything after the model and controller file are loaded.
void compile(PreparedCase& p, const CaseSpec& c, control::ControlConfig control, const PrepareOptions& opt) {
    CaseSpec& cs = p.spec;
    cs = c;
    const model::ModelSpec& spec = *p.model;
    // The option's refusals name the option; the case's name the case's key.
    const std::string durFile = opt.durationS ? "" : c.file;
    const std::string durKey = opt.durationS ? "--duration" : "duration_s";
    if (opt.durationS) {
        if (!(*opt.durationS > 0) || !std::isfinite(*opt.durationS))
            throw InputError("", "--duration", "must be a positive number of seconds, got " + num(*opt.durationS));
        cs.durationS = *opt.durationS;
        if (cs.settlingS >= cs.durationS)
            throw InputError("", "--duration",
                             "not longer than the case's settling window (settling_s " + num(cs.settlingS) + " s)");
    }
    checkControllerBounds(control, c.controlPath);
    if (opt.solver) cs.solver = *opt.solver;
    if (cs.solver == Solver::Modal && c.scan)
        throw InputError(opt.solver ? "" : c.file, opt.solver ? "--solver" : "solver",
                         "the modal solver is linear about one pose, and a scan moves the axes through large angles: "
                         "scan cases run with the nonlinear solver (docs/modal.md, \"Validity\")");
    if (cs.solver == Solver::Modal)
        for (const control::AxisConfig* a : {&control.az, &control.el})
            if (a->hasDriveForces())
                throw InputError(c.controlPath, "axes." + a->axis + ".drive." + (a->friction.enabled() ? "friction" : "ripple"),
                                 "friction and torque ripple are forces of the nonlinear model: the modal solver "
                                 "(linear about one pose) does not have them; run with the nonlinear solver");

    if (c.scan) {
        p.scan = makeScanCase(cs, spec);
        const ScanCase& sc = *p.scan;
        // Feedforward is a case option: velocity and acceleration feedforward
        // of both axes on (gain 1) or off.
        for (control::AxisConfig* a : {&control.az, &control.el}) {
            a->ffVelocity = sc.feedforward ? 1.0 : 0.0;
            a->ffAcceleration = sc.feedforward ? 1.0 : 0.0;
        }
        const double scanS = sc.trajectory->getDuration();
        if (cs.durationS <= 0) cs.durationS = scanS;
        else if (cs.durationS > scanS + 1e-9)
            throw InputError(durFile, durKey,
                             num(cs.durationS) + " s is longer than the scan (" + num(scanS) +
                                 " s); shorten it, leave it out, or add repetitions");
        if (cs.settlingS >= cs.durationS)
            throw InputError(c.file, "settling_s",
                             num(cs.settlingS) + " s is not shorter than the scan's " + num(cs.durationS) + " s");
        p.commands = scanCommands(sc, cs);
    } else {
        checkPose(cs, spec);
        p.commands = caseCommands(cs);
    }

    for (const auto& e : c.excitations)
        if (e.kind == Excitation::Kind::TorqueStep && !spec.findLink(e.link))
            throw InputError(c.file, "excitation", "torque_step on unknown link '" + e.link + "'");

    // Sampling of the recording and the statistics window.
    const double T = control.samplePeriod();
    const double fs = control.sampleRateHz;
    const double outRate = cs.output.rateHz > 0 ? cs.output.rateHz : fs;
    const double ratio = fs / outRate;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1)
        throw InputError(c.file, "output.rate_hz",
                         num(outRate) + " Hz does not divide the control sample rate " + num(fs) + " Hz");
    p.outputEvery = std::lround(ratio);
    // The recording is held in memory until the run ends: bound it before any
    // buffer is sized (a duration of 1e12 s must be refused, not bad_alloc).
    const double recorded = cs.durationS * outRate;
    if (!(recorded <= kMaxRecordedSamples))
        throw InputError(durFile, durKey,
                         num(cs.durationS) + " s recorded at " + num(outRate) + " Hz is " + num(recorded) +
                             " samples, more than the limit of " + num(kMaxRecordedSamples) +
                             "; shorten the run or lower output.rate_hz");
    if (cs.durationS - cs.settlingS < 2 * T - 1e-12)
        throw InputError(c.file, "settling_s",
                         "the statistics window (duration_s - settling_s = " + num(cs.durationS - cs.settlingS) +
                             " s) must hold at least two control periods (" + num(2 * T) + " s)");
    p.frameEvery = cs.output.framesHz > 0 ? std::max(1L, std::lround(fs / cs.output.framesHz)) : 0;

    if (c.wind) {
        if (spec.aero.empty())
            throw InputError(c.file, c.wind->where(),
                             "the case has wind but the model has no <bs:aero> elements: no wind loads");
        // A synthetic series is checked on 1 s (building a long one costs more than the check is worth).
        const bool synthetic = c.wind->getString("source", "") == "synthetic";
        const double windS = opt.mode == PrepareMode::Check && synthetic ? std::min(cs.durationS, 1.0) : cs.durationS;
        p.wind = wind::makeWindCase(*c.wind, c.azimuth, windS, c.seed, fs::path(c.file).parent_path().string());
    }
    p.control = std::make_shared<const control::ControlConfig>(std::move(control));
}

}  // namespace

PreparedCase prepareCase(const CaseSpec& c, const PrepareOptions& opt) {
    PreparedCase p;
    p.provenance = collectProvenance(c);
    ModelCache* cache = opt.cache;
    p.model = cache ? cache->model(c, p.provenance.modelSha256)
                    : std::make_shared<const model::ModelSpec>(loadCaseModel(c));
    control::ControlConfig control =
        cache ? *cache->control(c, p.provenance.controlSha256) : loadCaseControl(c);
    p.telescope = cache ? cache->telescope(c, p.provenance.modelSha256) : std::make_shared<const TelescopeSystem>(p.model);
    compile(p, c, std::move(control), opt);
    return p;
}

PreparedCase prepareCase(const CaseSpec& c, std::shared_ptr<const model::ModelSpec> model,
                         const control::ControlConfig& control, const PrepareOptions& opt) {
    PreparedCase p;
    p.model = std::move(model);
    p.telescope = std::make_shared<const TelescopeSystem>(p.model);
    compile(p, c, control, opt);
    return p;
}

std::string checkCase(const CaseSpec& c, ModelCache* cache, double* durationS) {
    try {
        PrepareOptions o;
        o.mode = PrepareMode::Check;
        o.cache = cache;
        const PreparedCase p = prepareCase(c, o);
        if (durationS) *durationS = p.spec.durationS;
        return "";
    } catch (const InputError& e) {
        return e.what();
    }
}

}  // namespace boresight::sim
