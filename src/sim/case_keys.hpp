#pragma once
// The case-file key schema: every key a case file (docs/case-format.md) may
// have, in one table. sim::parseCase rejects keys outside it, and a sweep's
// axis key paths (src/campaign/sweep.cpp) are checked against it, so that a
// key added to the case format is added here once.
#include <string>
#include <vector>

namespace boresight::sim {

/// What a case key holds.
enum class CaseKeyKind {
    Value,    ///< a scalar or a list of scalars (name, model, duration_s, overrides, ...)
    Section,  ///< a mapping with the fixed keys of CaseKey::keys (pose, output, integrator)
    Entries,  ///< a list of mappings, addressed by index (excitation: keys per type in excitationKeys())
    Open      ///< a mapping whose keys belong to another module and are checked there (wind, scan)
};

struct CaseKey {
    std::string name;
    CaseKeyKind kind = CaseKeyKind::Value;
    std::vector<std::string> keys;  ///< Section: its keys, in documentation order
};

/// The top-level keys of a case file, in documentation order.
const std::vector<CaseKey>& caseKeys();
/// The top-level key `name`, or nullptr.
const CaseKey* findCaseKey(const std::string& name);
/// Names of the top-level keys, in order.
std::vector<std::string> caseKeyNames();
/// Keys of a Section key (pose, output, integrator); empty for others.
std::vector<std::string> caseSectionKeys(const std::string& section);

/// Keys of one excitation entry type.
struct ExcitationKeys {
    std::string type;               ///< value of the entry's `type` key
    std::vector<std::string> keys;  ///< allowed keys of the entry (type included)
};
/// Every excitation type with its keys: command_sine, command_step, torque_step.
const std::vector<ExcitationKeys>& excitationKeys();
/// Keys of excitation type `type`; empty for an unknown type.
std::vector<std::string> excitationKeysOf(const std::string& type);
/// Union of the keys of every excitation type, in first-seen order.
std::vector<std::string> allExcitationKeys();

}  // namespace boresight::sim
