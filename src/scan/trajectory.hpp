#pragma once
// Scan trajectories: a pattern (pattern.hpp) scaled in time to the on-sky
// limits, ramped in from rest at the centre and out to rest, and projected
// exactly to azimuth/elevation axis commands with analytic rates,
// accelerations and jerks for feedforward. Definitions: docs/scans.md.
//
// Time: t in [0, getDuration()] s. Before 0 and after the end the command is
// the rest position at the start/end (rates zero). Angles in radians; azimuth
// is not wrapped (az = centre az + an offset in (-pi, pi)).
#include <memory>
#include <string>
#include <vector>

#include "src/scan/pattern.hpp"
#include "src/scan/scan_spec.hpp"

namespace boresight::scan {

/// Per-axis kinematic limits of the mount (from the model/case). A rate,
/// acceleration or jerk limit <= 0 is not checked (jerk limits are optional).
/// Elevation range of the axis [rad].
struct AxisLimits {
    double azRate = 0, azAcc = 0, azJerk = 0;  ///< [rad/s], [rad/s^2], [rad/s^3]
    double elRate = 0, elAcc = 0, elJerk = 0;
    double elMin = 0;                          ///< lowest elevation the axis may reach [rad]
    double elMax = units::degToRad(90.0);      ///< highest [rad]
};

/// Generic limits where no model gives them (`scan preview` of a case that
/// names no model, unit tests): azimuth 4.5 deg/s, 2.0 deg/s^2; elevation
/// 3 deg/s, 1.5 deg/s^2; no jerk limits; elevation range 0..90 deg. Runs
/// always use the model's limits (sim::axisLimitsFromModel).
AxisLimits makePlaceholderAxisLimits();

/// Command at one instant. Offsets are about the scan centre.
struct AxisCommand {
    double az = 0, el = 0;              ///< axis angles [rad]
    double azRate = 0, elRate = 0;      ///< [rad/s]
    double azAcc = 0, elAcc = 0;        ///< [rad/s^2]
    double azJerk = 0, elJerk = 0;      ///< [rad/s^3]
    double xel = 0, elOffset = 0;       ///< sky offsets [rad]
    double xelRate = 0, elOffsetRate = 0;
    double xelAcc = 0, elOffsetAcc = 0;
    double xelJerk = 0, elOffsetJerk = 0;
    double skySpeed = 0;                ///< great-circle speed [rad/s]
    double skyAcc = 0;                  ///< acceleration tangent to the sky [rad/s^2]
    double skyJerk = 0;                 ///< tangent part of d3n/dt3 [rad/s^3]
    double elevationAngle = 0;          ///< E = centre el + elOffset [rad] (must stay < 90 deg)
};

class Trajectory {
public:
    /// Use makeTrajectory(). sigma: s per unit phase; rampTime: s; length: phase.
    Trajectory(std::shared_ptr<const Pattern> pattern, double sigma, double rampTime, double length,
               double centreAz, double centreEl);

    /// Command at time t [s] (clamped to [0, duration]).
    AxisCommand at(double t) const;
    /// Offset jets (x, y) about the centre at t, before projection.
    void evaluateOffsets(double t, Jet3& x, Jet3& y) const;

    double getDuration() const { return duration_; }
    /// Time scale sigma [s per unit pattern phase]: t = sigma * u in the steady part.
    double getTimeScale() const { return sigma_; }
    /// Ramp-in and ramp-out time each [s].
    double getRampTime() const { return ramp_; }
    /// Pattern phase length covered [unit phase].
    double getPatternLength() const { return length_; }
    /// Duration of one repetition in the steady part [s].
    double getRepetitionPeriod() const { return sigma_ * pattern_->getRepetitionLength(); }
    double getCentreAz() const { return az0_; }
    double getCentreEl() const { return el0_; }
    bool hasStartWindow() const { return windowStart_; }
    bool hasEndWindow() const { return windowEnd_; }
    const Pattern& getPattern() const { return *pattern_; }
    /// A copy about another centre (same pattern, time scale and ramps).
    Trajectory withCentre(double centreAz, double centreEl) const;

private:
    std::shared_ptr<const Pattern> pattern_;
    double sigma_, ramp_, length_, duration_, az0_, el0_;
    bool windowStart_ = false, windowEnd_ = false;
};

/// Peak |value| of one quantity and when it occurs.
struct Peak {
    double value = 0;
    double time = 0;
};

/// Peaks of a sampled trajectory, refined about the largest samples.
struct TrajectoryPeaks {
    Peak skySpeed, skyAcc, skyJerk;
    Peak azRate, azAcc, azJerk;
    Peak elRate, elAcc, elJerk;
    Peak elMax, elMin;          ///< highest / lowest axis elevation [rad] (values signed)
    Peak azMax, azMin;          ///< highest / lowest axis azimuth [rad] (values signed)
    Peak elevationAngleMax;     ///< highest E [rad] (zenith check)
    Peak coverageRadius;        ///< largest great-circle distance from the centre [rad]
};

/// Peaks over [t0, t1] (t1 < 0: to the end): samples at most `step` s apart
/// (0: from the pattern), each local maximum within 1e-3 of the largest
/// sample refined by golden-section search.
TrajectoryPeaks calcTrajectoryPeaks(const Trajectory& traj, double t0 = 0, double t1 = -1, double step = 0);

/// Which limit a trajectory exceeds, for messages.
struct LimitViolation {
    std::string quantity;   ///< "azimuth rate", ...
    double required = 0;    ///< in display units
    double limit = 0;       ///< in display units
    std::string unit;       ///< "deg/s", ...
    double time = 0;        ///< [s]
    bool elevationTooLow = false;
};

/// Axis-limit violations (rates, accelerations, jerks, elevation range,
/// zenith) with relative tolerance 1e-9. Empty if feasible.
std::vector<LimitViolation> findAxisViolations(const TrajectoryPeaks& peaks, const AxisLimits& limits);
/// On-sky limit violations (speed, acceleration), relative tolerance 1e-9.
std::vector<LimitViolation> findSkyViolations(const TrajectoryPeaks& peaks, const SkyLimits& limits);

/// Range of centre elevations for which the trajectory (same pattern, time
/// scale and ramps, centre azimuth unchanged) stays within the axis limits.
struct ElevationRange {
    bool any = false;
    double lowest = 0, highest = 0;  ///< [rad]
};
/// Grid of 2.5 deg over [limits.elMin, limits.elMax], then bisection of both
/// ends to 1e-4 deg. Assumes the feasible set is one interval.
ElevationRange findFeasibleElevations(const Trajectory& traj, const AxisLimits& limits);

/// Build the scan about the pose (az0, el0) [rad] shifted by the spec's
/// centre offsets. Steps: pattern, time scale (the smallest sigma meeting the
/// on-sky speed and acceleration limits), ramps, then the axis checks.
/// Throws InputError (naming the case file and the scan key) if an on-sky or
/// axis limit would be exceeded: which quantity, required vs limit, when,
/// and the highest (or lowest) feasible centre elevation for this pattern.
std::unique_ptr<Trajectory> makeTrajectory(const ScanSpec& spec, double az0, double el0, const AxisLimits& limits);

/// Same without the axis checks (previews of refused scans). On-sky limits
/// are still enforced.
std::unique_ptr<Trajectory> makeTrajectoryUnchecked(const ScanSpec& spec, double az0, double el0);

/// "azimuth rate 4.673 deg/s exceeds the limit 4.5 deg/s by 0.173 deg/s (3.8 %) at t = 12.3 s"
std::string formatViolation(const LimitViolation& v);

}  // namespace boresight::scan
