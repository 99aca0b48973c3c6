#include "src/sim/telescope.hpp"

namespace boresight::sim {

TelescopeSystem::TelescopeSystem(std::shared_ptr<const model::ModelSpec> spec) : spec_(std::move(spec)) {
    model::BuildOptions bo;
    // Order of force elements and handlers as the runner always had it (sums
    // of forces are order-sensitive in the last bits): drive stage, torque
    // steps, time markers, wind loads, servo.
    bo.extensions.push_back([this](model::BuiltSystem& bs) {
        slot_ = std::make_unique<RunStateSlot>(bs.forces);
        SimTK::Force::Custom(bs.forces, new DriveForce(bs, *slot_));
        SimTK::Force::Custom(bs.forces, new ExternalTorques(bs.matter, *slot_));
        bs.system.addEventHandler(new TimeMarkers(*slot_));
        if (!bs.spec().aero.empty()) {
            const RunStateSlot* slot = slot_.get();
            SimTK::Force::Custom(bs.forces, new wind::AeroForce(bs, [slot](const SimTK::State& s) -> const wind::AeroInput* {
                                     const RunState& rs = slot->get(s);
                                     return rs.setup ? &rs.setup->aero : nullptr;
                                 }));
        }
        auto* servo = new ServoEventHandler(bs, *slot_);
        servo_ = servo;
        bs.system.addEventHandler(servo);
    });
    built_ = model::buildSystem(*spec_, bo);
    optics_ = pointing::resolveOptics(*built_);
}

const PointingModel& TelescopeSystem::pointingModel() const {
    std::call_once(pointingModelOnce_, [this] { pointingModel_ = calcPointingModel(*this); });
    return pointingModel_;
}

}  // namespace boresight::sim
