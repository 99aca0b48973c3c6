#include "src/sim/run_case.hpp"

#include "controllers/control_config.hpp"
#include "src/common/error.hpp"
#include "src/model/parser.hpp"
#include "src/sim/scan_case.hpp"
#include "wind/wind_case.hpp"

#include <filesystem>

namespace boresight::sim {

namespace {

model::ModelSpec loadCaseModel(const CaseSpec& c) { return model::loadModel(c.modelPath, c.overrides, c.file + ": overrides"); }

}  // namespace

std::shared_ptr<const model::ModelSpec> ModelCache::model(const CaseSpec& c, const std::string& stamp) {
    std::string key = c.modelPath;
    for (const auto& o : c.overrides) key += '\n' + o;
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

std::shared_ptr<const control::ControlConfig> ModelCache::control(const std::string& path, const std::string& stamp) {
    auto it = controls_.find(path);
    if (!stamp.empty() && it != controls_.end() && it->second.stamp == stamp) {
        ++hits_;
        return it->second.value;
    }
    ++misses_;
    auto cfg = std::make_shared<const control::ControlConfig>(control::loadControlConfig(path));
    if (!stamp.empty()) {
        if (controls_.size() >= kMaxModels) controls_.clear();
        controls_[path] = {stamp, cfg};
    }
    return cfg;
}

CaseRun runCase(const CaseSpec& c, const ProgressCallback& progress, ModelCache* cache) {
    CaseRun out;
    out.provenance = collectProvenance(c);
    std::shared_ptr<const model::ModelSpec> specPtr =
        cache ? cache->model(c, out.provenance.modelSha256) : std::make_shared<const model::ModelSpec>(loadCaseModel(c));
    const model::ModelSpec& spec = *specPtr;
    control::ControlConfig control =
        cache ? *cache->control(c.controlPath, out.provenance.controlSha256) : control::loadControlConfig(c.controlPath);
    SimulationInputs inputs;
    CaseSpec run = c;
    if (c.scan) {
        const ScanCase sc = makeScanCase(c, spec);
        inputs.trajectory = scanCommands(sc, c);
        // Feedforward is a case option: velocity and acceleration feedforward
        // of both axes on (gain 1) or off.
        for (control::AxisConfig* a : {&control.az, &control.el}) {
            a->ffVelocity = sc.feedforward ? 1.0 : 0.0;
            a->ffAcceleration = sc.feedforward ? 1.0 : 0.0;
        }
        if (run.durationS <= 0) run.durationS = sc.trajectory->getDuration();
        if (run.durationS > sc.trajectory->getDuration() + 1e-9)
            throw InputError(c.file, "duration_s",
                             "longer than the scan (" + std::to_string(sc.trajectory->getDuration()) +
                                 " s); shorten it or add repetitions");
        if (run.settlingS >= run.durationS)
            throw InputError(c.file, "settling_s", "not shorter than the scan duration");
    }
    std::string windDescription;
    double windRms = 0;
    if (c.wind) {
        const std::string baseDir = std::filesystem::path(c.file).parent_path().string();
        const wind::WindCase wc = wind::makeWindCase(*c.wind, c.azimuth, run.durationS, c.seed, baseDir);
        if (spec.aero.empty())
            throw InputError(c.file, c.wind->where(),
                             "the case has wind but the model has no <bs:aero> elements: no wind loads");
        inputs.forces.push_back([wc](model::BuiltSystem& bs) {
            SimTK::Force::Custom(bs.forces, new wind::AeroForce(bs, wc.field, wc.aero));
        });
        windDescription = wc.description;
        windRms = wc.rmsSpeedMs;
    }
    out.result = simulate(run, spec, control, inputs, progress);
    out.result.windDescription = windDescription;
    out.result.windRmsSpeedMs = windRms;
    return out;
}

}  // namespace boresight::sim
