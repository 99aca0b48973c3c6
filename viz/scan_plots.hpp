#pragma once
// Plots of a scan preview (docs/scans.md) through the plot module
// viz/plot.hpp: the pattern on the sky and the axis profiles against the
// limits, from the result of scan::calcScanPreview.
#include <string>

#include "src/scan/preview.hpp"

namespace boresight::viz {

/// scan_sky.svg/png (steady part, ramps, centre; equal axes) and
/// scan_profiles.svg/png (rate, acceleration, jerk of both axes and on the
/// sky, limits dashed) in outDir.
void writeScanPreviewPlots(const scan::ScanPreview& preview, const std::string& outDir);

}  // namespace boresight::viz
