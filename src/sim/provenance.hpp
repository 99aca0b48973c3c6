#pragma once
// Where a run's inputs came from: files and their SHA-256, program version,
// start time and host (written to case.resolved.yaml and summary.json).
#include <string>

#include "src/sim/case_spec.hpp"

namespace boresight::sim {

struct Provenance {
    std::string modelFile, modelSha256, controlFile, controlSha256;
    std::string version, gitCommit, startedUtc, host;
};

/// Hash the case's model and controller files and note version, time, host.
Provenance collectProvenance(const CaseSpec& c);

}  // namespace boresight::sim
