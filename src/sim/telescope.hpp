#pragma once
// The built telescope: a model's Simbody system with the run machinery
// (drive stage, servo handler, torque steps, time markers, wind loads) and its
// optics, built once per model and override set and then immutable. Any
// number of runs use it, one after another or at once, each with its own
// States (see servo.hpp: all per-run data lives in the State).
#include <memory>
#include <mutex>

#include "src/model/builder.hpp"
#include "src/pointing/optics.hpp"
#include "src/sim/pointing_model.hpp"
#include "src/sim/servo.hpp"

namespace boresight::sim {

class TelescopeSystem {
public:
    /// Build the system of `spec` (InputError for a model the runner cannot
    /// drive: no az/el drive, no optics).
    explicit TelescopeSystem(std::shared_ptr<const model::ModelSpec> spec);
    TelescopeSystem(const TelescopeSystem&) = delete;
    TelescopeSystem& operator=(const TelescopeSystem&) = delete;

    const model::ModelSpec& spec() const { return *spec_; }
    const model::BuiltSystem& built() const { return *built_; }
    const pointing::Optics& optics() const { return optics_; }
    const RunStateSlot& runState() const { return *slot_; }
    const ServoEventHandler& servo() const { return *servo_; }
    /// The pointing model (pointing_model.hpp), computed at the first call
    /// (equilibria at the elevation nodes; thread-safe) and kept. RunError if
    /// an equilibrium is not found (the next call tries again).
    const PointingModel& pointingModel() const;

private:
    std::shared_ptr<const model::ModelSpec> spec_;
    std::unique_ptr<RunStateSlot> slot_;
    std::unique_ptr<model::BuiltSystem> built_;
    const ServoEventHandler* servo_ = nullptr;  // owned by the Simbody system
    pointing::Optics optics_;
    mutable std::once_flag pointingModelOnce_;
    mutable PointingModel pointingModel_;
};

}  // namespace boresight::sim
