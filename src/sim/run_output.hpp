#pragma once
// Writing the run directory (docs/case-format.md, "Outputs"; the format and
// its reader: src/sim/run_directory.hpp):
//   summary.json        pointing statistics (arcsec), timings, status
//   timeseries.h5       recorded signals (SI units, see each dataset's "units"),
//                       body coordinates for rendering (/frames) and the
//                       spectra of the statistics window (/psd)
//   psd.csv             the spectra in arcsec (spectra.hpp)
//   case.resolved.yaml  the case as read plus resolved paths and provenance
// The directory is written next to the target and renamed into place when
// complete; an existing run of the same name is replaced only then.
#include <nlohmann/json.hpp>

#include <string>

#include "src/sim/provenance.hpp"
#include "src/sim/run_directory.hpp"
#include "src/sim/simulation.hpp"

namespace boresight::sim {

/// summary.json content.
nlohmann::json summaryJson(const CaseSpec& c, const RunResult& r);

/// psd.csv content: freq_hz, then the PSD (arcsec^2/Hz) and the cumulative
/// RMS (arcsec) of each spectrum channel; only the header for a run without
/// spectra.
std::string spectraCsv(const RunResult& r);

/// Write timeseries.h5 (atomically) to `path`.
void writeTimeseries(const std::string& path, const CaseSpec& c, const RunResult& r);

/// Check that `dir` may receive a run: it does not exist, is an empty folder,
/// or is a run directory (holds summary.json or case.resolved.yaml).
/// InputError naming `option` otherwise: a run never replaces a folder of
/// other files. Call before running, so that no run is wasted.
void checkRunDirectory(const std::string& dir, const std::string& option = "--out");

/// Remove what killed runs left beside `dir`: hidden folders
/// `.NAME.partial.PID` (a run directory being written) and `.NAME.old.PID`
/// (the previous run being swapped out), NAME being dir's name, whose PID is
/// no longer alive. A stale `.old` folder is the previous run itself when the
/// kill came between the two renames and `dir` is missing: it is renamed back
/// to `dir` then. Folders of live processes are left alone. Returns the number
/// of folders removed or restored. Called by writeRunDirectory and, before a
/// run starts, by the commands that write one.
int removeStaleRunFolders(const std::string& dir);

/// Write the whole run directory (checkRunDirectory first). An existing run
/// directory is replaced only once the new one is complete; files in it that
/// a run does not write (an animation rendered into it, notes) are moved into
/// the new one. Returns the directory.
std::string writeRunDirectory(const std::string& dir, const CaseSpec& c, const RunResult& r, const Provenance& p);

}  // namespace boresight::sim
