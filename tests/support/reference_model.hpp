#pragma once
// Test data shared by the simulation tests: the lumped reference model
// (models/atlast50-lumped: rigid BUS, the fast stand-in for mechanics tests) with its
// controller file, parsed once per test process, and the small
// Lissajous-daisy scan section of the mini-model scan cases.
#include "controllers/control_config.hpp"
#include "src/model/spec.hpp"

namespace boresight::testing {

struct ReferenceModel {
    model::ModelSpec spec;            // models/atlast50-lumped/atlast50-lumped.urdf
    control::ControlConfig control;   // models/atlast50-lumped/control.yaml
};

/// The lumped reference model and its controllers, loaded at the first call.
const ReferenceModel& referenceModel();

/// A `scan:` section (YAML, two-space indent, without `feedforward`): a
/// Lissajous-daisy of 0.5 x 1.0 deg, two repetitions, 0.5 deg/s and
/// 0.3 deg/s^2, small enough for the mini model's limits.
extern const char* const kSmallDaisyScan;

}  // namespace boresight::testing
