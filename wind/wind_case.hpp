#pragma once
// The `wind:` section of a case file (docs/case-format.md, docs/wind-loads.md):
// which wind (measured block or synthetic class), from where, and how it
// loads the structure.
#include <memory>
#include <string>

#include "src/common/yaml_util.hpp"
#include "wind/aero.hpp"
#include "wind/wind_field.hpp"

namespace boresight::wind {

struct WindCase {
    /// SeriesWind (field: series, the default) or CoherentWind (field: coherent).
    std::shared_ptr<const WindField> field;
    SimTK::Vec3 meanDirection{1, 0, 0};  // unit, site frame, where the mean wind moves
    AeroSettings aero;
    std::string description;        // for logs and summaries
    double meanSpeedMs = 0;         // mean horizontal speed at the reference height
    double rmsSpeedMs = 0;          // RMS horizontal speed of the series (the class quantity)
    double angleOfAttackRad = 0;
};

/// Parse and build the wind of a case. `telescopeAzimuth` (rad) orients the
/// angle of attack; `durationS` is the run length (the series must cover it);
/// `seed` seeds synthetic wind. Relative file paths resolve against baseDir.
WindCase makeWindCase(const YamlNode& section, double telescopeAzimuth, double durationS, unsigned long long seed,
                      const std::string& baseDir);

}  // namespace boresight::wind
