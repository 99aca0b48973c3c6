#include "viz/run_plots.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "src/common/error.hpp"
#include "src/common/format.hpp"
#include "src/common/units.hpp"
#include "viz/plot.hpp"

namespace boresight::viz {
namespace {

/// What the plot needs: time, and per axis (XEL, EL) and contribution
/// (total, control, residual, total after the pointing model) the channel in
/// rad with its static and dynamic value. The fourth is empty for a run
/// directory written before the pointing model (not drawn).
struct Trace {
    std::vector<double> t;
    std::array<std::array<std::vector<double>, 4>, 2> v;
    std::array<std::array<double, 4>, 2> staticRad{}, dynamicRad{};
    double statsStart = 0;
};

constexpr const char* kPalette3[3] = {"#1f77b4", "#ff7f0e", "#2ca02c"};   // total, control, residual

constexpr const char* kChannels[2][4] = {{"pe_xel", "ctrl_xel", "res_xel", "pe_corrected_xel"},
                                         {"pe_el", "ctrl_el", "res_el", "pe_corrected_el"}};

void plotTrace(const Trace& tr, const std::string& title, const std::string& basePath) {
    Figure fig;
    fig.title = title;
    const char* axisName[2] = {"XEL", "EL"};
    const char* what[4] = {"total", "control", "residual", "after pointing model"};
    for (int a = 0; a < 2; ++a) {
        Panel p;
        p.title = std::string(axisName[a]) + " pointing error about its mean";
        p.xLabel = "time [s]";
        p.yLabel = std::string(axisName[a]) + " [arcsec]";
        for (int k = 0; k < 4; ++k) {
            if (tr.v[a][k].empty()) continue;
            Series s;
            char label[160];
            // + 0.0 and the rounding check keep "-0.00" out of the legend.
            double st = units::radToArcsec(tr.staticRad[a][k]);
            if (std::fabs(st) < 0.005) st = 0.0;
            std::snprintf(label, sizeof label, "%s: dynamic %.3f\", static %.2f\"", what[k],
                          units::radToArcsec(tr.dynamicRad[a][k]), st + 0.0);
            s.label = label;
            s.lineWidth = k == 0 ? 1.6 : 1.1;
            if (k == 3) {
                s.color = "#000000";
                s.dash = "dash";
                s.lineWidth = 0.9;
            }
            const auto& v = tr.v[a][k];
            // Decimate to at most ~4000 points for readable vector output.
            const std::size_t step = std::max<std::size_t>(1, tr.t.size() / 4000);
            for (std::size_t i = 0; i < tr.t.size() && i < v.size(); i += step) {
                if (tr.t[i] < tr.statsStart) continue;
                s.x.push_back(tr.t[i]);
                s.y.push_back(units::radToArcsec(v[i] - tr.staticRad[a][k]));
            }
            p.series.push_back(s);
        }
        p.legendPosition = "top left";
        p.topHeadroom = 0.4;  // the legend sits above the curves
        fig.panels.push_back(p);
    }
    writeFigure(fig, basePath);
}

}  // namespace

void writePointingPlot(const sim::RunResult& run, const std::string& title, const std::string& basePath) {
    const sim::Recording& rec = run.recording;
    Trace tr;
    tr.t = rec.channel("t");
    tr.statsStart = run.statsStart;
    const sim::PointingStats* stats[4] = {&run.total, &run.control, &run.residual, &run.totalCorrected};
    for (int a = 0; a < 2; ++a)
        for (int k = 0; k < 4; ++k) {
            tr.v[a][k] = rec.channel(kChannels[a][k]);
            const sim::SeriesStats& s = a == 0 ? stats[k]->xel : stats[k]->el;
            tr.staticRad[a][k] = s.staticValue;
            tr.dynamicRad[a][k] = s.dynamic;
        }
    plotTrace(tr, title, basePath);
}

void writePointingPlot(const sim::RunDirectory& run, const std::string& title, const std::string& basePath) {
    Trace tr;
    tr.statsStart = run.summary.statsStart;
    const sim::RunSummary::Axes* stats[4] = {&run.summary.total, &run.summary.control, &run.summary.residual,
                                             &run.summary.totalCorrected};
    // A run directory from before the pointing model has no corrected channel.
    const bool corrected = run.hasChannel(kChannels[0][3]) && std::isfinite(run.summary.totalCorrected.el.dynamic);
    for (int a = 0; a < 2; ++a)
        for (int k = 0; k < (corrected ? 4 : 3); ++k) {
            const sim::SeriesStats& s = a == 0 ? stats[k]->xel : stats[k]->el;
            tr.staticRad[a][k] = s.staticValue;
            tr.dynamicRad[a][k] = s.dynamic;
            if (!std::isfinite(s.staticValue) || !std::isfinite(s.dynamic))
                throw InputError(run.summaryPath, "", "no pointing statistics (null in the summary: no samples "
                                                      "in the statistics window, or the run diverged)");
        }
    if (!std::isfinite(tr.statsStart))
        throw InputError(run.summaryPath, "statistics_window_s", "no statistics window (null)");
    tr.t = run.readChannel("t");
    for (int a = 0; a < 2; ++a)
        for (int k = 0; k < (corrected ? 4 : 3); ++k) tr.v[a][k] = run.readChannel(kChannels[a][k]);
    plotTrace(tr, title, basePath);
}

void writeSpectraPlot(const sim::RunResult& run, const std::string& title, const std::string& basePath) {
    writeSpectraPlot(run.spectra, run.modes, title, basePath);
}

void writeSpectraPlot(const sim::RunDirectory& run, const std::string& title, const std::string& basePath) {
    writeSpectraPlot(run.readSpectra(), run.summary.modes, title, basePath);
}

void writeSpectraPlot(const sim::RunSpectra& sp, const std::vector<sim::RunMode>& modes, const std::string& title,
                      const std::string& basePath) {
    if (sp.empty())
        throw InputError("", "spectra", "the run has no spectra (fewer than 32 samples in the statistics window)");
    const double fTop = sp.freqHz.back();
    std::string modeList;
    int listed = 0;
    for (const sim::RunMode& m : modes)
        if (m.frequencyHz > 0 && m.frequencyHz <= fTop && listed < 6)
            modeList += std::string(listed++ ? ", " : "") + formatGeneral(m.frequencyHz, 3);
    Figure fig;
    fig.title = title;
    const char* axisName[2] = {"XEL", "EL"};
    const char* what[4] = {"total", "control", "residual", "after pointing model"};
    const double a = units::radToArcsec(1.0);
    for (int ax = 0; ax < 2; ++ax) {
        Panel p;
        p.title = std::string(axisName[ax]) + " pointing error: PSD (solid) and cumulative RMS (dashed)";
        if (!modeList.empty()) p.title += "; grey: locked-rotor modes (" + modeList + (listed < 6 ? "" : ", ...") + " Hz)";
        p.xLabel = "frequency [Hz]";
        p.yLabel = "PSD [arcsec^2/Hz]";
        p.y2Label = "cumulative RMS [arcsec]";
        p.logX = p.logY = true;
        p.yFormat = "10^{%L}";
        p.xRange = std::make_pair(sp.freqHz[1], fTop);
        for (int k = 0; k < 3; ++k) {
            const int c = 2 * k + ax;   // pe_xel, pe_el, ctrl_xel, ctrl_el, res_xel, res_el
            Series psd, cum;
            psd.label = std::string(what[k]) + " PSD";
            cum.label = std::string(what[k]) + " cumulative RMS, " +
                        formatFixed(sp.cumulativeRms[c].back() * a, 3) + "\"";
            psd.color = cum.color = kPalette3[k];
            cum.dash = "dash";
            cum.rightAxis = true;
            psd.lineWidth = k == 0 ? 1.6 : 1.1;
            // Bins grouped about 1 % wide in frequency (every bin below 100 x
            // the resolution): a few hundred points per curve on the log axis.
            // The PSD is the group's mean, the cumulative RMS its value at the
            // group's last bin.
            for (std::size_t i = 1; i < sp.freqHz.size();) {
                const std::size_t end = std::min(sp.freqHz.size(), std::max(i + 1, i + i / 100));
                double f = 0, v = 0;
                for (std::size_t k = i; k < end; ++k) {
                    f += sp.freqHz[k];
                    v += sp.psd[c][k];
                }
                psd.x.push_back(f / double(end - i));
                psd.y.push_back(v / double(end - i) * a * a);
                cum.x.push_back(sp.freqHz[end - 1]);
                cum.y.push_back(sp.cumulativeRms[c][end - 1] * a);
                i = end;
            }
            p.series.push_back(std::move(psd));
            p.series.push_back(std::move(cum));
        }
        for (const sim::RunMode& m : modes)
            if (m.frequencyHz >= sp.freqHz[1] && m.frequencyHz <= fTop) p.markers.push_back({true, m.frequencyHz, ""});
        p.legendPosition = "bottom left";
        fig.panels.push_back(std::move(p));
    }
    writeFigure(fig, basePath);
}

}  // namespace boresight::viz
