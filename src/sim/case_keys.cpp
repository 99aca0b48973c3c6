#include "src/sim/case_keys.hpp"

#include <algorithm>

namespace boresight::sim {

const std::vector<CaseKey>& caseKeys() {
    static const std::vector<CaseKey> keys = {
        {"name", CaseKeyKind::Value, {}},
        {"model", CaseKeyKind::Value, {}},
        {"control", CaseKeyKind::Value, {}},
        {"overrides", CaseKeyKind::Value, {}},
        {"control_overrides", CaseKeyKind::Value, {}},
        {"type", CaseKeyKind::Value, {}},
        {"pose", CaseKeyKind::Section, {"azimuth_deg", "elevation_deg"}},
        {"duration_s", CaseKeyKind::Value, {}},
        {"settling_s", CaseKeyKind::Value, {}},
        {"output", CaseKeyKind::Section, {"rate_hz", "frames_hz", "aero_channels"}},
        {"integrator", CaseKeyKind::Section, {"method", "accuracy", "max_step_s"}},
        {"solver", CaseKeyKind::Value, {}},
        {"modal", CaseKeyKind::Section, {"cutoff_hz"}},
        {"seed", CaseKeyKind::Value, {}},
        {"excitation", CaseKeyKind::Entries, {}},
        {"wind", CaseKeyKind::Open, {}},
        {"scan", CaseKeyKind::Open, {}},
    };
    return keys;
}

const CaseKey* findCaseKey(const std::string& name) {
    for (const CaseKey& k : caseKeys())
        if (k.name == name) return &k;
    return nullptr;
}

std::vector<std::string> caseKeyNames() {
    std::vector<std::string> out;
    for (const CaseKey& k : caseKeys()) out.push_back(k.name);
    return out;
}

std::vector<std::string> caseSectionKeys(const std::string& section) {
    const CaseKey* k = findCaseKey(section);
    return k && k->kind == CaseKeyKind::Section ? k->keys : std::vector<std::string>{};
}

const std::vector<ExcitationKeys>& excitationKeys() {
    static const std::vector<ExcitationKeys> keys = {
        {"command_sine", {"type", "axis", "amplitude_arcsec", "frequency_hz", "start_s"}},
        {"command_step", {"type", "axis", "amplitude_arcsec", "time_s"}},
        {"torque_step", {"type", "link", "axis", "torque_nm", "time_s"}},
    };
    return keys;
}

std::vector<std::string> excitationKeysOf(const std::string& type) {
    for (const ExcitationKeys& e : excitationKeys())
        if (e.type == type) return e.keys;
    return {};
}

std::vector<std::string> allExcitationKeys() {
    std::vector<std::string> out;
    for (const ExcitationKeys& e : excitationKeys())
        for (const std::string& k : e.keys)
            if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
    return out;
}

}  // namespace boresight::sim
