#pragma once
// Plots of recorded runs (through the plot module viz/plot.hpp).
#include <string>
#include <vector>

#include "src/sim/run_directory.hpp"
#include "src/sim/simulation.hpp"

namespace boresight::viz {

/// Pointing error of a run against time: XEL and EL panels with the total,
/// the control contribution and the residual, each about its mean over the
/// statistics window (static values in the legend), in arcsec.
void writePointingPlot(const sim::RunResult& run, const std::string& title, const std::string& basePath);

/// The same plot from a run directory written by `boresight run` or a
/// campaign, as sim::readRunDirectory returns it (statistics from the
/// summary, channels read from timeseries.h5). Throws InputError naming the
/// file and dataset if a channel is missing.
void writePointingPlot(const sim::RunDirectory& run, const std::string& title, const std::string& basePath);

/// Spectra of a run (RunResult::spectra): XEL and EL panels with the PSD of
/// the total pointing error, its control and its residual part (arcsec^2/Hz,
/// log-log) and their cumulative RMS (arcsec, right axis, dashed), the
/// run's modes (RunResult::modes) as vertical lines. Throws InputError if
/// the run has no spectra (statistics window too short).
void writeSpectraPlot(const sim::RunResult& run, const std::string& title, const std::string& basePath);

/// The same plot from a run directory (RunDirectory::readSpectra, the modes
/// of its summary.json): what the campaign report draws for its chosen case.
void writeSpectraPlot(const sim::RunDirectory& run, const std::string& title, const std::string& basePath);

/// The same plot from the spectra and modes themselves.
void writeSpectraPlot(const sim::RunSpectra& spectra, const std::vector<sim::RunMode>& modes, const std::string& title,
                      const std::string& basePath);

}  // namespace boresight::viz
