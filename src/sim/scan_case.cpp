#include "src/sim/scan_case.hpp"

#include <cmath>
#include <sstream>

#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/sim/prepare.hpp"

namespace boresight::sim {

scan::AxisLimits axisLimitsFromModel(const model::ModelSpec& spec) {
    scan::AxisLimits lim;
    for (const char* axis : {"az", "el"}) {
        const model::JointSpec* j = spec.driveJoint(axis);
        if (!j) throw InputError(spec.file, "", std::string("the model has no <bs:drive axis=\"") + axis + "\">");
        const double rate = j->velocity, acc = j->drive->accelerationLimit, jerk = j->drive->jerkLimit;
        if (std::string(axis) == "az") {
            lim.azRate = rate;
            lim.azAcc = acc;
            lim.azJerk = jerk;
        } else {
            lim.elRate = rate;
            lim.elAcc = acc;
            lim.elJerk = jerk;
            if (j->hasLimits) {
                lim.elMin = j->lower;
                lim.elMax = std::min(j->upper, M_PI / 2);
            }
        }
    }
    return lim;
}

ScanCase makeScanCase(const CaseSpec& c, const model::ModelSpec& spec) {
    if (!c.scan) throw InputError(c.file, "", "the case has no 'scan:' section");
    ScanCase s;
    s.spec = scan::parseScanSpec(*c.scan);
    s.feedforward = s.spec.feedforward;
    s.trajectory = scan::makeTrajectory(s.spec, c.azimuth, c.elevation, axisLimitsFromModel(spec));
    // The azimuth range of the scan within the azimuth joint's limits (a
    // continuous joint has none).
    const model::JointSpec* az = spec.driveJoint("az");
    if (az && az->hasLimits) {
        const scan::TrajectoryPeaks p = scan::calcTrajectoryPeaks(*s.trajectory);
        const double lo = p.azMin.value, hi = p.azMax.value;
        if (lo < az->lower - 1e-12 || hi > az->upper + 1e-12) {
            std::ostringstream ss;
            ss.precision(4);
            ss << "the scan reaches azimuth " << units::radToDeg(lo < az->lower ? lo : hi) << " deg at t = "
               << (lo < az->lower ? p.azMin.time : p.azMax.time) << " s, beyond the azimuth joint limits ["
               << units::radToDeg(az->lower) << ", " << units::radToDeg(az->upper)
               << "] deg of the model; centre azimuths from " << units::radToDeg(c.azimuth + az->lower - lo) << " to "
               << units::radToDeg(c.azimuth + az->upper - hi) << " deg keep the scan inside";
            throw InputError(c.file, "pose.azimuth_deg", ss.str());
        }
    }
    return s;
}

CommandSource scanCommands(const ScanCase& scan, const CaseSpec& c) {
    const CommandSource extra = caseCommands(c);  // pose + excitations
    const double az0 = c.azimuth, el0 = c.elevation;
    auto traj = scan.trajectory;
    return [traj, extra, az0, el0](double t) {
        const scan::AxisCommand a = traj->at(t);
        AxisCommands cmd = extra(t);
        // Excitations are offsets on top of the trajectory.
        cmd.position = {a.az + (cmd.position[0] - az0), a.el + (cmd.position[1] - el0)};
        cmd.rate = {a.azRate + cmd.rate[0], a.elRate + cmd.rate[1]};
        cmd.acc = {a.azAcc + cmd.acc[0], a.elAcc + cmd.acc[1]};
        return cmd;
    };
}

}  // namespace boresight::sim
