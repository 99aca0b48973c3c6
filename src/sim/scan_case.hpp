#pragma once
// The `scan:` section of a case: trajectory within the model's axis limits,
// as the commanded axis positions, rates and accelerations of the run.
#include <memory>

#include "src/model/spec.hpp"
#include "src/scan/trajectory.hpp"
#include "src/sim/case_spec.hpp"
#include "src/sim/servo.hpp"

namespace boresight::sim {

/// Axis limits of a telescope model: rates from the joints' URDF <limit
/// velocity>, accelerations and jerks from bs:drive acceleration_limit and
/// jerk_limit, the elevation range from the elevation joint's limits.
scan::AxisLimits axisLimitsFromModel(const model::ModelSpec& spec);

struct ScanCase {
    std::shared_ptr<const scan::Trajectory> trajectory;
    bool feedforward = false;
    scan::ScanSpec spec;
};

/// Parse the case's scan section and build the trajectory about the case pose
/// (InputError if the model's axis limits forbid it at that elevation).
ScanCase makeScanCase(const CaseSpec& c, const model::ModelSpec& spec);

/// Commands of a scan: the trajectory, plus the case's command excitations.
CommandSource scanCommands(const ScanCase& scan, const CaseSpec& c);

}  // namespace boresight::sim
