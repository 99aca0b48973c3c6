#pragma once
// Spectra of a run's pointing error (docs/case-format.md, "Spectra"): the
// one-sided Welch PSD and the cumulative RMS against frequency of the total
// pointing error, its control and its residual part, XEL and EL, over the
// statistics window; and the structure's modes at the case pose that the
// plot marks.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace boresight::sim {

inline constexpr int kSpectrumChannels = 6;

/// pe_xel, pe_el, ctrl_xel, ctrl_el, res_xel, res_el: the order of the
/// statistics samples (RunRecorder::statX) and of RunSpectra's arrays.
const std::array<std::string, kSpectrumChannels>& spectrumChannelNames();

/// Longest segment the spectra use: 2^14 samples (82 s at 200 Hz).
inline constexpr std::size_t kMaxSpectrumSegment = 16384;

struct RunSpectra {
    double sampleRateHz = 0;          // of the statistics samples (the control rate)
    std::size_t samples = 0;          // statistics samples analysed
    std::size_t segmentLength = 0;    // Welch segment, samples (a power of two)
    std::size_t segments = 0;         // segments averaged
    std::vector<double> freqHz;       // k * rate / segmentLength, k = 0 .. segmentLength / 2
    std::array<std::vector<double>, kSpectrumChannels> psd;            // one-sided, rad^2/Hz
    std::array<std::vector<double>, kSpectrumChannels> cumulativeRms;  // rad: sqrt(sum of psd df up to f)
    /// Mean square of the window over the integral of the raw Welch estimate:
    /// the factor applied to the PSD (1 +- a few %, see calcRunSpectra).
    std::array<double, kSpectrumChannels> welchScale{};
    bool empty() const { return freqHz.empty(); }
};

/// Segment length for n statistics samples: the largest power of two that
/// is at most n / 4 and kMaxSpectrumSegment (so at least 7 segments with
/// 50 % overlap); 0 (no spectrum) below 32 samples.
std::size_t spectrumSegmentLength(std::size_t samples);

/// Spectra of the statistics samples x (kSpectrumChannels series, uniformly
/// sampled at times t). Each series has the mean of the whole window removed
/// (as the dynamic PE), then the Welch estimate (wind/welch.hpp: periodic
/// Hann window, 50 % overlap, no per-segment mean removal, so content slower
/// than a segment stays in the lowest bins) is scaled by welchScale so that
/// its integral equals the window's mean square: the cumulative RMS at the
/// top frequency is the RMS about the mean of the samples. Empty (no
/// frequencies) with fewer than 32 samples or a non-finite sample.
RunSpectra calcRunSpectra(const std::vector<double>& t, const std::array<std::vector<double>, kSpectrumChannels>& x);

/// A mode of the structure to mark on the spectra.
struct RunMode {
    double frequencyHz = 0;
    double dampingRatio = 0;
    std::string label;     // dominant part and motion, as `boresight modes` prints it
};

}  // namespace boresight::sim
