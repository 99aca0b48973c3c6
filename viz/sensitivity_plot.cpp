#include "viz/sensitivity_plot.hpp"

#include <algorithm>
#include <cmath>

#include "src/common/format.hpp"
#include "viz/plot.hpp"

namespace boresight::viz {

namespace {

/// A parameter path as literal text in gnuplot's enhanced mode (_ @ ^ { } & ~ are markup there).
std::string literal(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '_' || c == '@' || c == '^' || c == '{' || c == '}' || c == '&' || c == '~') out += '\\';
        out += c;
    }
    return out;
}

}  // namespace

void writeTornadoPlot(const sim::SensitivityResult& r, const std::string& basePath) {
    Figure fig;
    fig.title = r.caseName + ": elasticity of the dynamic pointing error, d ln(PE) / d ln(p) (step " +
                formatShortest(100 * r.step) + " %, " + sim::solverName(r.solver) + " solver)";
    const int n = static_cast<int>(r.rows.size());
    fig.heightPx = std::max(300, 120 + 50 * n);
    Panel p;
    p.xLabel = "elasticity";
    const char* axis[2] = {"XEL", "EL"};
    const char* color[2] = {"#1f77b4", "#d62728"};
    double widest = 0;
    for (int a = 0; a < 2; ++a) {
        Series s;
        s.label = axis[a];
        s.style = SeriesStyle::HorizontalBars;
        s.color = color[a];
        for (int i = 0; i < n; ++i) {
            const double e = r.rows[static_cast<std::size_t>(i)].elasticity[a];
            s.x.push_back(std::isfinite(e) ? e : 0.0);
            s.y.push_back(double(n - i) + (a == 0 ? 0.18 : -0.18));   // rank 1 at the top
            widest = std::max(widest, std::abs(s.x.back()));
        }
        p.series.push_back(std::move(s));
    }
    for (int i = 0; i < n; ++i)
        p.yTicLabels.push_back({double(n - i), literal(r.rows[static_cast<std::size_t>(i)].param)});
    p.yRange = std::make_pair(0.4, double(n) + 0.6);
    const double w = widest > 0 ? 1.15 * widest : 1.0;
    p.xRange = std::make_pair(-w, w);
    p.markers.push_back({true, 0.0, ""});
    p.legendPosition = "top right";
    fig.panels.push_back(std::move(p));
    writeFigure(fig, basePath);
}

}  // namespace boresight::viz
