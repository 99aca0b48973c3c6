#include "src/linear/modes_io.hpp"

#include <cstdio>
#include <sstream>

#include "src/common/units.hpp"

namespace boresight::linear {

nlohmann::json modesToJson(const ModalResult& r, const ModalOptions& opt, int count) {
    nlohmann::json j;
    j["azimuth_deg"] = units::radToDeg(opt.pose.azimuth);
    j["elevation_deg"] = units::radToDeg(opt.pose.elevation);
    j["drives"] = opt.drives == DriveCondition::Locked ? "locked" : "free";
    j["gravity"] = opt.gravity;
    j["holding_torque_nm"] = {{"az", r.equilibrium.holdingTorqueAz}, {"el", r.equilibrium.holdingTorqueEl}};
    j["degrees_of_freedom"] = r.activeDofs.size();
    nlohmann::json modes = nlohmann::json::array();
    const int n = static_cast<int>(r.modes.size());
    const int limit = count > 0 ? std::min(count, n) : n;
    for (int k = 0; k < limit; ++k) {
        const Mode& m = r.modes[k];
        nlohmann::json share = nlohmann::json::object();
        for (const auto& kv : m.energyShare)
            if (kv.second >= 1e-3) share[kv.first] = kv.second;
        modes.push_back({{"index", k + 1},
                         {"frequency_hz", m.frequencyHz},
                         {"damping_ratio", m.dampingRatio},
                         {"dominant_body", m.dominantPart},
                         {"label", m.label},
                         {"energy_share", share}});
        if (m.hasPointingGain)
            modes.back()["pointing_arcsec_per_mm"] = {{"xel", units::radToArcsec(m.pointingGainXel) * 1e-3},
                                                      {"el", units::radToArcsec(m.pointingGainEl) * 1e-3}};
    }
    j["modes"] = modes;
    return j;
}

void addShapesToJson(nlohmann::json& j, const model::BuiltSystem& sys, const ModalResult& r) {
    for (std::size_t k = 0; k < j["modes"].size() && k < r.modes.size(); ++k) {
        nlohmann::json shape = nlohmann::json::object();
        for (const auto& m : modeShapeMotions(sys, r.equilibrium.state, r.modes[k].shape)) {
            if (m.translation.norm() < 1e-3 && 10.0 * m.rotation.norm() < 1e-3) continue;
            shape[m.body] = {{"translation", {m.translation[0], m.translation[1], m.translation[2]}},
                             {"rotation", {m.rotation[0], m.rotation[1], m.rotation[2]}}};
        }
        j["modes"][k]["shape"] = shape;
    }
}

std::string modesTable(const ModalResult& r, int count) {
    std::ostringstream ss;
    char line[512];
    const int n = static_cast<int>(r.modes.size());
    const int limit = count > 0 ? std::min(count, n) : n;
    bool gains = false;
    for (int k = 0; k < limit; ++k) gains = gains || r.modes[k].hasPointingGain;
    if (gains)
        std::snprintf(line, sizeof line, "%4s  %10s  %7s  %-28s %6s  %9s %9s  %s\n", "#", "f [Hz]", "zeta %",
                      "dominant part", "share", "XEL \"/mm", "EL \"/mm", "motion");
    else
        std::snprintf(line, sizeof line, "%4s  %10s  %7s  %-28s %6s  %s\n", "#", "f [Hz]", "zeta %", "dominant part",
                      "share", "motion");
    ss << line;
    for (int k = 0; k < limit; ++k) {
        const Mode& m = r.modes[k];
        double share = 0;
        auto it = m.energyShare.find(m.dominantPart);
        if (it != m.energyShare.end()) share = it->second;
        if (gains)
            std::snprintf(line, sizeof line, "%4d  %10.4f  %7.3f  %-28s %5.1f%%  %9.4f %9.4f  %s\n", k + 1,
                          m.frequencyHz, 100 * m.dampingRatio, m.dominantPart.c_str(), 100 * share,
                          units::radToArcsec(m.pointingGainXel) * 1e-3, units::radToArcsec(m.pointingGainEl) * 1e-3,
                          m.label.c_str());
        else
            std::snprintf(line, sizeof line, "%4d  %10.4f  %7.3f  %-28s %5.1f%%  %s\n", k + 1, m.frequencyHz,
                          100 * m.dampingRatio, m.dominantPart.c_str(), 100 * share, m.label.c_str());
        ss << line;
    }
    return ss.str();
}

}  // namespace boresight::linear
