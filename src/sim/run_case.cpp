#include "src/sim/run_case.hpp"

namespace boresight::sim {

CaseRun runCase(const CaseSpec& c, const ProgressCallback& progress, const PrepareOptions& options) {
    PrepareOptions o = options;
    o.mode = PrepareMode::Run;
    CaseRun out;
    out.prepared = prepareCase(c, o);
    out.provenance = out.prepared.provenance;
    out.result = simulate(out.prepared, progress);
    return out;
}

}  // namespace boresight::sim
