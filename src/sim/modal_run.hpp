#pragma once
// The modal solver: a prepared tracking case run on the linear modal model of
// its structure (docs/modal.md, "The modal solver").
//
// One-off: the static equilibrium at the case's start pose (as the nonlinear
// run starts: gravity, the drives holding the commanded encoder angles, the
// run's forces at t = 0), the structure linearised there (M, D, K by finite
// differences), the aerodynamic damping of the mean wind linearised and added
// to D, the modes below the cut-off kept with the static correction of the
// rest, and every mode with the drive stage (lag, fractional delay)
// discretised exactly at the controller period. Then per control period: the
// same controllers, the wind loads on the frozen geometry held over the
// period, the same recorder and statistics as the nonlinear runner.
#include "src/linear/driven_modal.hpp"
#include "src/linear/modal_plant.hpp"
#include "src/sim/prepare.hpp"
#include "src/sim/simulation.hpp"

namespace boresight::sim {

struct Contributions;

/// Run a prepared case (spec.solver may be anything) with the modal solver.
/// InputError for a scan (prepareCase refuses those already) or a model
/// without both drives; numerical failures come back as a diverged result.
/// With `contributions`, also the per-mode decomposition of the variance of
/// the statistics channels over the statistics window (contributions.hpp;
/// left with no parts if the run diverges).
RunResult simulateModal(const PreparedCase& p, const ProgressCallback& progress = {},
                        Contributions* contributions = nullptr);

}  // namespace boresight::sim
