#pragma once
// What a worker reports for one case: produced by the worker side
// (worker.hpp: executeCase, WorkerProcess; the MPI relay) and consumed by the
// coordinator, which records it in the results database (database.hpp). A
// header of its own so that the worker does not depend on the database.
#include <nlohmann/json.hpp>

#include <string>

namespace boresight::campaign {

/// What a worker reports for one case.
struct CaseResult {
    std::string runStatus;          ///< ok | diverged | failed | input-error | invalid | crashed | timeout | error
    std::string error;              ///< "" when ok
    std::string runDir;             ///< relative to the campaign folder ("" if none was written)
    std::string worker, host;       ///< who ran it
    std::string finishedUtc;
    double elapsedS = 0;            ///< wall seconds of the whole case in the worker (parse, build, run, write)
    nlohmann::json summary;         ///< summary.json content (null if the case never ran)
};

}  // namespace boresight::campaign
