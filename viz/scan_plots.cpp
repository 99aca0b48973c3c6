#include "viz/scan_plots.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

#include "src/common/format.hpp"
#include "src/common/units.hpp"
#include "viz/plot.hpp"

namespace boresight::viz {

namespace fs = std::filesystem;
using units::radToDeg;

namespace {

std::string num(double v, int precision = 4) { return formatFixed(v, precision); }

/// Plot text: gnuplot's enhanced mode would read '_' as a subscript.
std::string plotText(std::string s) {
    for (char& c : s)
        if (c == '_') c = '-';
    return s;
}

Series line(const std::string& label, std::vector<double> x, std::vector<double> y, const std::string& color,
            double width = 1.5) {
    Series s;
    s.label = label;
    s.x = std::move(x);
    s.y = std::move(y);
    s.color = color;
    s.lineWidth = width;
    return s;
}

}  // namespace

void writeScanPreviewPlots(const scan::ScanPreview& preview, const std::string& outDir) {
    using scan::AxisCommand;
    const scan::PreviewOptions& a = preview.options;
    const scan::ScanSpec& spec = preview.spec;
    const scan::AxisLimits& limits = a.limits;
    const scan::Trajectory& traj = *preview.trajectory;
    const double T = traj.getDuration();
    const std::vector<double>& t = preview.time;
    // Degrees for the plots, as in the CSV.
    std::vector<double> xel, elo, azr, elr, sky, aza, ela, skya, azj, elj;
    for (const AxisCommand& c : preview.commands) {
        const double d = radToDeg(1.0);
        xel.push_back(c.xel * d), elo.push_back(c.elOffset * d);
        azr.push_back(c.azRate * d), elr.push_back(c.elRate * d), sky.push_back(c.skySpeed * d);
        aza.push_back(c.azAcc * d), ela.push_back(c.elAcc * d), skya.push_back(c.skyAcc * d);
        azj.push_back(c.azJerk * d), elj.push_back(c.elJerk * d);
    }
    fs::create_directories(outDir);
    const fs::path out(outDir);

    // Sky pattern: steady part, ramps and centre.
    const double tr = traj.getRampTime();
    const std::string description = traj.getPattern().describe();
    const std::string patternTitle = plotText(traj.getPattern().getName());
    Panel skyPanel;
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
        Series c = line("centre", {0.0}, {0.0}, "#000000");
        c.style = SeriesStyle::Points;
        skyPanel.series.push_back(c);
    }
    Figure skyFig;
    skyFig.title = "Scan on the sky: " + patternTitle + ", centre AZ " + num(radToDeg(traj.getCentreAz()), 2) +
                   " deg, EL " + num(radToDeg(traj.getCentreEl()), 2) + " deg";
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
    writeFigure(skyFig, (out / "scan_sky").string());

    // Profiles with the limits as dashed lines in the colour of their quantity.
    auto panel = [&](const std::string& title, const std::string& unit, const std::vector<double>& az,
                     const std::vector<double>& el, const std::vector<double>* s, double azLim, double elLim,
                     double skyLim) {
        Panel p;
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
            Series up = line(label + (both ? " ±" : " ") + num(v, 2), {0.0, T}, {v, v}, color, 1.2);
            up.dash = "dash";
            p.series.push_back(up);
            if (both) {
                Series dn = line("", {0.0, T}, {-v, -v}, color, 1.2);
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
    Figure prof;
    prof.title = "Scan axis profiles: " + patternTitle + ", centre EL " + num(radToDeg(traj.getCentreEl()), 2) +
                 " deg (dashed: limits)";
    prof.panels.push_back(panel("rate", "deg/s", azr, elr, &sky, limits.azRate * d, limits.elRate * d,
                                spec.skyLimits.speed * d));
    prof.panels.push_back(panel("acceleration", "deg/s^2", aza, ela, &skya, limits.azAcc * d, limits.elAcc * d,
                                spec.skyLimits.acceleration * d));
    prof.panels.push_back(panel("jerk", "deg/s^3", azj, elj, nullptr, limits.azJerk * d, limits.elJerk * d, 0));
    prof.widthPx = 1400;
    writeFigure(prof, (out / "scan_profiles").string());
}

}  // namespace boresight::viz
