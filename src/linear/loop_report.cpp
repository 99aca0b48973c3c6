#include "src/linear/loop_report.hpp"

#include <cmath>
#include <sstream>

#include "src/common/format.hpp"
#include "src/common/units.hpp"

namespace boresight::linear {

nlohmann::json marginsJson(const LoopAnalysis& a, double elevationDeg) {
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf")); };
    nlohmann::json gc = nlohmann::json::array(), pc = nlohmann::json::array();
    for (const auto& c : a.margins.gainCrossovers) gc.push_back({{"frequency_hz", c.frequencyHz}, {"phase_margin_deg", c.value}});
    for (const auto& c : a.margins.phaseCrossovers) pc.push_back({{"frequency_hz", c.frequencyHz}, {"gain_margin_db", c.value}});
    return {{"axis", a.axis},
            {"elevation_deg", elevationDeg},
            {"phase_margin_deg", num(a.margins.phaseMarginDeg)},
            {"gain_margin_db", num(a.margins.gainMarginDb)},
            {"bandwidth_hz", num(a.bandwidthHz)},
            {"crossover_hz", num(a.margins.gainCrossoverHz)},
            {"phase_crossover_hz", num(a.margins.phaseCrossoverHz)},
            {"gain_crossovers", gc},
            {"phase_crossovers", pc},
            {"closed_loop_stable", lti::isStable(a.closed.closedLoop)}};
}

std::string csvResponse(const std::vector<double>& f, const std::vector<std::complex<double>>& h) {
    std::ostringstream ss;
    ss.precision(10);
    ss << "f_hz,magnitude_db,phase_deg\n";
    double prev = 0, offset = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
        double ph = units::radToDeg(std::arg(h[i])) + offset;
        if (i > 0) {  // unwrap
            while (ph - prev > 180) { ph -= 360; offset -= 360; }
            while (ph - prev < -180) { ph += 360; offset += 360; }
        }
        prev = ph;
        ss << f[i] << "," << 20 * std::log10(std::abs(h[i])) << "," << ph << "\n";
    }
    return ss.str();
}

std::vector<double> unwrappedPhase(const std::vector<std::complex<double>>& h) {
    std::vector<double> out;
    double offset = 0, prev = 0;
    for (std::size_t i = 0; i < h.size(); ++i) {
        double ph = units::radToDeg(std::arg(h[i])) + offset;
        if (i > 0) {
            while (ph - prev > 180) { ph -= 360; offset -= 360; }
            while (ph - prev < -180) { ph += 360; offset += 360; }
        }
        prev = ph;
        out.push_back(ph);
    }
    return out;
}

const LoopAnalysis& MarginsTable::at(const std::string& axis, std::size_t elevationIndex) const {
    return axis == "az" ? az.at(elevationIndex) : el.at(elevationIndex);
}

MarginsTable calcMarginsTable(const model::BuiltSystem& sys, const control::ControlConfig& control,
                              const std::vector<double>& elevationsDeg, double azimuthDeg,
                              const LoopAnalysisOptions& opt) {
    MarginsTable t;
    t.elevationsDeg = elevationsDeg;
    t.azimuthDeg = azimuthDeg;
    for (double el : elevationsDeg) {
        const ServoPlant plant =
            buildServoPlant(sys, control, {units::degToRad(azimuthDeg), units::degToRad(el)});
        t.az.push_back(analyzeAxisLoop(sys, plant, control, "az", opt));
        t.el.push_back(analyzeAxisLoop(sys, plant, control, "el", opt));
    }
    return t;
}

const std::vector<MarginMetric>& marginMetrics() {
    static const std::vector<MarginMetric> metrics = {
        {"phase margin", "deg", 1, [](const LoopAnalysis& a) { return a.margins.phaseMarginDeg; }},
        {"gain margin", "dB", 1, [](const LoopAnalysis& a) { return a.margins.gainMarginDb; }},
        {"bandwidth", "Hz", 2, [](const LoopAnalysis& a) { return a.bandwidthHz; }},
        {"crossover", "Hz", 2, [](const LoopAnalysis& a) { return a.margins.gainCrossoverHz; }},
    };
    return metrics;
}

std::string marginsMarkdown(const MarginsTable& t, MarginsLayout layout) {
    const bool unitsInCells = layout == MarginsLayout::UnitsInCells;
    std::ostringstream md;
    md << "| metric |";
    for (const char* axis : {"AZ", "EL"})
        for (double el : t.elevationsDeg) md << " " << axis << " @EL" << formatGeneral(el) << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < 2 * t.elevationsDeg.size(); ++i) md << "---|";
    md << "\n";
    for (const MarginMetric& m : marginMetrics()) {
        if (!unitsInCells && m.name == "crossover") continue;  // the tour's table has three rows
        if (unitsInCells) md << "| " << (m.name == "bandwidth" ? "position-loop bandwidth" : m.name) << " |";
        else md << "| " << m.name << " [" << m.unit << "] |";
        for (const char* axis : {"az", "el"})
            for (std::size_t i = 0; i < t.elevationsDeg.size(); ++i) {
                const double v = m.get(t.at(axis, i));
                std::string cell;
                if (!unitsInCells) cell = formatFixed(v, m.decimals, true);
                else if (!std::isfinite(v)) cell = v > 0 ? "inf" : "n/a";
                else cell = formatFixed(v, m.decimals) + " " + m.unit;
                md << " " << cell << " |";
            }
        md << "\n";
    }
    return md.str();
}

}  // namespace boresight::linear
