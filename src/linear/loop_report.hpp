#pragma once
// Reports of a position-loop analysis: margins as JSON, responses as CSV, and
// the margins table (both axes at several elevations) that `boresight
// margins`, the tour and the campaign report print.
#include <nlohmann/json.hpp>

#include <complex>
#include <string>
#include <vector>

#include "src/linear/loop_analysis.hpp"

namespace boresight::linear {

/// {"axis","elevation_deg","phase_margin_deg","gain_margin_db","bandwidth_hz","crossover_hz",
///  "phase_crossover_hz","gain_crossovers":[..],"phase_crossovers":[..],"closed_loop_stable"};
/// infinite values as "inf", undefined frequencies as "nan".
nlohmann::json marginsJson(const LoopAnalysis& a, double elevationDeg);

/// Loop analyses of both axes (az, el) at each elevation of a pose series
/// (one servo plant per elevation, azimuth fixed): the margins table.
struct MarginsTable {
    std::vector<double> elevationsDeg;  ///< in the order given
    double azimuthDeg = 0;
    std::vector<LoopAnalysis> az, el;   ///< one per elevation
    const LoopAnalysis& at(const std::string& axis, std::size_t elevationIndex) const;
};

/// Analyse both axes at each elevation (analyzeAxisLoop with `opt`).
MarginsTable calcMarginsTable(const model::BuiltSystem& sys, const control::ControlConfig& control,
                              const std::vector<double>& elevationsDeg, double azimuthDeg = 0,
                              const LoopAnalysisOptions& opt = {});

/// One row of the table: a figure of a loop analysis with its unit and decimals.
struct MarginMetric {
    std::string name;  ///< "phase margin", "gain margin", "bandwidth", "crossover"
    std::string unit;  ///< "deg", "dB", "Hz"
    int decimals = 1;
    double (*get)(const LoopAnalysis&) = nullptr;
};
/// The metrics of the table, in order: phase margin [deg], gain margin [dB],
/// -3 dB closed-loop bandwidth [Hz], gain crossover [Hz].
const std::vector<MarginMetric>& marginMetrics();

/// Layouts of the markdown table: a column per axis and elevation ("AZ @EL20"),
/// a row per metric.
enum class MarginsLayout {
    UnitsInCells,  ///< `boresight margins`: all metrics, "72.9 deg", "inf" / "n/a" for non-finite values
    UnitsInNames   ///< the tour: phase margin, gain margin, bandwidth; "phase margin [deg]", plain numbers
};
std::string marginsMarkdown(const MarginsTable& t, MarginsLayout layout);

/// CSV "f_hz,magnitude_db,phase_deg" (phase unwrapped).
std::string csvResponse(const std::vector<double>& f, const std::vector<std::complex<double>>& h);

/// Phase in degrees, unwrapped along the frequency axis.
std::vector<double> unwrappedPhase(const std::vector<std::complex<double>>& h);

}  // namespace boresight::linear
