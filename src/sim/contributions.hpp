#pragma once
// Per-mode contributions to the pointing error (docs/modal.md, "Per-mode
// contributions"). With the modal solver every output is a sum over the
// retained modes plus the static correction of the truncated ones plus what
// the command adds:
//
//   PE(t) - y0 = sum_i (c_i eta_i + c'_i eta_i') + D u(t) + J (cmd(t) - pose)
//
// so the variance of PE over the statistics window splits exactly into one
// share per part: share_j = cov(PE_j, PE) / var(PE) (sum over j = 1: each
// part's own variance plus half of its cross terms with every other part).
// own_j = var(PE_j) / var(PE) is reported too; 1 - sum_j own_j is the size
// of the cross terms (positive: parts that add up, negative: that cancel).
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "src/sim/simulation.hpp"
#include "src/sim/spectra.hpp"

namespace boresight::sim {

/// Running sums over the samples of the statistics window of `parts`
/// contributions to each of the kSpectrumChannels channels and the channels'
/// totals. Shifted sums (about the first sample) keep the static offsets out
/// of the cancellation. Allocates only at construction.
class ContributionAccumulator {
public:
    explicit ContributionAccumulator(int parts = 0);
    int parts() const { return parts_; }
    /// One sample: part p's contribution to channel c at contribution[p * kSpectrumChannels + c],
    /// the channel totals at total[c].
    void add(const double* contribution, const double* total);
    long samples() const { return n_; }
    /// Variance (about the window mean) of channel c's total.
    double variance(int c) const;
    /// cov(part p, total) / var(total) of channel c (NaN if var = 0).
    double share(int p, int c) const;
    /// var(part p) / var(total) of channel c (NaN if var = 0).
    double ownShare(int p, int c) const;

private:
    int parts_ = 0;
    long n_ = 0;
    std::vector<double> k_, s_, ss_, st_;   // per part and channel: shift, sum, sum of squares, sum with total
    std::array<double, kSpectrumChannels> kt_{}, t_{}, tt_{};
};

enum class PartKind {
    Mode,              // an elastic mode of the structure with the drives free
    Axis,              // a rigid-body axis mode (or one below kAxisModeHz): the rotation the servo controls
    StaticCorrection,  // the quasi-static response of the truncated modes (above the cut-off)
    Command            // the command's own change (scans, command excitations); constant for a held pose
};
const char* partKindName(PartKind k);

/// Modes below this frequency are axis (servo) modes: the elevation axis of
/// the reference model has a gravity stiffness of ~1e-3 Hz, not a structural mode.
inline constexpr double kAxisModeHz = 0.05;

struct ContributionPart {
    PartKind kind = PartKind::Mode;
    int mode = -1;                   // index among the retained modes (Mode, Axis)
    double frequencyHz = 0;          // undamped, drives free (Mode, Axis)
    double dampingRatio = 0;
    std::string dominantPart, motion;   // from the mode shape's kinetic energy
    std::array<double, kSpectrumChannels> share{}, ownShare{};
};

struct Contributions {
    std::array<double, kSpectrumChannels> variance{};   // rad^2, of the samples in the window
    std::vector<ContributionPart> parts;                 // retained modes in ascending frequency, then the rest
    std::array<double, kSpectrumChannels> sumOwnShares{};   // sum_j own_j; 1 - it = the cross terms
    long samples = 0;
};

/// contributions.json: the case, the run's statistics window and dynamic PE,
/// the rule, every part with its share and own share per channel (fractions).
nlohmann::json contributionsJson(const std::string& caseName, const RunResult& run, const Contributions& k);

/// One row of the contributions table: a part, the small modes summed, or the sums.
struct ContributionRow {
    enum class Kind { Part, OtherModes, Sum } kind = Kind::Part;
    std::string name;                 // "mode 3", "axis mode 1", "static correction", "command", "12 other modes", "sum"
    bool mode = false;                // a mode (Mode, Axis): frequency, damping and motion apply
    double frequencyHz = 0, dampingRatio = 0;
    std::string motion;               // dominant part and motion
    /// Fractions: share XEL, share EL, own XEL, own EL (NaN if var(PE) = 0).
    std::array<double, 4> value{};
};

/// The rows of the table: parts whose share or own share of XEL or EL
/// reaches minShare (a fraction) in the order of Contributions::parts, the
/// other modes summed in one row after the modes, then the sums (shares:
/// the sum over every part, 1; own: sumOwnShares). The command and the
/// report's campaign table both print these rows.
std::vector<ContributionRow> contributionRows(const Contributions& k, double minShare);

/// The table (Markdown, also what the command prints): contributionRows.
std::string contributionsMarkdown(const std::string& caseName, const RunResult& run, const Contributions& k,
                                  double minShare);

}  // namespace boresight::sim
