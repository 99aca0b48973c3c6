#include "src/sim/spectra.hpp"

#include <cmath>
#include <stdexcept>

#include "wind/welch.hpp"

namespace boresight::sim {

const std::array<std::string, kSpectrumChannels>& spectrumChannelNames() {
    static const std::array<std::string, kSpectrumChannels> names = {"pe_xel",   "pe_el",   "ctrl_xel",
                                                                     "ctrl_el", "res_xel", "res_el"};
    return names;
}

std::size_t spectrumSegmentLength(std::size_t n) {
    if (n < 32) return 0;
    std::size_t L = 8;
    while (2 * L <= n / 4 && 2 * L <= kMaxSpectrumSegment) L *= 2;
    return L;
}

RunSpectra calcRunSpectra(const std::vector<double>& t, const std::array<std::vector<double>, kSpectrumChannels>& x) {
    RunSpectra r;
    const std::size_t n = t.size();
    for (const auto& v : x)
        if (v.size() != n) throw std::invalid_argument("calcRunSpectra: series differ in length");
    const std::size_t L = spectrumSegmentLength(n);
    if (L == 0 || !(t.back() > t.front())) return r;
    for (const auto& v : x)
        for (double s : v)
            if (!std::isfinite(s)) return r;
    r.sampleRateHz = double(n - 1) / (t.back() - t.front());
    r.samples = n;
    r.segmentLength = L;
    std::vector<double> y(n);
    for (int c = 0; c < kSpectrumChannels; ++c) {
        double mean = 0;
        for (double s : x[c]) mean += s;
        mean /= double(n);
        double meanSquare = 0;
        for (std::size_t i = 0; i < n; ++i) {
            y[i] = x[c][i] - mean;
            meanSquare += y[i] * y[i];
        }
        meanSquare /= double(n);
        wind::WelchPsd w = wind::calcWelchPsd(y, r.sampleRateHz, L, wind::SegmentMean::Keep);
        const double df = r.sampleRateHz / double(L);
        double integral = 0;
        for (double p : w.psd) integral += p * df;
        // A constant series (no dynamic part): nothing to scale.
        const double scale = integral > 0 ? meanSquare / integral : 1.0;
        r.welchScale[c] = scale;
        r.psd[c] = std::move(w.psd);
        r.cumulativeRms[c].resize(r.psd[c].size());
        double sum = 0;
        for (std::size_t k = 0; k < r.psd[c].size(); ++k) {
            r.psd[c][k] *= scale;
            sum += r.psd[c][k] * df;
            r.cumulativeRms[c][k] = std::sqrt(sum);
        }
        if (c == 0) {
            r.freqHz = std::move(w.freqHz);
            r.segments = w.segmentsUsed;
        }
    }
    return r;
}

}  // namespace boresight::sim
