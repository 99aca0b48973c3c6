#pragma once
// Scan preview (docs/scans.md): the commanded trajectory of a case, without
// simulating. calcScanPreview computes it (samples, peaks, feasibility);
// writeScanPreviewData writes scan_trajectory.csv and scan_summary.md/json,
// and viz::writeScanPreviewPlots (viz/scan_plots.hpp) draws scan_sky.svg/png
// and scan_profiles.svg/png from the same result.
#include <memory>
#include <string>
#include <vector>

#include "src/scan/scan_spec.hpp"
#include "src/scan/trajectory.hpp"

namespace boresight::scan {

struct PreviewOptions {
    double dt = 0.05;              // sample interval of the CSV and plots, s
    AxisLimits limits;             // SI
    std::string limitsSource;      // for the summary, e.g. "from the model models/..."
    bool allowInfeasible = false;
};

/// The commanded scan of a case as previewed. SI units except the pose,
/// which is kept in degrees exactly as the case gives it.
struct ScanPreview {
    std::string casePath;
    PreviewOptions options;
    double poseAzimuthDeg = 0, poseElevationDeg = 0;  // the case's pose:, as written
    ScanSpec spec;
    std::unique_ptr<Trajectory> trajectory;
    TrajectoryPeaks peaks;
    std::vector<std::string> violations;  // axis-limit violations (only with allowInfeasible)
    bool axisFile = false;                // a file pattern of axis angles (no other elevation considered)
    ElevationRange feasibleElevations;    // not searched for an axis-angle file
    std::vector<double> time;             // s, every options.dt and the end of the trajectory
    std::vector<AxisCommand> commands;    // at each time
};

/// Read the case's pose and scan and sample the commanded trajectory.
/// InputError for a bad case or options; refused (InputError) if an axis
/// limit is exceeded, unless options.allowInfeasible.
ScanPreview calcScanPreview(const std::string& casePath, const PreviewOptions& options);

/// scan_trajectory.csv, scan_summary.json and scan_summary.md in outDir
/// (created if missing).
void writeScanPreviewData(const ScanPreview& preview, const std::string& outDir);

/// What `boresight scan preview` prints once the files are written.
std::string describeScanPreview(const ScanPreview& preview, const std::string& outDir);

}  // namespace boresight::scan
