#include "src/linear/loop_report.hpp"

#include <cmath>
#include <sstream>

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
        double ph = std::arg(h[i]) * 180 / M_PI + offset;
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
        double ph = std::arg(h[i]) * 180 / M_PI + offset;
        if (i > 0) {
            while (ph - prev > 180) { ph -= 360; offset -= 360; }
            while (ph - prev < -180) { ph += 360; offset += 360; }
        }
        prev = ph;
        out.push_back(ph);
    }
    return out;
}

}  // namespace boresight::linear
