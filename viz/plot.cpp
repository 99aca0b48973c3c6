#include "viz/plot.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/common/atomic_file.hpp"
#include "src/common/format.hpp"
#include "src/common/error.hpp"

namespace fs = std::filesystem;

namespace boresight::viz {
namespace {

const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                          "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string quote(const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') q += '\\';
        q += c;
    }
    return q + "\"";
}

std::string num(double v) {
    if (!std::isfinite(v)) return "NaN";
    return formatGeneral(v, 10);
}

int runGnuplot(const fs::path& script) {
    pid_t pid = ::fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        FILE* devnull = std::fopen("/dev/null", "w");
        if (devnull) ::dup2(::fileno(devnull), STDOUT_FILENO);
        ::execlp("gnuplot", "gnuplot", script.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string terminalLine(const std::string& kind, int w, int h) {
    if (kind == "svg")
        return "set terminal svg size " + std::to_string(w) + "," + std::to_string(h) +
               " dynamic enhanced font 'DejaVu Sans,13' background '#ffffff'";
    return "set terminal pngcairo size " + std::to_string(w) + "," + std::to_string(h) +
           " enhanced font 'DejaVu Sans,11' background '#ffffff'";
}

}  // namespace

bool gnuplotAvailable() {
    return std::system("command -v gnuplot >/dev/null 2>&1") == 0;
}

void writeFigure(const Figure& fig, const std::string& basePath) {
    if (fig.panels.empty()) throw RunError("plot " + basePath + ": figure has no panels");
    const fs::path base(basePath);
    const int w = fig.widthPx, h = fig.heightPx > 0 ? fig.heightPx : 420 * static_cast<int>(fig.panels.size()) + 40;

    // Data: one gnuplot index block per series.
    std::ostringstream data;
    int block = 0;
    std::vector<std::vector<int>> blockOf(fig.panels.size());
    for (std::size_t p = 0; p < fig.panels.size(); ++p) {
        for (const Series& s : fig.panels[p].series) {
            if (s.x.size() != s.y.size())
                throw RunError("plot " + basePath + ": series '" + s.label + "' has x and y of different lengths");
            const bool spread = s.style == SeriesStyle::ErrorBars || s.style == SeriesStyle::Band;
            if (spread && (s.yLow.size() != s.y.size() || s.yHigh.size() != s.y.size()))
                throw RunError("plot " + basePath + ": series '" + s.label + "' needs yLow/yHigh of its length");
            data << "# " << s.label << "\n";
            for (std::size_t i = 0; i < s.x.size(); ++i) {
                data << num(s.x[i]) << " " << num(s.y[i]);
                if (spread) data << " " << num(s.yLow[i]) << " " << num(s.yHigh[i]);
                data << "\n";
            }
            data << "\n\n";
            blockOf[p].push_back(block++);
        }
    }
    const fs::path datPath = base.string() + ".dat";
    writeFileAtomic(datPath, data.str());

    auto body = [&](const std::string& kind) {
        std::ostringstream gp;
        gp << "set encoding utf8\n";
        if (fig.panels.size() > 1 || !fig.title.empty())
            gp << "set multiplot layout " << fig.panels.size() << ",1"
               << (fig.title.empty() ? "" : " title " + quote(fig.title) + " font ',14'") << "\n";
        for (std::size_t p = 0; p < fig.panels.size(); ++p) {
            const Panel& pn = fig.panels[p];
            int colorIndex = 0;  // same series order, same colours in every panel
            gp << "reset\n";
            gp << "set grid xtics ytics mxtics mytics lc rgb '#dddddd' lw 1, lc rgb '#eeeeee' lw 0.5\n";
            gp << "set border lc rgb '#555555'\n";
            gp << "set key " << pn.legendPosition << " opaque box lc rgb '#cccccc' samplen 2.5\n";
            if (!pn.title.empty()) gp << "set title " << quote(pn.title) << "\n";
            gp << "set xlabel " << quote(pn.xLabel) << "\n";
            gp << "set ylabel " << quote(pn.yLabel) << "\n";
            if (!pn.y2Label.empty()) gp << "set y2label " << quote(pn.y2Label) << "\nset y2tics\nset ytics nomirror\n";
            if (pn.logX) gp << "set logscale x\nset mxtics 10\n";
            if (pn.logY) gp << "set logscale y\n";
            if (!pn.yTicLabels.empty()) {
                gp << "set ytics (";
                for (std::size_t t = 0; t < pn.yTicLabels.size(); ++t)
                    gp << (t ? ", " : "") << quote(pn.yTicLabels[t].second) << " " << num(pn.yTicLabels[t].first);
                gp << ")\nset grid noytics\n";
            }
            if (!pn.yFormat.empty()) gp << "set format y " << quote(pn.yFormat) << "\n";
            if (pn.topHeadroom > 0 && !pn.yRange) gp << "set offsets 0, 0, graph " << num(pn.topHeadroom) << ", 0\n";
            if (pn.xRange) gp << "set xrange [" << num(pn.xRange->first) << ":" << num(pn.xRange->second) << "]\n";
            if (pn.yRange) gp << "set yrange [" << num(pn.yRange->first) << ":" << num(pn.yRange->second) << "]\n";
            if (pn.equalAxes) gp << "set size ratio -1\n";
            int m = 0;
            for (const Marker& mk : pn.markers) {
                ++m;
                if (mk.vertical)
                    gp << "set arrow " << m << " from " << num(mk.value) << ", graph 0 to " << num(mk.value)
                       << ", graph 1 nohead lc rgb '#888888' dt 2\n";
                else
                    gp << "set arrow " << m << " from graph 0, first " << num(mk.value) << " to graph 1, first "
                       << num(mk.value) << " nohead lc rgb '#888888' dt 2\n";
                if (!mk.label.empty()) {
                    if (mk.vertical)
                        gp << "set label " << m << " " << quote(mk.label) << " at " << num(mk.value)
                           << ", graph 0.95 offset 0.5,0 tc rgb '#666666'\n";
                    else
                        gp << "set label " << m << " " << quote(mk.label) << " at graph 0.02, first " << num(mk.value)
                           << " offset 0,0.6 tc rgb '#666666'\n";
                }
            }
            if (pn.series.empty()) {
                gp << "set label 999 'no data' at graph 0.5, graph 0.5 center\nplot NaN notitle\n";
                continue;
            }
            gp << "plot ";
            for (std::size_t k = 0; k < pn.series.size(); ++k) {
                const Series& s = pn.series[k];
                const std::string color = s.color.empty() ? kPalette[colorIndex++ % 10] : s.color;
                const std::string lw = num(s.lineWidth);
                const std::string dt = s.dash.empty() ? "" : " dt 2";
                const std::string axes = s.rightAxis ? " axes x1y2" : "";
                if (k) gp << ", \\\n     ";
                gp << quote(datPath.filename().string()) << " index " << blockOf[p][k];
                switch (s.style) {
                    case SeriesStyle::Lines:
                        gp << " using 1:2" << axes << " with lines lw " << lw << dt << " lc rgb '" << color << "'";
                        break;
                    case SeriesStyle::Points:
                        gp << " using 1:2" << axes << " with points pt 7 ps 0.8 lc rgb '" << color << "'";
                        break;
                    case SeriesStyle::LinesPoints:
                        gp << " using 1:2" << axes << " with linespoints lw " << lw << dt << " pt 7 ps 0.8 lc rgb '"
                           << color << "'";
                        break;
                    case SeriesStyle::ErrorBars:
                        gp << " using 1:2:3:4" << axes << " with yerrorlines lw " << lw << dt << " pt 7 ps 0.8 lc rgb '"
                           << color << "'";
                        break;
                    case SeriesStyle::HorizontalBars:
                        gp << " using (0.5*$1):2:($1<0?$1:0):($1<0?0:$1):($2-0.16):($2+0.16)" << axes
                           << " with boxxyerror fs solid 0.7 noborder lc rgb '" << color << "'";
                        break;
                    case SeriesStyle::Band:
                        gp << " using 1:3:4" << axes << " with filledcurves fs transparent solid 0.2 noborder lc rgb '"
                           << color << "' notitle, \\\n     " << quote(datPath.filename().string()) << " index "
                           << blockOf[p][k] << " using 1:2" << axes << " with lines lw " << lw << dt << " lc rgb '"
                           << color << "'";
                        break;
                }
                gp << " title " << (s.label.empty() ? std::string("''") : quote(s.label));
            }
            gp << "\n";
        }
        if (fig.panels.size() > 1 || !fig.title.empty()) gp << "unset multiplot\n";
        return gp.str();
    };

    // gnuplot resolves the data file relative to its working directory: run
    // scripts with paths relative to the output folder.
    const fs::path dir = base.parent_path().empty() ? fs::path(".") : base.parent_path();
    AtomicFile svg(base.string() + ".svg"), png(base.string() + ".png");
    std::ostringstream script;
    script << "cd " << quote(fs::absolute(dir).string()) << "\n";
    script << terminalLine("svg", w, h) << "\nset output " << quote(fs::absolute(svg.tempPath()).string()) << "\n"
           << body("svg") << "set output\n";
    script << terminalLine("png", w, h) << "\nset output " << quote(fs::absolute(png.tempPath()).string()) << "\n"
           << body("png") << "set output\n";
    const fs::path gpPath = base.string() + ".gp";
    writeFileAtomic(gpPath, script.str());
    const int rc = runGnuplot(gpPath);
    if (rc == 127) throw RunError("plot " + basePath + ": gnuplot not found (install gnuplot-nox)");
    if (rc != 0) throw RunError("plot " + basePath + ": gnuplot failed (exit " + std::to_string(rc) + "), script " + gpPath.string());
    svg.commit();
    png.commit();
    // The committed script should reproduce the images under their final names.
    std::string final = script.str();
    auto replace = [&](const std::string& from, const std::string& to) {
        auto pos = final.find(from);
        if (pos != std::string::npos) final.replace(pos, from.size(), to);
    };
    replace(quote(fs::absolute(svg.tempPath()).string()), quote(fs::absolute(svg.targetPath()).string()));
    replace(quote(fs::absolute(png.tempPath()).string()), quote(fs::absolute(png.targetPath()).string()));
    writeFileAtomic(gpPath, final);
}

}  // namespace boresight::viz
