// Scan preview: the commanded trajectory of a case without simulating (the
// data and its files; the plots are drawn by viz/scan_plots.cpp).
#include "src/scan/preview.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/format.hpp"
#include "src/common/units.hpp"
#include "src/common/yaml_util.hpp"

namespace boresight::scan {

namespace fs = std::filesystem;
using units::degToRad;
using units::radToDeg;

namespace {

std::string num(double v, int precision = 4) { return formatFixed(v, precision); }

}  // namespace

ScanPreview calcScanPreview(const std::string& casePath, const PreviewOptions& a) {
    if (!(a.limits.elMin < a.limits.elMax)) throw InputError("", "--el-min/--el-max", "--el-min must be below --el-max");
    ScanPreview p;
    p.casePath = casePath;
    p.options = a;
    const YamlNode root = YamlNode::loadFile(casePath);
    const YamlNode pose = root.at("pose");
    p.poseAzimuthDeg = pose.getDoubleIn("azimuth_deg", 0.0, -540.0, 540.0);
    p.poseElevationDeg = pose.getDoubleIn("elevation_deg", 0.0, 90.0);
    p.spec = parseScanSpec(root.at("scan"));
    const ScanSpec& spec = p.spec;
    const AxisLimits& limits = a.limits;

    if (a.allowInfeasible) {
        p.trajectory = makeTrajectoryUnchecked(spec, degToRad(p.poseAzimuthDeg), degToRad(p.poseElevationDeg));
        for (const auto& v : findAxisViolations(calcTrajectoryPeaks(*p.trajectory), limits))
            p.violations.push_back(formatViolation(v));
    } else {
        p.trajectory = makeTrajectory(spec, degToRad(p.poseAzimuthDeg), degToRad(p.poseElevationDeg), limits);
    }
    const Trajectory& traj = *p.trajectory;
    p.peaks = calcTrajectoryPeaks(traj);
    p.axisFile = spec.pattern == PatternKind::File && spec.file.frame == FileTrajectoryData::Frame::AxisAngles;
    if (!p.axisFile) p.feasibleElevations = findFeasibleElevations(traj, limits);

    // Samples every dt and at the end.
    const double T = traj.getDuration();
    const auto n = static_cast<std::size_t>(std::floor(T / a.dt)) + 1;
    for (std::size_t i = 0; i < n + 1; ++i) {
        const double ti = i < n ? static_cast<double>(i) * a.dt : T;
        if (i == n && ti - p.time.back() < 1e-9) break;
        p.time.push_back(ti);
        p.commands.push_back(traj.at(ti));
    }
    return p;
}

void writeScanPreviewData(const ScanPreview& preview, const std::string& outDir) {
    const PreviewOptions& a = preview.options;
    const std::string& casePath = preview.casePath;
    const ScanSpec& spec = preview.spec;
    const AxisLimits& limits = a.limits;
    const Trajectory& traj = *preview.trajectory;
    const TrajectoryPeaks& pk = preview.peaks;
    const ElevationRange& range = preview.feasibleElevations;
    const std::vector<std::string>& violations = preview.violations;
    const double azPoseDeg = preview.poseAzimuthDeg, elPoseDeg = preview.poseElevationDeg;
    const double T = traj.getDuration();
    const double tr = traj.getRampTime();

    std::ostringstream csv;
    csv << "# boresight scan preview of " << casePath << "; " << traj.getPattern().describe() << "\n"
        << "t_s,az_deg,el_deg,az_rate_deg_s,el_rate_deg_s,az_acc_deg_s2,el_acc_deg_s2,az_jerk_deg_s3,el_jerk_deg_s3,"
           "xel_offset_deg,el_offset_deg,xel_rate_deg_s,el_offset_rate_deg_s,sky_speed_deg_s,sky_acc_deg_s2\n";
    csv.precision(10);
    for (std::size_t i = 0; i < preview.time.size(); ++i) {
        const double ti = preview.time[i];
        const AxisCommand& c = preview.commands[i];
        const double d = radToDeg(1.0);
        csv << ti << "," << c.az * d << "," << c.el * d << "," << c.azRate * d << "," << c.elRate * d << ","
            << c.azAcc * d << "," << c.elAcc * d << "," << c.azJerk * d << "," << c.elJerk * d << "," << c.xel * d
            << "," << c.elOffset * d << "," << c.xelRate * d << "," << c.elOffsetRate * d << "," << c.skySpeed * d
            << "," << c.skyAcc * d << "\n";
    }
    fs::create_directories(outDir);
    const fs::path out(outDir);
    writeFileAtomic(out / "scan_trajectory.csv", csv.str());

    // Summary.
    const double d = radToDeg(1.0);
    using nlohmann::json;
    auto peakJson = [&](const Peak& p) { return json{{"value", p.value * d}, {"t_s", p.time}}; };
    json j;
    j["case"] = casePath;
    j["pattern"] = traj.getPattern().getName();
    j["description"] = traj.getPattern().describe();
    j["pose"] = {{"azimuth_deg", azPoseDeg}, {"elevation_deg", elPoseDeg}};
    j["centre"] = {{"azimuth_deg", radToDeg(traj.getCentreAz())}, {"elevation_deg", radToDeg(traj.getCentreEl())}};
    j["time_scale_s_per_unit_phase"] = traj.getTimeScale();
    j["repetition_period_s"] = traj.getRepetitionPeriod();
    j["pattern_length_unit_phase"] = traj.getPatternLength();
    j["ramp_s"] = tr;
    j["duration_s"] = T;
    j["feedforward"] = spec.feedforward;
    j["sky_limits"] = {{"speed_deg_s", spec.skyLimits.speed * d}, {"acceleration_deg_s2", spec.skyLimits.acceleration * d}};
    j["axis_limits"] = {{"az_rate_deg_s", limits.azRate * d}, {"az_acc_deg_s2", limits.azAcc * d},
                        {"az_jerk_deg_s3", limits.azJerk * d}, {"el_rate_deg_s", limits.elRate * d},
                        {"el_acc_deg_s2", limits.elAcc * d}, {"el_jerk_deg_s3", limits.elJerk * d},
                        {"el_min_deg", limits.elMin * d}, {"el_max_deg", limits.elMax * d}};
    j["peaks"] = {{"sky_speed_deg_s", peakJson(pk.skySpeed)},   {"sky_acc_deg_s2", peakJson(pk.skyAcc)},
                  {"az_rate_deg_s", peakJson(pk.azRate)},       {"az_acc_deg_s2", peakJson(pk.azAcc)},
                  {"az_jerk_deg_s3", peakJson(pk.azJerk)},      {"el_rate_deg_s", peakJson(pk.elRate)},
                  {"el_acc_deg_s2", peakJson(pk.elAcc)},        {"el_jerk_deg_s3", peakJson(pk.elJerk)},
                  {"coverage_radius_deg", peakJson(pk.coverageRadius)}};
    j["elevation_range_deg"] = {pk.elMin.value * d, pk.elMax.value * d};
    j["feasible"] = violations.empty();
    j["violations"] = violations;
    if (range.any)
        j["feasible_centre_elevation_deg"] = {{"lowest", range.lowest * d}, {"highest", range.highest * d}};
    else
        j["feasible_centre_elevation_deg"] = nullptr;
    writeFileAtomic(out / "scan_summary.json", j.dump(2) + "\n");

    std::ostringstream md;
    md << "# Scan preview\n\n"
       << "Case: `" << casePath << "`  \n"
       << "Pattern: " << traj.getPattern().describe() << "  \n"
       << "Pose: AZ " << num(azPoseDeg, 3) << " deg, EL " << num(elPoseDeg, 3) << " deg; scan centre AZ "
       << num(radToDeg(traj.getCentreAz()), 3) << " deg, EL " << num(radToDeg(traj.getCentreEl()), 3) << " deg  \n"
       << "Feedforward: " << (spec.feedforward ? "on" : "off") << "\n\n"
       << "| quantity | value |\n|---|---|\n"
       << "| time scale | " << num(traj.getTimeScale(), 6) << " s per unit phase |\n"
       << "| repetition period | " << num(traj.getRepetitionPeriod(), 3) << " s |\n"
       << "| ramp in / out | " << num(tr, 3) << " s each |\n"
       << "| duration | " << num(T, 3) << " s |\n"
       << "| coverage radius | " << num(pk.coverageRadius.value * d, 4) << " deg |\n"
       << "| azimuth range | " << num(pk.azMin.value * d, 3) << " .. " << num(pk.azMax.value * d, 3) << " deg |\n"
       << "| elevation range | " << num(pk.elMin.value * d, 3) << " .. " << num(pk.elMax.value * d, 3) << " deg |\n\n"
       << "| peak | value | limit | at t [s] |\n|---|---|---|---|\n";
    auto row = [&](const std::string& name, const Peak& p, double lim, const std::string& unit) {
        md << "| " << name << " | " << num(p.value * d, 4) << " " << unit << " | "
           << (lim > 0 ? num(lim * d, 4) + " " + unit : std::string("none")) << " | " << num(p.time, 2) << " |\n";
    };
    row("on-sky speed", pk.skySpeed, spec.skyLimits.speed, "deg/s");
    row("on-sky acceleration", pk.skyAcc, spec.skyLimits.acceleration, "deg/s^2");
    row("azimuth rate", pk.azRate, limits.azRate, "deg/s");
    row("azimuth acceleration", pk.azAcc, limits.azAcc, "deg/s^2");
    row("azimuth jerk", pk.azJerk, limits.azJerk, "deg/s^3");
    row("elevation rate", pk.elRate, limits.elRate, "deg/s");
    row("elevation acceleration", pk.elAcc, limits.elAcc, "deg/s^2");
    row("elevation jerk", pk.elJerk, limits.elJerk, "deg/s^3");
    md << "\n";
    if (range.any)
        md << "Feasible centre elevations with these axis limits: " << num(range.lowest * d, 3) << " .. "
           << num(range.highest * d, 3) << " deg.\n";
    else if (!preview.axisFile)
        md << "No centre elevation is feasible with these axis limits.\n";
    if (!violations.empty()) {
        md << "\n**Refused by the axis limits at this elevation:**\n\n";
        for (const auto& v : violations) md << "- " << v << "\n";
    }
    md << "\nAxis limits: " << a.limitsSource << ". Files: scan_sky.svg/png, "
       << "scan_profiles.svg/png, scan_trajectory.csv, scan_summary.json.\n";
    writeFileAtomic(out / "scan_summary.md", md.str());
}

std::string describeScanPreview(const ScanPreview& p, const std::string& outDir) {
    const Trajectory& traj = *p.trajectory;
    const TrajectoryPeaks& pk = p.peaks;
    const double d = radToDeg(1.0);
    const fs::path out(outDir);
    std::ostringstream o;
    o << "Scan preview of " << p.casePath << ": " << traj.getPattern().describe() << "\n"
      << "  duration " << num(traj.getDuration(), 2) << " s (ramps " << num(traj.getRampTime(), 2)
      << " s), peak on-sky speed " << num(pk.skySpeed.value * d, 4) << " deg/s, acceleration "
      << num(pk.skyAcc.value * d, 4) << " deg/s^2, azimuth rate " << num(pk.azRate.value * d, 4) << " deg/s\n";
    if (!p.violations.empty()) o << "  refused by the axis limits: " << p.violations.front() << "\n";
    o << "  wrote " << (out / "scan_summary.md").string() << " and plots/CSV in " << outDir << "\n";
    return o.str();
}

}  // namespace boresight::scan
