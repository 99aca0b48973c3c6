#pragma once
// Synthetic turbulent wind at one point: the spectral representation method
// (sum of cosines with amplitudes from a model spectrum and random phases,
// evaluated with an inverse FFT), for the Kaimal, von Karman and Davenport
// spectra. Formulas, parameters, defaults and references: docs/wind-data.md.
//
// Frames: the model works in the mean-wind frame (along-wind u', lateral v'
// to the left looking downwind, vertical w' up); the output series is in
// x = east, y = north, z = up, the mean wind coming FROM directionRad
// (clockwise from north). With the default direction (270 deg, from the
// west) the output u is the along-wind component and v the lateral one.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "src/common/units.hpp"
#include "wind/wind_series.hpp"

namespace boresight::wind {

enum class SpectrumKind { Kaimal, VonKarman, Davenport };

/// Default law of the along-wind integral length scale with height
/// (docs/wind-data.md, 6.4): Iec = IEC 61400-1 Ed. 3, xLu = 8.1 * 0.7 *
/// min(z, 60 m) (the historical default); En1991 = EN 1991-1-4 Annex B (B.1),
/// L(z) = 300 m (max(z, z_min) / 200 m)^a, a = 0.67 + 0.05 ln(z0 / 1 m), z <= 200 m.
enum class LengthScaleLaw { Iec, En1991 };
LengthScaleLaw parseLengthScaleLaw(const std::string& text, const std::string& where);
std::string lengthScaleLawName(LengthScaleLaw law);

/// EN 1991-1-4 minimum height z_min for a roughness length z0 (m): max(1 m,
/// 10 z0) (Table 4.1 tabulates 1, 1, 2, 5, 10 m for z0 = 0.003, 0.01, 0.05,
/// 0.3, 1 m; the rule gives 1, 1, 1, 3, 10 m and is continuous in z0).
double calcMinimumHeight(double roughnessM);
/// The integral length scale of the law at height z (m) for roughness z0.
double calcLengthScale(LengthScaleLaw law, double heightM, double roughnessM);
/// Default sigma_u / U at height z: EN 1991-1-4 (4.7) with k_I = c_0 = 1,
/// 1 / ln(max(z, z_min) / z0).
double calcDefaultIntensity(double heightM, double roughnessM);

/// Mean-speed profile U(z) / U(z_ref) (docs/wind-loads.md, "Wind field").
enum class ProfileLaw { Power, Log };
ProfileLaw parseProfileLaw(const std::string& text, const std::string& where);
struct ProfileSettings {
    ProfileLaw law = ProfileLaw::Power;
    double shearExponent = 0.15;    ///< power law (z / z_ref)^alpha; heights below 1 m count as 1 m
    double roughnessM = 0.01;       ///< log law ln(z / z0) / ln(z_ref / z0); heights below z_min count as z_min
    double referenceHeightM = 10;   ///< z_ref, m
};
double calcProfileFactor(const ProfileSettings& profile, double heightM);

/// "kaimal", "vonkarman", "davenport" (case-insensitive; "von-karman" and
/// "von_karman" too); throws InputError("", where, ...) otherwise.
SpectrumKind parseSpectrumKind(const std::string& text, const std::string& where = "--spectrum");
std::string spectrumName(SpectrumKind kind);

struct SynthOptions {
    double speedMs = 0;           ///< RMS horizontal speed of the whole series, sqrt(mean(u^2 + v^2)), m/s
    double durationS = 0;         ///< s; samples = round(durationS * rateHz)
    double rateHz = 20;           ///< Hz
    SpectrumKind kind = SpectrumKind::Kaimal;
    /// sigma_u / U_mean (along-wind), in [0, 1]; unset: 1 / ln(max(z, 1 m) / 0.01 m)
    std::optional<double> turbulenceIntensity;
    /// Kaimal/von Karman: along-wind integral length scale xLu; Davenport: its
    /// length L_D; m, > 0; unset: 8.1 * 0.7 * min(z, 60 m) (Davenport 1200 m)
    std::optional<double> lengthScaleM;
    double heightM = 10;          ///< height above ground z, m (sets the defaults)
    double roughnessM = 0.01;     ///< z0 of the default intensity and of the En1991 length scale, m, > 0
    LengthScaleLaw lengthLaw = LengthScaleLaw::Iec;  ///< default length scale with height
    double directionRad = units::degToRad(270.0);  ///< mean wind from (meteorological), rad
    std::uint64_t seed = 1;       ///< std::mt19937_64 seed
};

/// The resolved model: mean speed, and per component (0 = u along, 1 = v
/// lateral, 2 = w vertical) the standard deviation and the length used in the
/// spectrum formula.
struct SpectrumModel {
    SpectrumKind kind = SpectrumKind::Kaimal;
    double meanSpeedMs = 0;           ///< U_mean, solved so that E[rms horizontal speed] = speedMs
    double turbulenceIntensity = 0;   ///< sigma_u / U_mean
    double heightM = 0;
    double sigma[3] = {0, 0, 0};      ///< m/s
    double lengthM[3] = {0, 0, 0};    ///< m (see docs for the meaning per model)
};

/// Resolve defaults and check the options (InputError naming the CLI option
/// for non-positive speed, duration, rate, height, length; intensity outside
/// [0, 1]; fewer than 16 samples or more than 1e7).
SpectrumModel resolveSpectrumModel(const SynthOptions& options);

/// One-sided model PSD of component c (0 u, 1 v, 2 w) at f [Hz], (m/s)^2/Hz.
/// Its integral over 0..infinity is sigma[c]^2.
double calcModelPsd(const SpectrumModel& model, int component, double fHz);

struct SynthResult {
    WindSeries series;     ///< x = east, y = north, z = up; timeKind Seconds, t from 0
    SpectrumModel model;
    double scale = 1;      ///< factor applied to all components so the RMS horizontal speed is exactly speedMs;
                           ///< the PSD of the series is scale^2 * calcModelPsd
    std::size_t fftLength = 0;  ///< FFT length M >= samples (2^a 3^b 5^c); frequencies k * rate / M
};

/// The smallest FFT length >= n whose only prime factors are 2, 3 and 5 (fast
/// for Eigen's FFT); the synthetic series and the coherent field use it.
std::size_t nextSmooth(std::size_t n);

/// Generate the series (deterministic for a given seed on any platform: the
/// phases are (mt19937_64() >> 11) * 2^-53 * 2 pi, drawn for u, then v, then w,
/// frequency by frequency).
SynthResult synthesizeWind(const SynthOptions& options);

/// The series as CSV "time,u,v,w" (time in s with 6 decimals, velocities with
/// 10 significant digits), preceded by '#' comment lines (one per entry of
/// `comments`), readable by readWindFiles.
std::string formatWindCsv(const WindSeries& series, const std::vector<std::string>& comments = {});

/// The two comment lines `boresight wind synth` writes above the CSV: the
/// options (spectrum, RMS and mean speed, turbulence intensity, height,
/// direction, rate, duration, seed) and the spectrum model of the result
/// (sigmas, length scales, the scale factor to the exact RMS speed).
std::vector<std::string> describeSynth(const SynthOptions& options, const SynthResult& result);

}  // namespace boresight::wind
