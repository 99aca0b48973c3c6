#pragma once
// The run directory, a sim format (docs/case-format.md, "Outputs"): written by
// writeRunDirectory (src/sim/run_output.hpp), read back here, the one reader
// that the renderer, the plots, the campaign studies and export-csv use.
//   summary.json        pointing statistics (arcsec), timings, status
//   timeseries.h5       /timeseries: recorded signals (SI units, attribute
//                       "units" per dataset, recording order in the group's
//                       attribute "columns"); /frames: t (n) and q (n x nq),
//                       the Simbody generalized coordinates at each frame time
//   case.resolved.yaml  the case as read (case:), its file (case_file:) and
//                       the provenance (model and control files with SHA-256,
//                       version, commit, start time, host, seed, integrator)
// Everything read comes back in SI units (arcsec of summary.json -> rad).
// Anything missing or malformed is an InputError naming the file and the key
// or dataset.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

#include "src/sim/provenance.hpp"
#include "src/sim/spectra.hpp"
#include "src/sim/statistics.hpp"

namespace boresight::sim {

/// Files a run writes into its directory (psd.png/.svg/.gp/.dat: the plot `boresight run` adds).
const std::vector<std::string>& runDirectoryFiles();

/// summary.json as read. Statistics in rad, times in s; a statistic written
/// as null (no samples in the window, or a diverged run) is NaN.
struct RunSummary {
    nlohmann::json json;                     ///< the whole file, for keys not parsed below
    std::string caseName, type, status;      ///< case, type, status ("ok" | "diverged" | "failed")
    std::string error;                       ///< "" when null
    std::vector<std::string> warnings;
    struct Axes {
        SeriesStats xel, el;
    };
    Axes total, control, residual;           ///< pe_arcsec, control_arcsec, residual_arcsec
    /// pe_corrected_arcsec, residual_corrected_arcsec (after the pointing
    /// model); NaN for a summary written before they existed.
    Axes totalCorrected, residualCorrected;
    double statsStart = 0, statsEnd = 0;     ///< statistics_window_s
    double simulatedS = 0, wallS = 0;        ///< sim_s, wall_s
    /// modes: the structure's modes the spectra plot marks (empty for a
    /// summary written without the key).
    std::vector<RunMode> modes;
};

/// case.resolved.yaml as read.
struct ResolvedCase {
    std::string caseText;                    ///< case: the case file text exactly as read
    std::string caseFile;                    ///< case_file: absolute path when run
    Provenance provenance;
    unsigned long long seed = 0;             ///< provenance.seed
    std::string integrator, status;          ///< provenance.integrator, provenance.status
    double wallS = 0;                        ///< provenance.wall_s
    std::vector<std::string> overrides;      ///< the case's overrides: (model --set strings), in order
};

/// One recorded signal of timeseries.h5.
struct ChannelInfo {
    std::string name, unit;
};

/// Recorded frames of a run. Times in s, strictly increasing; q in the
/// model's Simbody order (rad, m; quaternion components for ball/free joints).
struct RecordedFrames {
    std::vector<double> time;   // s, n values
    int nq = 0;                 // coordinates per frame
    std::vector<double> q;      // row-major n x nq
    std::size_t count() const { return time.size(); }
    /// The nq coordinates of frame i (i < count()).
    const double* row(std::size_t i) const { return q.data() + i * static_cast<std::size_t>(nq); }
};

/// A run directory as read: the summary and the resolved case parsed, the
/// channel list of timeseries.h5; the (large) channel data and frames are
/// read on request.
struct RunDirectory {
    std::string dir;                                        ///< as given
    std::string summaryPath, resolvedPath, timeseriesPath;  ///< the three files
    RunSummary summary;
    ResolvedCase resolved;
    std::vector<ChannelInfo> channels;                      ///< in recording order

    bool hasChannel(const std::string& name) const;
    /// A recorded channel (SI, see its unit). InputError naming the file and
    /// /timeseries/NAME if it is missing or unreadable.
    std::vector<double> readChannel(const std::string& name) const;
    /// /frames (see readRecordedFrames).
    RecordedFrames readFrames() const;
    /// /psd (see readRunSpectra).
    RunSpectra readSpectra() const;
};

/// Read a run directory. Throws InputError naming the directory or file and
/// the reason if the directory does not exist, is not a run directory, is
/// incomplete (no summary.json: the run did not finish), or a file is
/// unreadable or malformed (not JSON/YAML, a key missing or of the wrong
/// type, no /timeseries group).
RunDirectory readRunDirectory(const std::string& dir);

// ---- timeseries.h5 on its own (also outside a run directory)

/// The channels of /timeseries in recording order (the "columns" attribute;
/// alphabetical for a file without it), each with its "units" attribute.
std::vector<ChannelInfo> readChannelList(const std::string& h5path);

/// Read a recorded channel back. InputError naming the file and
/// /timeseries/NAME if it is missing, not one-dimensional or unreadable.
std::vector<double> readChannel(const std::string& h5path, const std::string& name);

/// Read /frames/t and /frames/q of a run's timeseries.h5. Throws InputError
/// naming the file and dataset if the file cannot be opened, a dataset is
/// missing or has the wrong shape, the run recorded no frames
/// (output.frames_hz: 0), or the times are not finite and strictly increasing.
/// Rows with non-finite coordinates are kept (a diverged run records them);
/// see firstNonFiniteFrame().
RecordedFrames readRecordedFrames(const std::string& h5path);

/// Read the spectra group /psd of a run's timeseries.h5 (SI units, as
/// calcRunSpectra returns them; empty if the run's window was too short).
/// Throws InputError naming the file and dataset or attribute if the group
/// is missing (a run written before spectra were recorded) or malformed
/// (lengths that differ from freq_hz).
RunSpectra readRunSpectra(const std::string& h5path);

/// Index of the first frame with a non-finite coordinate, or count() if all
/// are finite.
std::size_t firstNonFiniteFrame(const RecordedFrames& frames);

/// Export the recorded signals of a run (timeseries.h5) to CSV text: a header
/// of channel names (t first, then the recording order) and one row per sample.
std::string timeseriesToCsv(const std::string& h5path);

}  // namespace boresight::sim
