// Scan preview: the commanded trajectory of a case without simulating.
#include "src/scan/preview.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/common/yaml_util.hpp"
#include "src/scan/trajectory.hpp"
#include "viz/plot.hpp"

namespace boresight::scan {

namespace fs = std::filesystem;
using units::degToRad;
using units::radToDeg;

namespace {

std::string num(double v, int precision = 4) {
    std::ostringstream ss;
    ss.setf(std::ios::fixed);
    ss.precision(precision);
    ss << v;
    return ss.str();
}

/// Plot text: gnuplot's enhanced mode would read '_' as a subscript.
std::string plotText(std::string s) {
    for (char& c : s)
        if (c == '_') c = '-';
    return s;
}

viz::Series line(const std::string& label, std::vector<double> x, std::vector<double> y, const std::string& color,
                 double width = 1.5) {
    viz::Series s;
    s.label = label;
    s.x = std::move(x);
    s.y = std::move(y);
    s.color = color;
    s.lineWidth = width;
    return s;
}

}  // namespace

void writeScanPreview(const std::string& casePath, const std::string& outDir, const PreviewOptions& a) {
    if (!(a.limits.elMin < a.limits.elMax)) throw InputError("", "--el-min/--el-max", "--el-min must be below --el-max");
    const YamlNode root = YamlNode::loadFile(casePath);
    const YamlNode pose = root.at("pose");
    const double azPoseDeg = pose.getDoubleIn("azimuth_deg", 0.0, -540.0, 540.0);
    const double elPoseDeg = pose.getDoubleIn("elevation_deg", 0.0, 90.0);
    const ScanSpec spec = parseScanSpec(root.at("scan"));
    const AxisLimits limits = a.limits;

    std::unique_ptr<Trajectory> traj;
    std::vector<std::string> violations;
    if (a.allowInfeasible) {
        traj = makeTrajectoryUnchecked(spec, degToRad(azPoseDeg), degToRad(elPoseDeg));
        for (const auto& v : findAxisViolations(calcTrajectoryPeaks(*traj), limits))
            violations.push_back(formatViolation(v));
    } else {
        traj = makeTrajectory(spec, degToRad(azPoseDeg), degToRad(elPoseDeg), limits);
    }
    const TrajectoryPeaks pk = calcTrajectoryPeaks(*traj);
    const bool axisFile = spec.pattern == PatternKind::File &&
                          spec.file.frame == FileTrajectoryData::Frame::AxisAngles;
    ElevationRange range;
    if (!axisFile) range = findFeasibleElevations(*traj, limits);

    // Samples.
    const double T = traj->getDuration();
    const auto n = static_cast<std::size_t>(std::floor(T / a.dt)) + 1;
    std::vector<double> t, xel, elo, azr, elr, sky, aza, ela, skya, azj, elj;
    std::ostringstream csv;
    csv << "# boresight scan preview of " << casePath << "; " << traj->getPattern().describe() << "\n"
        << "t_s,az_deg,el_deg,az_rate_deg_s,el_rate_deg_s,az_acc_deg_s2,el_acc_deg_s2,az_jerk_deg_s3,el_jerk_deg_s3,"
           "xel_offset_deg,el_offset_deg,xel_rate_deg_s,el_offset_rate_deg_s,sky_speed_deg_s,sky_acc_deg_s2\n";
    csv.precision(10);
    for (std::size_t i = 0; i < n + 1; ++i) {
        const double ti = i < n ? static_cast<double>(i) * a.dt : T;
        if (i == n && ti - t.back() < 1e-9) break;
        const AxisCommand c = traj->at(ti);
        const double d = radToDeg(1.0);
        csv << ti << "," << c.az * d << "," << c.el * d << "," << c.azRate * d << "," << c.elRate * d << ","
            << c.azAcc * d << "," << c.elAcc * d << "," << c.azJerk * d << "," << c.elJerk * d << "," << c.xel * d
            << "," << c.elOffset * d << "," << c.xelRate * d << "," << c.elOffsetRate * d << "," << c.skySpeed * d
            << "," << c.skyAcc * d << "\n";
        t.push_back(ti);
        xel.push_back(c.xel * d), elo.push_back(c.elOffset * d);
        azr.push_back(c.azRate * d), elr.push_back(c.elRate * d), sky.push_back(c.skySpeed * d);
        aza.push_back(c.azAcc * d), ela.push_back(c.elAcc * d), skya.push_back(c.skyAcc * d);
        azj.push_back(c.azJerk * d), elj.push_back(c.elJerk * d);
    }
    fs::create_directories(outDir);
    const fs::path out(outDir);
    writeFileAtomic(out / "scan_trajectory.csv", csv.str());

    // Sky pattern: steady part, ramps and centre.
    const double tr = traj->getRampTime();
    const std::string description = traj->getPattern().describe();
    const std::string patternTitle = plotText(traj->getPattern().getName());
    viz::Panel skyPanel;
    skyPanel.title = plotText(description.substr(description.find(':') + 1));
    skyPanel.xLabel = "XEL offset [deg]";
    skyPanel.yLabel = "EL offset [deg]";
    skyPanel.equalAxes = true;
    skyPanel.legendPosition = "outside right top";
    {
        std::vector<double> rx, ry, sx, sy, ox, oy;
        for (std::size_t i = 0; i < t.size(); ++i) {
            // Each piece takes one sample beyond its end so that the line is unbroken.
            if (t[i] < tr + a.dt) rx.push_back(xel[i]), ry.push_back(elo[i]);
            if (t[i] > tr - a.dt && t[i] < T - tr + a.dt) sx.push_back(xel[i]), sy.push_back(elo[i]);
            if (t[i] > T - tr - a.dt) ox.push_back(xel[i]), oy.push_back(elo[i]);
        }
        if (!sx.empty()) skyPanel.series.push_back(line("scan", sx, sy, "#1f77b4", 1.0));
        skyPanel.series.push_back(line("ramp in", rx, ry, "#ff7f0e", 2.5));
        skyPanel.series.push_back(line("ramp out", ox, oy, "#2ca02c", 2.5));
        viz::Series c = line("centre", {0.0}, {0.0}, "#000000");
        c.style = viz::SeriesStyle::Points;
        skyPanel.series.push_back(c);
    }
    viz::Figure skyFig;
    skyFig.title = "Scan on the sky: " + patternTitle + ", centre AZ " + num(radToDeg(traj->getCentreAz()), 2) +
                   " deg, EL " + num(radToDeg(traj->getCentreEl()), 2) + " deg";
    skyFig.panels = {skyPanel};
    skyFig.widthPx = 1100;
    {  // Height from the pattern's aspect ratio (equal axes), within 450..1000 px.
        auto span = [](const std::vector<double>& v) {
            const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
            return std::max(*hi - *lo, 1e-9);
        };
        const double aspect = span(elo) / span(xel);
        skyFig.heightPx = static_cast<int>(std::clamp(220 + 820 * aspect, 450.0, 1000.0));
    }
    viz::writeFigure(skyFig, (out / "scan_sky").string());

    // Profiles with the limits as dashed lines in the colour of their quantity.
    auto panel = [&](const std::string& title, const std::string& unit, const std::vector<double>& az,
                     const std::vector<double>& el, const std::vector<double>* s, double azLim, double elLim,
                     double skyLim) {
        viz::Panel p;
        p.title = title;
        p.xLabel = "time [s]";
        p.yLabel = title + " [" + unit + "]";
        p.legendPosition = "outside right top";
        p.xRange = std::make_pair(0.0, T);
        p.series.push_back(line("azimuth", t, az, "#1f77b4"));
        p.series.push_back(line("elevation", t, el, "#d62728"));
        if (s) p.series.push_back(line("on sky", t, *s, "#2ca02c", 2.0));
        double top = 0;
        for (const auto* v : {&az, &el}) for (double x : *v) top = std::max(top, std::abs(x));
        auto limit = [&](double v, const std::string& label, const std::string& color, bool both) {
            if (!(v > 0)) return;
            top = std::max(top, v);
            viz::Series up = line(label + (both ? " ±" : " ") + num(v, 2), {0.0, T}, {v, v}, color, 1.2);
            up.dash = "dash";
            p.series.push_back(up);
            if (both) {
                viz::Series dn = line("", {0.0, T}, {-v, -v}, color, 1.2);
                dn.dash = "dash";
                p.series.push_back(dn);
            }
        };
        limit(azLim, "AZ limit", "#1f77b4", true);
        limit(elLim, "EL limit", "#d62728", true);
        limit(skyLim, "sky limit", "#2ca02c", false);
        if (!(azLim > 0) && !(elLim > 0) && !(skyLim > 0))  // keeps the panels' widths aligned
            p.series.push_back(line("(no limits given)", {0.0}, {std::nan("")}, "#ffffff"));
        p.yRange = std::make_pair(-1.15 * top, 1.15 * top);
        p.markers.push_back({true, tr, "ramps: " + num(tr, 1) + " s each"});
        p.markers.push_back({true, T - tr, ""});
        return p;
    };
    const double d = radToDeg(1.0);
    viz::Figure prof;
    prof.title = "Scan axis profiles: " + patternTitle + ", centre EL " + num(radToDeg(traj->getCentreEl()), 2) +
                 " deg (dashed: limits)";
    prof.panels.push_back(panel("rate", "deg/s", azr, elr, &sky, limits.azRate * d, limits.elRate * d,
                                spec.skyLimits.speed * d));
    prof.panels.push_back(panel("acceleration", "deg/s^2", aza, ela, &skya, limits.azAcc * d, limits.elAcc * d,
                                spec.skyLimits.acceleration * d));
    prof.panels.push_back(panel("jerk", "deg/s^3", azj, elj, nullptr, limits.azJerk * d, limits.elJerk * d, 0));
    prof.widthPx = 1400;
    viz::writeFigure(prof, (out / "scan_profiles").string());

    // Summary.
    using nlohmann::json;
    auto peakJson = [&](const Peak& p) { return json{{"value", p.value * d}, {"t_s", p.time}}; };
    json j;
    j["case"] = casePath;
    j["pattern"] = traj->getPattern().getName();
    j["description"] = traj->getPattern().describe();
    j["pose"] = {{"azimuth_deg", azPoseDeg}, {"elevation_deg", elPoseDeg}};
    j["centre"] = {{"azimuth_deg", radToDeg(traj->getCentreAz())}, {"elevation_deg", radToDeg(traj->getCentreEl())}};
    j["time_scale_s_per_unit_phase"] = traj->getTimeScale();
    j["repetition_period_s"] = traj->getRepetitionPeriod();
    j["pattern_length_unit_phase"] = traj->getPatternLength();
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
       << "Pattern: " << traj->getPattern().describe() << "  \n"
       << "Pose: AZ " << num(azPoseDeg, 3) << " deg, EL " << num(elPoseDeg, 3) << " deg; scan centre AZ "
       << num(radToDeg(traj->getCentreAz()), 3) << " deg, EL " << num(radToDeg(traj->getCentreEl()), 3) << " deg  \n"
       << "Feedforward: " << (spec.feedforward ? "on" : "off") << "\n\n"
       << "| quantity | value |\n|---|---|\n"
       << "| time scale | " << num(traj->getTimeScale(), 6) << " s per unit phase |\n"
       << "| repetition period | " << num(traj->getRepetitionPeriod(), 3) << " s |\n"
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
    else if (!axisFile)
        md << "No centre elevation is feasible with these axis limits.\n";
    if (!violations.empty()) {
        md << "\n**Refused by the axis limits at this elevation:**\n\n";
        for (const auto& v : violations) md << "- " << v << "\n";
    }
    md << "\nAxis limits: " << a.limitsSource << ". Files: scan_sky.svg/png, "
       << "scan_profiles.svg/png, scan_trajectory.csv, scan_summary.json.\n";
    writeFileAtomic(out / "scan_summary.md", md.str());

    std::cout << "Scan preview of " << casePath << ": " << traj->getPattern().describe() << "\n"
              << "  duration " << num(T, 2) << " s (ramps " << num(tr, 2) << " s), peak on-sky speed "
              << num(pk.skySpeed.value * d, 4) << " deg/s, acceleration " << num(pk.skyAcc.value * d, 4)
              << " deg/s^2, azimuth rate " << num(pk.azRate.value * d, 4) << " deg/s\n";
    if (!violations.empty()) std::cout << "  refused by the axis limits: " << violations.front() << "\n";
    std::cout << "  wrote " << (out / "scan_summary.md").string() << " and plots/CSV in " << outDir << "\n";
}

}  // namespace boresight::scan
