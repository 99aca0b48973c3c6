#include "wind/frozen_aero.hpp"

#include <algorithm>

#include "src/common/error.hpp"

namespace boresight::wind {

using SimTK::Vec3;

FrozenAeroLoads::FrozenAeroLoads(const model::BuiltSystem& sys, const SimTK::State& s) {
    const model::ModelSpec& spec = sys.spec();
    for (const model::AeroSpec& a : spec.aero) {
        if (a.kind == model::AeroKind::Member) {
            const model::BeamLayout* beam = nullptr;
            for (const auto& b : sys.beams)
                if (b.beam == a.beam) beam = &b;
            if (!beam) throw InputError(spec.file, "line " + std::to_string(a.line), "unknown beam '" + a.beam + "'");
            const int first = static_cast<int>(stations_.size());
            for (std::size_t k = 0; k < beam->nodes.size(); ++k) {
                const SimTK::MobilizedBody& mb = sys.matter.getMobilizedBody(beam->nodes[k].body);
                stations_.push_back({a.beam + "/node" + std::to_string(k), beam->nodes[k].body,
                                     beam->nodes[k].station, mb.findStationLocationInGround(s, beam->nodes[k].station)});
            }
            for (std::size_t k = 0; k + 1 < beam->nodes.size(); ++k)
                segments_.push_back({&a, first + static_cast<int>(k), first + static_cast<int>(k) + 1});
            continue;
        }
        const SimTK::MobilizedBodyIndex body = sys.linkBodies.at(a.link);
        const SimTK::MobilizedBody& mb = sys.matter.getMobilizedBody(body);
        const SimTK::Transform X_GA = mb.getBodyTransform(s) * a.X_LA;
        const int n = static_cast<int>(std::count_if(links_.begin(), links_.end(), [&](const LinkElement& l) {
            return stations_[l.station].body == body;
        }));
        links_.push_back({&a, static_cast<int>(stations_.size()), X_GA.R()});
        stations_.push_back({a.link + "/aero" + std::to_string(n), body, a.X_LA.p(), X_GA.p()});
    }
}

template <class WindAt>
void FrozenAeroLoads::calc(const WindAt& windAt, const AeroSettings& settings, const Vec3* stationVelocity,
                           double* loads) const {
    std::fill(loads, loads + numLoads(), 0.0);
    const double rho = settings.airDensity;
    const bool relative = settings.relativeVelocity && stationVelocity;
    for (const LinkElement& e : links_) {
        const Station& st = stations_[e.station];
        Vec3 v = windAt(st.p_GS);
        if (relative) v -= stationVelocity[e.station];
        Vec3 force, torque;
        calcElementLoad(*e.spec, e.R_GA, v, rho, force, torque);
        double* out = loads + 6 * e.station;
        for (int i = 0; i < 3; ++i) {
            out[i] += force[i];
            out[3 + i] += torque[i];
        }
    }
    for (const Segment& g : segments_) {
        const Vec3& p0 = stations_[g.station0].p_GS;
        const Vec3& p1 = stations_[g.station1].p_GS;
        Vec3 v = windAt(0.5 * (p0 + p1));
        if (relative) v -= 0.5 * (stationVelocity[g.station0] + stationVelocity[g.station1]);
        const Vec3 f = calcMemberSegmentForce(*g.spec, p0, p1, v, rho);
        for (int i = 0; i < 3; ++i) {
            loads[6 * g.station0 + i] += 0.5 * f[i];
            loads[6 * g.station1 + i] += 0.5 * f[i];
        }
    }
}

void FrozenAeroLoads::calcLoads(const WindField& wind, double t, const AeroSettings& settings,
                                const Vec3* stationVelocity, double* loads) const {
    calc([&](const Vec3& p) { return wind.velocity(p, t); }, settings, stationVelocity, loads);
}

void FrozenAeroLoads::calcMeanLoads(const WindField& wind, const AeroSettings& settings, const Vec3* stationVelocity,
                                    double* loads) const {
    calc([&](const Vec3& p) { return wind.meanVelocity(p); }, settings, stationVelocity, loads);
}

}  // namespace boresight::wind
