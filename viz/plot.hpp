#pragma once
// The one plotting module: every command that draws builds a Figure and calls
// writeFigure(). Rendering is done by gnuplot (gnuplot-nox, headless cairo
// terminals) from data files written next to the images, so every plot can be
// regenerated or restyled from its .dat/.gp files.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace boresight::viz {

/// HorizontalBars: a bar from x = 0 to x at height y (tornado charts).
enum class SeriesStyle { Lines, Points, LinesPoints, ErrorBars, Band, HorizontalBars };

/// One curve. For ErrorBars and Band, yLow/yHigh give the spread around y.
struct Series {
    std::string label;
    std::vector<double> x, y;
    std::vector<double> yLow, yHigh;
    SeriesStyle style = SeriesStyle::Lines;
    bool rightAxis = false;     // plot against the y2 axis
    double lineWidth = 1.5;
    std::string color;          // "" = palette; else "#rrggbb"
    std::string dash;           // "" solid; e.g. "dash"
};

/// A horizontal or vertical marker line with a label (targets, limits).
struct Marker {
    bool vertical = false;
    double value = 0;
    std::string label;
};

struct Panel {
    std::string title;
    std::string xLabel, yLabel, y2Label;   // include units, e.g. "frequency [Hz]"
    bool logX = false, logY = false;
    std::vector<std::pair<double, std::string>> yTicLabels;   // named y tics (replace the numbers)
    std::string yFormat;                   // gnuplot tic format of y, e.g. "10^{%L}"; "" = gnuplot's choice
    std::optional<std::pair<double, double>> xRange, yRange;
    bool equalAxes = false;                // 1:1 aspect (sky patterns)
    std::vector<Series> series;
    std::vector<Marker> markers;
    std::string legendPosition = "top right";  // gnuplot key position words
    double topHeadroom = 0;                // empty space above the data, fraction of the plot height (room for an inside legend)
};

/// Panels are stacked vertically and share the width.
struct Figure {
    std::string title;
    std::vector<Panel> panels;
    int widthPx = 1100;
    int heightPx = 0;                      // 0: 420 px per panel
};

/// Write `<base>.svg` and `<base>.png` (plus `<base>.gp` and `<base>.dat`,
/// the gnuplot script and data). Atomic: on failure no image appears under
/// the final names. Throws RunError if gnuplot is missing or fails.
void writeFigure(const Figure& figure, const std::string& basePath);

/// True if the gnuplot executable is available.
bool gnuplotAvailable();

}  // namespace boresight::viz
