#include "src/cli/common_options.hpp"

#include <iostream>

#include "src/cli/output_checks.hpp"
#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"

namespace boresight::cli {

void ModelOptions::addTo(CLI::App& app) {
    app.add_option("MODEL", path, "Model file (URDF with bs: extensions), e.g. models/atlast50/atlast50.urdf")
        ->required();
    app.add_option("--set", overrides,
                   "What-if override of a model-file attribute, repeatable: ELEMENT[NAME]/CHILD@ATTR=VALUE, "
                   "e.g. --set 'bs:beam[leg_*]/section@area=0.05' (see docs/model-format.md)");
    app.add_option("--missing-meshes", missingMeshes,
                   "What to do with visuals whose mesh file is missing: error (default), warn, skip")
        ->check(CLI::IsMember({"error", "warn", "skip"}));
    app.add_flag("--allow-nonphysical-inertia", allowNonphysicalInertia,
                 "Accept links whose inertia violates the triangle inequality, with a warning (some published "
                 "URDFs have them); by default they are an error");
}

void DurationOption::addTo(CLI::App& cmd) {
    option_ = cmd.add_option("--duration", value_, "Override the case's duration_s (s, > 0; checked with the case)");
}

std::optional<double> DurationOption::get() const {
    if (!option_ || option_->count() == 0) return std::nullopt;
    checkDurationOption(value_, "--duration");
    return value_;
}

model::ParseOptions ModelOptions::parseOptions() const {
    model::ParseOptions o;
    o.missingMeshes = missingMeshes == "warn"   ? model::MissingMeshPolicy::Warn
                      : missingMeshes == "skip" ? model::MissingMeshPolicy::Skip
                                                : model::MissingMeshPolicy::Error;
    if (allowNonphysicalInertia) o.inertia = model::InertiaCheck::Warn;
    return o;
}

model::ModelSpec ModelOptions::load() const {
    return model::loadModel(path, overrides, "--set", parseOptions());
}

void writeOutput(const std::string& path, const std::string& text) {
    if (path == "-") {
        std::cout << text;
        return;
    }
    writeFileAtomic(path, text);
}

}  // namespace boresight::cli
