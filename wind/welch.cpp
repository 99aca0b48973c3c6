#include "wind/welch.hpp"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>

#include "src/common/error.hpp"
#include "src/common/units.hpp"

namespace boresight::wind {

WelchPsd calcWelchPsd(const std::vector<double>& x, double rateHz, std::size_t L, SegmentMean segmentMean) {
    if (!(rateHz > 0) || !std::isfinite(rateHz)) throw InputError("", "Welch PSD", "sampling rate must be positive");
    if (L < 8) throw InputError("", "Welch PSD", "segment length must be at least 8 samples");
    if (L > x.size())
        throw InputError("", "Welch PSD",
                         "segment length " + std::to_string(L) + " exceeds the series length " +
                             std::to_string(x.size()));
    WelchPsd r;
    r.segmentLength = L;
    const std::size_t nf = L / 2 + 1;
    r.freqHz.resize(nf);
    for (std::size_t k = 0; k < nf; ++k) r.freqHz[k] = double(k) * rateHz / double(L);
    r.psd.assign(nf, 0.0);
    std::vector<double> win(L);
    double sumW2 = 0;
    for (std::size_t j = 0; j < L; ++j) {
        win[j] = 0.5 * (1.0 - std::cos(2.0 * units::kPi * double(j) / double(L)));
        sumW2 += win[j] * win[j];
    }
    Eigen::FFT<double> fft;
    std::vector<std::complex<double>> in(L), out(L);
    const std::size_t hop = L / 2;
    for (std::size_t s = 0; s + L <= x.size(); s += hop) {
        bool finite = true;
        double mean = 0;
        for (std::size_t j = 0; j < L; ++j) {
            if (!std::isfinite(x[s + j])) {
                finite = false;
                break;
            }
            mean += x[s + j];
        }
        if (!finite) {
            ++r.segmentsSkipped;
            continue;
        }
        mean = segmentMean == SegmentMean::Remove ? mean / double(L) : 0.0;
        for (std::size_t j = 0; j < L; ++j) in[j] = {(x[s + j] - mean) * win[j], 0.0};
        fft.fwd(out.data(), in.data(), static_cast<Eigen::Index>(L));
        for (std::size_t k = 0; k < nf; ++k) r.psd[k] += std::norm(out[k]);
        ++r.segmentsUsed;
    }
    if (r.segmentsUsed == 0)
        throw InputError("", "Welch PSD", "every segment contains missing (non-finite) samples");
    const double scale = 1.0 / (rateHz * sumW2 * double(r.segmentsUsed));
    for (std::size_t k = 0; k < nf; ++k) {
        const bool edge = k == 0 || (L % 2 == 0 && k == L / 2);
        r.psd[k] *= scale * (edge ? 1.0 : 2.0);
    }
    return r;
}

std::vector<BandAverage> calcLogBandAverages(const std::vector<double>& f, const std::vector<double>& v, double lo,
                                             double hi, double perDecade) {
    if (f.size() != v.size()) throw InputError("", "band averages", "frequency and value arrays differ in size");
    if (!(lo > 0) || !(hi > lo) || !(perDecade > 0))
        throw InputError("", "band averages", "need 0 < low < high and a positive number of bands per decade");
    const std::size_t nb = static_cast<std::size_t>(std::ceil(std::log10(hi / lo) * perDecade - 1e-9));
    std::vector<BandAverage> bands(nb);
    for (std::size_t b = 0; b < nb; ++b) {
        bands[b].lowHz = lo * std::pow(10.0, double(b) / perDecade);
        bands[b].highHz = b + 1 == nb ? hi : lo * std::pow(10.0, double(b + 1) / perDecade);
        bands[b].centreHz = std::sqrt(bands[b].lowHz * bands[b].highHz);
    }
    std::vector<double> sum(nb, 0.0);
    for (std::size_t i = 0; i < f.size(); ++i) {
        if (!(f[i] >= lo && f[i] < hi)) continue;
        std::size_t b = static_cast<std::size_t>(std::floor(std::log10(f[i] / lo) * perDecade));
        if (b >= nb) b = nb - 1;
        // Guard the edges against rounding of log10.
        while (b > 0 && f[i] < bands[b].lowHz) --b;
        while (b + 1 < nb && f[i] >= bands[b].highHz) ++b;
        sum[b] += v[i];
        ++bands[b].bins;
    }
    for (std::size_t b = 0; b < nb; ++b)
        bands[b].mean = bands[b].bins ? sum[b] / double(bands[b].bins) : std::nan("");
    return bands;
}

}  // namespace boresight::wind
