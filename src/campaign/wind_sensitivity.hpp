#pragma once
// `boresight sensitivity CASE --wind-sweep`: the sensitivity of the
// tracking-stability budget value instead of one case (docs/case-format.md,
// "Sensitivity of the budget value"). The case (tracking, with a wind
// section) is run at the budget elevation over the budget wind speeds and
// the angles of attack - the cases of `boresight wind sweep` at that
// elevation -, as it is and with each parameter scaled down and up, all in
// one campaign; per speed, the budget quantity is aggregated over the angles
// of attack as the budget table does (mean and worst of the dynamic PE
// XEL+EL = sqrt(XEL^2 + EL^2)) and its elasticity reported, with the
// per-channel elasticities of the angle-mean dynamic values.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "src/campaign/studies.hpp"
#include "src/sim/sensitivity.hpp"

namespace boresight::campaign {

struct WindSensitivityOptions {
    double elevationDeg = 20;                                // the budget elevation (BRIEF.md)
    std::vector<double> speedsMs = {3.5, 9, 15};             // the budget speeds
    std::vector<double> anglesDeg = {0, 45, 90, 135, 180};   // as `boresight wind sweep`
};

/// The budget quantity of one speed over the angles of attack.
struct BudgetValue {
    double mean = 0, worst = 0;   // of the dynamic PE XEL+EL over the angles, rad
};

struct WindSensitivitySpeed {
    double speedMs = 0;
    BudgetValue base;
    std::vector<BudgetValue> down, up;               // per parameter (SensitivityOptions order)
    std::vector<double> meanElasticity, worstElasticity;   // per parameter (NaN: a value is 0)
    /// Per-channel elasticities of the angle-mean dynamic values (rows ranked
    /// as a single-case sensitivity; equal to it with one angle).
    sim::SensitivityResult channels;
};

struct WindSensitivityResult {
    std::string caseName;
    sim::Solver solver = sim::Solver::Modal;
    double step = 0.1;
    WindSensitivityOptions wind;
    std::vector<std::string> params;
    std::vector<WindSensitivitySpeed> speeds;        // in WindSensitivityOptions order
    /// Parameter indices ranked by the largest |mean elasticity| over the speeds.
    std::vector<std::size_t> ranking() const;
};

/// The sweep: base = the case file; axes pose.elevation_deg [elevation],
/// wind.speed_ms, wind.angle_of_attack_deg; the explicit cases of
/// sensitivitySweepText as the last dimension. InputError naming
/// --wind-sweep for a case without wind or not a tracking case, and naming
/// --speeds / --angles / --budget-elevation for bad lists.
std::string windSensitivitySweepText(const sim::CaseSpec& c, const sim::SensitivityOptions& o,
                                     const WindSensitivityOptions& w);

/// Per speed, angle and run of sim::sensitivityVariants (in that order), the
/// dynamic values (rad, per statistics channel) -> the result.
WindSensitivityResult assembleWindSensitivity(
    const std::string& caseName, const sim::SensitivityOptions& o, const WindSensitivityOptions& w,
    const std::vector<std::vector<std::vector<std::array<double, sim::kSpectrumChannels>>>>& values);

struct WindSensitivityStudyResult {
    int exitCode = 0;
    std::string campaignDir;
    std::optional<WindSensitivityResult> result;
};

/// The sweep run as a campaign into OUT/campaign, as runSensitivityStudy.
WindSensitivityStudyResult runWindSensitivityStudy(const sim::CaseSpec& c, const sim::SensitivityOptions& o,
                                                   const WindSensitivityOptions& w, const StudyOptions& s);

nlohmann::json windSensitivityJson(const WindSensitivityResult& r);
std::string windSensitivityMarkdown(const WindSensitivityResult& r);

}  // namespace boresight::campaign
