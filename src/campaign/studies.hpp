#pragma once
// The standard studies as front-ends of the campaign engine:
//   boresight wind sweep MODEL ...   wind-loaded tracking over elevation x speed x angle of attack
//   boresight scan sweep MODEL ...   the Lissajous-daisy scan over elevation, feedforward off and on
//   boresight sensitivity CASE ...   the case as it is and with each parameter scaled down and up
// Each builds a sweep (the text of a sweep file, docs/campaigns.md), runs it
// with runCampaign into OUT/campaign (resumable like any campaign) and writes
// the campaign report plus the study's own tables and plots into OUT.
// Outputs and definitions: docs/campaigns.md ("Wind and scan sweeps").
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "src/campaign/database.hpp"
#include "src/campaign/report.hpp"
#include "src/campaign/sweep.hpp"
#include "src/campaign/table.hpp"
#include "src/sim/case_spec.hpp"
#include "src/sim/sensitivity.hpp"

namespace boresight::campaign {

/// What every study takes besides its axes.
struct StudyOptions {
    std::string modelPath;          ///< URDF of the telescope
    std::string controlPath;        ///< controller file; "" = the model's default (control.yaml next to it)
    std::string outDir;             ///< OUT: OUT/campaign is the campaign folder, the report goes to OUT
    int workers = 0;                ///< 0 = the cores
    bool quiet = false;
    bool prune = false;             ///< allow replacing the cases of an earlier, different sweep in OUT/campaign
    bool plots = true;
    bool margins = false;           ///< add the control-characteristics table (linearised model per elevation)
    std::string solver;             ///< --solver: "" (the case default, nonlinear), "nonlinear" or "modal"
};

struct WindSweepOptions {
    std::vector<double> elevationsDeg = {20, 60, 90};
    std::vector<double> speedsMs = {3.5, 9, 15};
    std::vector<double> anglesDeg = {0, 45, 90, 135, 180};
    double durationS = 1000;        ///< per case: the length of a wind block
    double settlingS = 20;
    double azimuthDeg = 0;
    std::string spectrum = "kaimal";
    long long seed = 1;
    /// The wind-model keys written into every case (docs/case-format.md,
    /// "Wind"); unset: the key is left out and the case default applies.
    std::optional<std::string> field;            ///< --field: `field`, series or coherent
    std::optional<std::string> profile;          ///< --profile: `profile`, power or log
    std::optional<double> roughnessLengthM;      ///< --roughness-length: `roughness_length_m`, m
    std::optional<std::string> lengthScaleLaw;   ///< --length-scale-law: `length_scale_law`, iec or en1991
    std::optional<bool> shearFluctuations;       ///< --shear-fluctuations: `shear_fluctuations` (field: series only)
    std::vector<BudgetPoint> budget = defaultBudget();
    /// Elevation of the budget comparison: default 20 deg (the allocations of
    /// BRIEF.md; without cases there the report says the table is left out);
    /// a given value must be one of the elevations.
    std::optional<double> budgetElevationDeg;
};

struct ScanSweepOptions {
    std::vector<double> elevationsDeg = {20, 30, 45};
    std::optional<double> durationS;  ///< default: the whole pattern (ramps included)
    double settlingS = 7;             ///< statistics start after the ramp-in (6.56 s for the default pattern)
    double azimuthDeg = 0;
    double plotElevationDeg = 20;     ///< the time plot is made at the simulated elevation nearest this
};

/// The sweep file text of a study (model and control paths made absolute).
/// Throws InputError naming `option` for empty lists, duplicates, or values
/// out of range; for the wind sweep also for a wind-model value that is not
/// one of the key's values or out of its range, and for a combination the
/// case would refuse (--shear-fluctuations with --field coherent; a
/// roughness length the case's defaults cannot take).
std::string windSweepText(const StudyOptions& s, const WindSweepOptions& w);
std::string scanSweepText(const StudyOptions& s, const ScanSweepOptions& o);

/// The scan decomposition in the layout of the reference analysis: a row per
/// quantity (total, control, residual) x axis (XEL, EL) x feedforward, a column
/// per elevation; dynamic PE in arcsec. From the done scan cases of `rows`.
Table scanLayoutTable(const std::vector<CaseRow>& rows);
/// What feedforward gains per axis and elevation: control contribution and
/// total without and with it, and their ratio (off / on).
Table feedforwardGainTable(const std::vector<CaseRow>& rows);

struct StudyResult {
    int exitCode = 0;               ///< of the campaign run: 0 all done, 1 some failed, 130 interrupted
    std::vector<std::string> files; ///< written into OUT (relative)
    std::vector<std::string> notes;
};

StudyResult runWindSweep(const StudyOptions& s, const WindSweepOptions& w);
StudyResult runScanSweep(const StudyOptions& s, const ScanSweepOptions& o);

/// The sweep of `boresight sensitivity`: base = the case file (its relative
/// paths resolved from its folder), one explicit case per run of
/// sim::sensitivityVariants, in that order, labelled base, pN-down, pN-up:
/// `overrides` appends the scaling PATH*=FACTOR, `solver` and (--duration)
/// `duration_s` are set on each. InputError as sim::sensitivityVariants.
std::string sensitivitySweepText(const sim::CaseSpec& c, const sim::SensitivityOptions& o);

struct SensitivityStudyResult {
    int exitCode = 0;                              ///< of the campaign run (130: interrupted, no result)
    std::string campaignDir;                       ///< OUT/campaign
    std::optional<sim::SensitivityResult> result;  ///< when every run is done
};

/// `boresight sensitivity` as a campaign: the sweep above run with
/// runCampaign into OUT/campaign (s.workers processes; a rerun resumes,
/// skipping the done runs), every case checked first (a path that matches
/// nothing: InputError naming it, before any run); the elasticities
/// assembled from the results database by sim::assembleSensitivity, as the
/// serial sim::calcSensitivity does from its runs. RunError if a run failed
/// (diverged) after its attempts. Nothing is written into OUT but the
/// campaign folder.
SensitivityStudyResult runSensitivityStudy(const sim::CaseSpec& c, const sim::SensitivityOptions& o,
                                           const StudyOptions& s);

/// A study whose results are the dynamic values of its cases (the
/// sensitivities): the sweep text parsed (relative paths against
/// `caseDir`), every case checked before any runs, run into OUT/campaign
/// (resumable; runs of an earlier study of other cases stay unused unless
/// --prune), then per case in expansion order its six dynamic values
/// (rad, sim::spectrumChannelNames order). RunError naming `what(k)` for a
/// case that is not done after its attempts; no values when interrupted.
struct StudyValues {
    int exitCode = 0;
    std::string campaignDir;
    std::optional<std::vector<std::array<double, sim::kSpectrumChannels>>> values;
    std::vector<SweepCase> cases;   ///< the expanded cases, in the order of values
};
StudyValues runStudyValues(const std::string& sweepText, const std::string& caseDir, const StudyOptions& s,
                           const std::function<std::string(std::size_t)>& what);

/// "true" / "false" -> the bool; InputError naming `option` for anything else.
bool parseBoolOption(const std::string& text, const std::string& option);

/// "20,60,90" -> {20, 60, 90}; InputError naming `option` for anything else.
std::vector<double> parseNumberList(const std::string& text, const std::string& option);

}  // namespace boresight::campaign
