#pragma once
// Options shared by the commands that read a model file.
#include <CLI/CLI.hpp>

#include <optional>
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

/// --duration SECONDS of the commands that run a case (run, verify,
/// contributions, sensitivity): overrides the case's duration_s.
class DurationOption {
public:
    /// Adds --duration to cmd (the object must outlive the parse).
    void addTo(CLI::App& cmd);
    /// After parsing: nullopt when --duration was not given, else its value,
    /// checked by checkDurationOption (InputError naming --duration unless
    /// finite and in (0, kMaxDurationOptionS]).
    std::optional<double> get() const;

private:
    CLI::Option* option_ = nullptr;
    double value_ = 0;
};

/// Write text to a file atomically, or to stdout when path is "-".
void writeOutput(const std::string& path, const std::string& text);

}  // namespace boresight::cli
