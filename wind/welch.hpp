#pragma once
// Welch power spectral density estimate (Welch 1967): Hann-windowed segments
// with 50 % overlap, mean removed per segment, periodograms averaged.
// One-sided density in (unit)^2/Hz, so that the sum of psd * df over
// 0..Nyquist is the variance of the (windowed) signal. Also log-band averaging
// for comparing estimates with model spectra. See docs/wind-data.md.
#include <cstddef>
#include <vector>

namespace boresight::wind {

struct WelchPsd {
    std::vector<double> freqHz;  ///< k * rate / segmentLength, k = 0..segmentLength/2
    std::vector<double> psd;     ///< one-sided PSD, (unit of x)^2 / Hz
    std::size_t segmentLength = 0;
    std::size_t segmentsUsed = 0;     ///< segments averaged
    std::size_t segmentsSkipped = 0;  ///< segments left out because they contain NaN/Inf samples
};

/// What is subtracted from each segment before windowing.
enum class SegmentMean {
    Remove,  ///< the segment's own mean (wind data: slow drift between segments is not turbulence)
    Keep     ///< nothing: the caller removed the mean of the whole series, so content slower than a
             ///< segment stays in the lowest bins and the PSD integrates to the whole variance
};

/// Welch PSD of x sampled at rateHz, segments of segmentLength samples
/// (periodic Hann window w_j = 0.5 (1 - cos(2 pi j / L))), hop L/2.
/// Segments containing a non-finite sample are skipped (counted). Scaling:
/// P_k = c_k |X_k|^2 / (rate * sum w_j^2), c_k = 2 except at 0 and Nyquist.
/// Throws InputError("", "Welch PSD", ...) if segmentLength < 8, exceeds the
/// series length, rateHz <= 0, or no segment is finite.
WelchPsd calcWelchPsd(const std::vector<double>& x, double rateHz, std::size_t segmentLength,
                      SegmentMean mean = SegmentMean::Remove);

/// Mean of values over logarithmically spaced frequency bands.
struct BandAverage {
    double lowHz = 0, highHz = 0;  ///< band edges: [lowHz, highHz)
    double centreHz = 0;           ///< geometric centre
    std::size_t bins = 0;          ///< frequencies that fell in the band
    double mean = 0;               ///< arithmetic mean of the values in the band (NaN if no bin)
};

/// Split [fLowHz, fHighHz) into bands with bandsPerDecade bands per decade
/// (the last band ends at fHighHz) and average `values` given at `freqHz`.
/// Throws InputError if the sizes differ, fLowHz <= 0, fHighHz <= fLowHz or
/// bandsPerDecade <= 0.
std::vector<BandAverage> calcLogBandAverages(const std::vector<double>& freqHz, const std::vector<double>& values,
                                             double fLowHz, double fHighHz, double bandsPerDecade);

}  // namespace boresight::wind
