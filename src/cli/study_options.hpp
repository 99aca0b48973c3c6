#pragma once
// Options and output shared by the study front-ends of the campaign engine
// (`boresight wind sweep`, `boresight scan sweep`).
#include <CLI/CLI.hpp>

#include <string>

#include "src/campaign/studies.hpp"

namespace boresight::cli {

struct StudyArgs {
    campaign::StudyOptions options;
    std::string elevations;
    bool noPlots = false;
};

/// Adds MODEL (positional), --control, --out, --workers, --quiet, --prune,
/// --no-plots, --margins and --elevations (default `defaultElevations`).
void addStudyOptions(CLI::App& cmd, StudyArgs& a, const std::string& defaultElevations);

/// Fills options from the parsed flags (call first in the callback).
void resolveStudyArgs(StudyArgs& a);

/// Prints where the report is and sets the exit code from the campaign run.
void finishStudy(const campaign::StudyResult& r, const std::string& outDir);

}  // namespace boresight::cli
