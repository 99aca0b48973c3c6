#pragma once
// Tables and plots from a campaign database: `boresight campaign report DIR
// --out DIR2`. What each table holds and how it is computed:
// docs/campaigns.md ("Report").
#include <optional>
#include <string>
#include <vector>

#include "src/campaign/table.hpp"

namespace boresight::campaign {

/// A tracking-stability allocation: dynamic PE allowed at a wind speed.
struct BudgetPoint {
    double speedMs = 0;
    double allocationArcsec = 0;
};

/// The allocations of the reference study (EL 20 deg): 0.30 / 2.0 / 5.5 arcsec at 3.5 / 9 / 15 m/s.
std::vector<BudgetPoint> defaultBudget();

/// Parse "3.5:0.30,9:2.0,15:5.5" (speed m/s : allocation arcsec); InputError naming `option`.
std::vector<BudgetPoint> parseBudget(const std::string& text, const std::string& option = "--budget");

struct ReportOptions {
    std::string campaignDir, outDir;
    std::optional<double> speedMs;            ///< wind speed of the per-elevation table; default: nearest to 9 m/s
    double budgetElevationDeg = 20;
    std::vector<BudgetPoint> budget = defaultBudget();
    bool margins = true;                      ///< compute PM/GM/bandwidth (linearised model per variant and elevation)
    bool plots = true;                        ///< PE against wind speed (needs gnuplot)
    /// A case of the campaign (its name or id) whose spectra plot (from its
    /// run directory) and per-mode contribution table (the case run again
    /// with the modal solver, src/sim/contributions.hpp) go into the report;
    /// empty: none. An unknown name is an InputError naming caseOption.
    std::string spectraCase;
    std::string caseOption = "--case";
    double contributionMinShare = 0.005;      ///< table rows: parts reaching this share (fraction); the rest summed
    /// Placed first in report.md (the wind and scan sweeps put their own
    /// tables and figures here): markdown, then tables written like the others.
    std::string leadMarkdown;
    std::vector<Table> leadTables;
};

struct ReportResult {
    std::vector<std::string> files;           ///< written, relative to outDir
    std::vector<std::string> notes;           ///< what was left out and why
    int cases = 0, done = 0, failed = 0, pending = 0;
};

/// Read DIR/campaign.sqlite (read-only; a running campaign can be reported)
/// and write report.md, results.csv, tables/<id>.{md,csv,tex} and
/// plots/*.{svg,png}. Tables for kinds of cases the campaign does not hold are
/// left out with a note. Throws InputError if DIR is not a campaign folder.
ReportResult writeReport(const ReportOptions& options);

}  // namespace boresight::campaign
