#pragma once
// `boresight verify`: one case run with both solvers, compared quantity by
// quantity (docs/modal.md, "Verifying the modal solver").
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "src/sim/run_case.hpp"

namespace boresight::sim {

/// One compared value: quantity (pe, control, residual), axis (xel, el),
/// statistic (static, dynamic, peak); values in rad.
struct VerifyRow {
    std::string quantity, axis, statistic;
    double nonlinear = 0, modal = 0;
    double relative = 0;      // |modal - nonlinear| / |nonlinear| (inf if nonlinear is 0 and modal is not)
    bool checked = false;     // dynamic values are held to the tolerance
    bool pass = true;
};

struct VerifyReport {
    CaseRun nonlinear, modal;
    std::vector<VerifyRow> rows;
    double tolerance = 0.03;
    bool pass = true;         // both runs ok and every checked row within the tolerance
};

/// Run `c` with the nonlinear and the modal solver (options.solver is set for
/// each) and compare. InputError as prepareCase (the modal solver refuses
/// scans).
VerifyReport verifySolvers(const CaseSpec& c, double tolerance, const PrepareOptions& options = {},
                           const ProgressCallback& progress = {});

/// The table printed by `boresight verify` (arcsec).
std::string verifyTable(const VerifyReport& r);
nlohmann::json verifyJson(const VerifyReport& r);

}  // namespace boresight::sim
