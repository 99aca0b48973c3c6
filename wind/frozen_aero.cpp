#include "wind/frozen_aero.hpp"

#include <algorithm>

#include "src/common/error.hpp"

namespace boresight::wind {

using SimTK::Vec3;

FrozenAeroLoads::FrozenAeroLoads(const model::BuiltSystem& sys, const SimTK::State& s) {
    const model::ModelSpec& spec = sys.spec();
    auto groupOf = [&](const std::string& name, const Vec3& ref) {
        const auto it = std::find(groupNames_.begin(), groupNames_.end(), name);
        if (it != groupNames_.end()) return static_cast<int>(it - groupNames_.begin());
        groupNames_.push_back(name);
        groupRef_.push_back(ref);
        return static_cast<int>(groupNames_.size()) - 1;
    };
    for (const model::AeroSpec& a : spec.aero) {
        if (a.kind == model::AeroKind::Member) {
            const model::BeamLayout* beam = nullptr;
            for (const auto& b : sys.beams)
                if (b.beam == a.beam) beam = &b;
            if (!beam) throw InputError(spec.file, "line " + std::to_string(a.line), "unknown beam '" + a.beam + "'");
            const int first = static_cast<int>(stations_.size());
            int group = 0;
            for (std::size_t k = 0; k < beam->nodes.size(); ++k) {
                const SimTK::MobilizedBody& mb = sys.matter.getMobilizedBody(beam->nodes[k].body);
                const Vec3 p_GS = mb.findStationLocationInGround(s, beam->nodes[k].station);
                if (k == 0) group = groupOf(a.beam, p_GS);
                stations_.push_back({a.beam + "/node" + std::to_string(k), beam->nodes[k].body,
                                     beam->nodes[k].station, p_GS, false, 0.0, group});
            }
            for (std::size_t k = 0; k + 1 < beam->nodes.size(); ++k) {
                const int s0 = first + static_cast<int>(k), s1 = s0 + 1;
                segments_.push_back({&a, s0, s1, static_cast<int>(windPoints_.size())});
                windPoints_.push_back(0.5 * (stations_[s0].p_GS + stations_[s1].p_GS));
            }
            continue;
        }
        const SimTK::MobilizedBodyIndex body = sys.linkBodies.at(a.link);
        const SimTK::MobilizedBody& mb = sys.matter.getMobilizedBody(body);
        const SimTK::Transform X_GA = mb.getBodyTransform(s) * a.X_LA;
        const int n = static_cast<int>(std::count_if(links_.begin(), links_.end(), [&](const LinkElement& l) {
                          return stations_[l.station].body == body;
                      }) +
                      std::count_if(points_.begin(), points_.end(), [&](const PointElement& l) {
                          return stations_[l.station].body == body;
                      }));
        if (a.kind == model::AeroKind::Dish && !a.superelement.empty()) {
            OutputPointPanels op = resolveOutputPointPanels(sys, a);
            const model::SuperelementInfo& se = sys.superelements[op.superelement];
            const int group = groupOf(a.link, mb.getBodyOriginLocation(s));
            PointElement pe{&a, static_cast<int>(stations_.size()), X_GA.R(), static_cast<int>(windPoints_.size()),
                            std::move(op.panels)};
            for (std::size_t i = 0; i < op.outputs.size(); ++i) {
                const int k = op.outputs[i];
                const Vec3 p_BS = se.X_LF * se.realisation.outputPositions_F[static_cast<std::size_t>(k)];
                const Vec3 p_GS = mb.findStationLocationInGround(s, p_BS);
                Station st{a.link + "/aero" + std::to_string(n) + "/" + op.names[i], body, p_BS, p_GS, false, 0.0, group};
                st.superelement = static_cast<int>(op.superelement);
                st.output = k;
                stations_.push_back(st);
                windPoints_.push_back(p_GS);
            }
            points_.push_back(std::move(pe));
            continue;
        }
        LinkElement le{&a, static_cast<int>(stations_.size()), X_GA.R(), static_cast<int>(windPoints_.size()), {}, {}};
        double lever = 0;
        if (a.kind == model::AeroKind::Dish && a.rings * a.sectors > 1) {
            le.panels = makeDishPanels(a);
            for (const DishPanel& p : le.panels) {
                le.d_G.push_back(X_GA.R() * p.p_AP);
                windPoints_.push_back(X_GA.p() + le.d_G.back());
                lever = std::max(lever, le.d_G.back().norm());
            }
        } else {
            windPoints_.push_back(X_GA.p());
        }
        links_.push_back(std::move(le));
        stations_.push_back({a.link + "/aero" + std::to_string(n), body, a.X_LA.p(), X_GA.p(),
                             a.kind == model::AeroKind::Dish || a.kind == model::AeroKind::Bluff, lever,
                             groupOf(a.link, mb.getBodyOriginLocation(s))});
    }
}

template <class WindAt>
void FrozenAeroLoads::calc(const WindAt& windAt, const AeroSettings& settings, const Vec3* stationVelocity,
                           const Vec3* stationAngularVelocity, double* loads) const {
    std::fill(loads, loads + numLoads(), 0.0);
    const double rho = settings.airDensity;
    const bool relative = settings.relativeVelocity && stationVelocity;
    const bool rotating = settings.relativeVelocity && stationAngularVelocity;
    for (const LinkElement& e : links_) {
        if (!e.panels.empty()) {
            // The resultant about the station of the panel forces.
            Vec3 force(0), torque(0);
            for (std::size_t i = 0; i < e.panels.size(); ++i) {
                Vec3 v = windAt(e.windPoint + static_cast<int>(i));
                if (relative) v -= stationVelocity[e.station];
                if (rotating) v -= SimTK::cross(stationAngularVelocity[e.station], e.d_G[i]);
                const Vec3 f = calcDishPanelForce(*e.spec, e.panels[i], e.R_GA, v, rho);
                force += f;
                torque += SimTK::cross(e.d_G[i], f);
            }
            double* out = loads + 6 * e.station;
            for (int i = 0; i < 3; ++i) {
                out[i] += force[i];
                out[3 + i] += torque[i];
            }
            continue;
        }
        Vec3 v = windAt(e.windPoint);
        if (relative) v -= stationVelocity[e.station];
        Vec3 force, torque;
        calcElementLoad(*e.spec, e.R_GA, v, rho, force, torque);
        double* out = loads + 6 * e.station;
        for (int i = 0; i < 3; ++i) {
            out[i] += force[i];
            out[3 + i] += torque[i];
        }
    }
    for (const PointElement& e : points_) {
        // Each output point with its own wind and velocity (the station's: the
        // caller's velocity of the point includes its elastic part).
        for (std::size_t i = 0; i < e.panels.size(); ++i) {
            const int st = e.station + static_cast<int>(i);
            Vec3 v = windAt(e.windPoint + static_cast<int>(i));
            if (relative) v -= stationVelocity[st];
            const Vec3 f = calcDishPanelForce(*e.spec, e.panels[i], e.R_GA, v, rho);
            for (int c = 0; c < 3; ++c) loads[6 * st + c] += f[c];
        }
    }
    for (const Segment& g : segments_) {
        const Vec3& p0 = stations_[g.station0].p_GS;
        const Vec3& p1 = stations_[g.station1].p_GS;
        Vec3 v = windAt(g.windPoint);
        if (relative) v -= 0.5 * (stationVelocity[g.station0] + stationVelocity[g.station1]);
        const Vec3 f = calcMemberSegmentForce(*g.spec, p0, p1, v, rho);
        for (int i = 0; i < 3; ++i) {
            loads[6 * g.station0 + i] += 0.5 * f[i];
            loads[6 * g.station1 + i] += 0.5 * f[i];
        }
    }
}

void FrozenAeroLoads::calcGroupLoads(const double* loads, double* groupLoads) const {
    std::fill(groupLoads, groupLoads + 6 * groupNames_.size(), 0.0);
    for (std::size_t i = 0; i < stations_.size(); ++i) {
        const Station& st = stations_[i];
        const double* l = loads + 6 * i;
        const Vec3 f(l[0], l[1], l[2]);
        const Vec3 m = Vec3(l[3], l[4], l[5]) + SimTK::cross(st.p_GS - groupRef_[static_cast<std::size_t>(st.group)], f);
        double* out = groupLoads + 6 * st.group;
        for (int c = 0; c < 3; ++c) {
            out[c] += f[c];
            out[3 + c] += m[c];
        }
    }
}

void FrozenAeroLoads::calcLoads(const WindField& wind, double t, const AeroSettings& settings,
                                const Vec3* stationVelocity, double* loads, const Vec3* stationAngularVelocity) const {
    calc([&](int i) { return wind.velocity(windPoints_[static_cast<std::size_t>(i)], t); }, settings, stationVelocity,
         stationAngularVelocity, loads);
}

void FrozenAeroLoads::calcLoadsFromWind(const Vec3* windAtPoints, const AeroSettings& settings,
                                        const Vec3* stationVelocity, double* loads,
                                        const Vec3* stationAngularVelocity) const {
    calc([&](int i) { return windAtPoints[i]; }, settings, stationVelocity, stationAngularVelocity, loads);
}

void FrozenAeroLoads::calcMeanLoads(const WindField& wind, const AeroSettings& settings, const Vec3* stationVelocity,
                                    double* loads, const Vec3* stationAngularVelocity) const {
    calc([&](int i) { return wind.meanVelocity(windPoints_[static_cast<std::size_t>(i)]); }, settings,
         stationVelocity, stationAngularVelocity, loads);
}

}  // namespace boresight::wind
