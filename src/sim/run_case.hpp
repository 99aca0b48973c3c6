#pragma once
// Run a case end to end: prepareCase (model with the case's overrides,
// controller file, excitation modules, every check), simulation, provenance.
// Shared by `boresight run`, campaigns and the tour.
#include "src/sim/prepare.hpp"
#include "src/sim/run_output.hpp"
#include "src/sim/simulation.hpp"

namespace boresight::sim {

struct CaseRun {
    PreparedCase prepared;
    RunResult result;
    Provenance provenance;
};

/// prepareCase (Run mode) + simulate. `options.cache` (optional) supplies the
/// model, controller file and built system when they were used before.
CaseRun runCase(const CaseSpec& c, const ProgressCallback& progress = {}, const PrepareOptions& options = {});

}  // namespace boresight::sim
