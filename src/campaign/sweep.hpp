#pragma once
// Sweep files: a base case plus the axes to vary, expanded into a list of
// concrete run cases with stable ids and readable names (docs/campaigns.md).
//
// Expansion is pure data: no model is loaded. Each expanded case carries the
// YAML text of a complete case file, parsed exactly like `boresight run` parses
// a case (sim::parseCase) when it is validated or run.
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "src/common/yaml_json.hpp"  // canonicalJson
#include "src/common/yaml_util.hpp"
#include "src/sim/case_spec.hpp"

namespace boresight::campaign {

/// One expanded case of a sweep.
struct SweepCase {
    std::size_t seq = 0;            ///< position in the expansion (0-based), for display order
    std::string id;                 ///< 12 hex digits of SHA-256 of the canonical case (see caseId)
    std::string name;               ///< readable name, file-name safe ([A-Za-z0-9._+-])
    std::string group;              ///< sub-sweep name (`sweeps[i].name`), or the campaign name
    nlohmann::json parameters;      ///< {axis key: value}: the values this case was given by the axes
    nlohmann::json caseJson;        ///< the complete case, canonical JSON (numbers typed, keys sorted)
    std::string caseYaml;           ///< the complete case as YAML text (what the runner parses)
    double durationS = 0;           ///< simulated seconds: duration_s; if absent 10, or for scan cases the
                                    ///< scan's duration (0 until resolveScanDurations)
};

/// A parsed and expanded sweep file.
struct Sweep {
    std::string file;               ///< sweep file path as given ("" for text sweeps)
    std::string dir;                ///< folder every relative path of the cases is resolved against
    std::string name;               ///< campaign name (`campaign:`; default the file stem)
    std::string description;
    std::string text;               ///< the sweep file as read
    std::string sha256;             ///< of `text`
    std::optional<double> statedRealTimeFactor;  ///< `estimate.real_time_factor`
    std::vector<SweepCase> cases;   ///< in expansion order
};

/// Read, validate and expand a sweep file. Throws InputError naming the file,
/// key path and line for: unknown top-level or axis keys, unknown case key
/// paths, empty axes, bad ranges (zero step, wrong sign, more than 100000
/// values), duplicate values in an axis, zip groups of unequal length,
/// unknown placeholders in `case_name`, and identical expanded cases.
Sweep loadSweep(const std::string& path);

/// Same from text; `label` stands in for the file name in messages and `dir`
/// is the folder relative paths are resolved against.
Sweep parseSweep(const std::string& text, const std::string& label, const std::string& dir);

/// The case of `c` as a validated CaseSpec, parsed like a case file. The
/// YAML label of the case is `<sweep file>#<id>` (relative paths inside the
/// case resolve against the sweep folder). Throws InputError for invalid
/// parameters (e.g. an elevation out of range).
sim::CaseSpec makeCaseSpec(const Sweep& sweep, const SweepCase& c);

/// Parse a case from its YAML text (used by workers): label as above.
sim::CaseSpec parseCaseText(const std::string& caseYaml, const std::string& label, const std::string& dir);

/// `<sweep file>#<id>`: the label under which a case's YAML is parsed.
std::string caseLabel(const Sweep& sweep, const SweepCase& c);

/// Stable id of a case: the first 12 hex digits of the SHA-256 of the
/// canonical JSON of the case without its name, with `model` and `control`
/// replaced by the SHA-256 of the files they name (so the id does not depend
/// on where the files are, only on their content; a missing file is hashed by
/// its path). Key order and number spelling do not change the id.
std::string caseId(const nlohmann::json& caseJson, const std::string& dir);

/// Checks cases exactly as `boresight run` does before running them, without
/// simulating: the case keys and values (sim::parseCase), then the compile
/// step sim::prepareCase in Check mode (model with overrides, controller file,
/// pose, scan trajectory and duration, wind section - a synthetic series is
/// built for 1 s only -, output rate, statistics window). Models, controller
/// files and built systems are kept for the checker's lifetime.
class CaseChecker {
public:
    CaseChecker();
    ~CaseChecker();
    /// "" if the case is valid, else the InputError message (file, key,
    /// reason). For a scan case without duration_s, *durationS (if given)
    /// gets the scan's duration.
    std::string check(const Sweep& sweep, const SweepCase& c, double* durationS = nullptr);

private:
    struct Cache;
    std::unique_ptr<Cache> cache_;
};

/// CaseChecker::check of one case.
std::string validateCase(const Sweep& sweep, const SweepCase& c);

/// validateCase for every case, in order (one checker: models parsed once).
std::vector<std::string> validateCases(const Sweep& sweep);

/// Scan cases without duration_s run for the scan's duration: fill their
/// SweepCase::durationS (0 after expansion) by building their trajectories,
/// for estimates and shard balancing. Cases that fail the check keep 0.
void resolveScanDurations(Sweep& sweep);

/// Value of a dotted key path in a case ("pose.elevation_deg"), or null.
nlohmann::json findKeyPath(const nlohmann::json& caseJson, const std::string& path);

/// `campaign --solver`: set the solver key of every expanded case (ids and
/// YAML follow), and record it in the sweep's text. InputError naming
/// --solver for an unknown solver, or if two cases become the same.
void setCaseSolver(Sweep& sweep, const std::string& solver);

}  // namespace boresight::campaign
