#pragma once
// Options shared by the commands that read a model file.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "src/model/parser.hpp"

namespace boresight::cli {

struct ModelOptions {
    std::string path;
    std::vector<std::string> overrides;     // --set PATH=VALUE
    std::string missingMeshes = "error";
    bool allowNonphysicalInertia = false;

    /// Adds MODEL (positional), --set and --missing-meshes.
    void addTo(CLI::App& app);
    /// Mesh and inertia policies (the overrides are applied by load()).
    model::ParseOptions parseOptions() const;
    model::ModelSpec load() const;
};

/// Write text to a file atomically, or to stdout when path is "-".
void writeOutput(const std::string& path, const std::string& text);

}  // namespace boresight::cli
