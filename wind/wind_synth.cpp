#include "wind/wind_synth.hpp"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <sstream>

#include "src/common/error.hpp"
#include "src/common/units.hpp"

namespace boresight::wind {
namespace {

constexpr double kZMin = 1.0;          // m, EN 1991-1-4 z_min for cat. 0 and I
constexpr double kDavenportL = 1200;   // m, Davenport (1961)
constexpr std::size_t kMaxSamples = 10'000'000;  // 5.8 days at 20 Hz

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// IEC 61400-1 Ed.3 Kaimal: f S / sigma^2 = 4 f L/V / (1 + 6 f L/V)^(5/3).
double kaimal(double sigma, double L, double V, double f) {
    const double x = f * L / V;
    return sigma * sigma * 4.0 * L / V / std::pow(1.0 + 6.0 * x, 5.0 / 3.0);
}

// von Karman (ESDU 74031/85020 isotropic form; IEC 61400-1 Ed.2 Annex B):
// L = xLu for u, L = xLv = xLw (= xLu / 2 in isotropic turbulence) for v, w.
double vonKarmanU(double sigma, double L, double V, double f) {
    const double x = f * L / V;
    return sigma * sigma * 4.0 * L / V / std::pow(1.0 + 70.8 * x * x, 5.0 / 6.0);
}
double vonKarmanVW(double sigma, double L, double V, double f) {
    const double x = f * L / V;
    return sigma * sigma * 4.0 * L / V * (1.0 + 755.2 * x * x) / std::pow(1.0 + 283.2 * x * x, 11.0 / 6.0);
}

// Davenport (1961): f S / sigma^2 = (2/3) x^2 / (1 + x^2)^(4/3), x = f L_D / V.
double davenport(double sigma, double L, double V, double f) {
    if (f <= 0) return 0.0;
    const double x = f * L / V;
    return sigma * sigma * (2.0 / 3.0) * x * x / std::pow(1.0 + x * x, 4.0 / 3.0) / f;
}

}  // namespace

std::size_t nextSmooth(std::size_t n) {
    for (std::size_t m = n;; ++m) {
        std::size_t r = m;
        for (std::size_t p : {2, 3, 5})
            while (r % p == 0) r /= p;
        if (r == 1) return m;
    }
}

LengthScaleLaw parseLengthScaleLaw(const std::string& text, const std::string& where) {
    const std::string t = lower(text);
    if (t == "iec") return LengthScaleLaw::Iec;
    if (t == "en1991" || t == "en-1991" || t == "en") return LengthScaleLaw::En1991;
    throw InputError("", where, "unknown length-scale law '" + text + "' (use iec or en1991)");
}

std::string lengthScaleLawName(LengthScaleLaw law) { return law == LengthScaleLaw::Iec ? "iec" : "en1991"; }

ProfileLaw parseProfileLaw(const std::string& text, const std::string& where) {
    const std::string t = lower(text);
    if (t == "power") return ProfileLaw::Power;
    if (t == "log") return ProfileLaw::Log;
    throw InputError("", where, "unknown profile '" + text + "' (use power or log)");
}

double calcMinimumHeight(double z0) { return std::max(kZMin, 10.0 * z0); }

double calcLengthScale(LengthScaleLaw law, double z, double z0) {
    if (law == LengthScaleLaw::Iec) return 8.1 * (0.7 * std::min(z, 60.0));  // the historical rounding
    const double a = 0.67 + 0.05 * std::log(z0);
    return 300.0 * std::pow(std::min(std::max(z, calcMinimumHeight(z0)), 200.0) / 200.0, a);
}

double calcDefaultIntensity(double z, double z0) { return 1.0 / std::log(std::max(z, calcMinimumHeight(z0)) / z0); }

double calcProfileFactor(const ProfileSettings& p, double z) {
    if (p.law == ProfileLaw::Power) return std::pow(std::max(1.0, z) / p.referenceHeightM, p.shearExponent);
    const double zmin = calcMinimumHeight(p.roughnessM);
    return std::log(std::max(z, zmin) / p.roughnessM) / std::log(std::max(p.referenceHeightM, zmin) / p.roughnessM);
}

SpectrumKind parseSpectrumKind(const std::string& text, const std::string& where) {
    std::string t = lower(text);
    if (t == "kaimal") return SpectrumKind::Kaimal;
    if (t == "vonkarman" || t == "von-karman" || t == "von_karman" || t == "karman") return SpectrumKind::VonKarman;
    if (t == "davenport") return SpectrumKind::Davenport;
    throw InputError("", where, "unknown spectrum '" + text + "' (use kaimal, vonkarman or davenport)");
}

std::string spectrumName(SpectrumKind k) {
    switch (k) {
        case SpectrumKind::Kaimal: return "kaimal";
        case SpectrumKind::VonKarman: return "vonkarman";
        case SpectrumKind::Davenport: return "davenport";
    }
    return "?";
}

SpectrumModel resolveSpectrumModel(const SynthOptions& o) {
    auto positive = [](double x, const char* where, const char* what) {
        if (!std::isfinite(x) || x <= 0) throw InputError("", where, std::string(what) + " must be positive");
    };
    positive(o.speedMs, "--speed", "wind speed");
    positive(o.durationS, "--duration", "duration");
    positive(o.rateHz, "--rate", "sampling rate");
    positive(o.heightM, "--height", "height");
    if (!std::isfinite(o.directionRad)) throw InputError("", "--direction", "direction must be a number");
    if (o.speedMs > 200) throw InputError("", "--speed", "wind speed above 200 m/s is not plausible");
    const double n = std::round(o.durationS * o.rateHz);
    if (n < 16) throw InputError("", "--duration", "duration * rate gives fewer than 16 samples");
    if (n > double(kMaxSamples))
        throw InputError("", "--duration", "duration * rate gives more than 1e7 samples");
    SpectrumModel m;
    m.kind = o.kind;
    m.heightM = o.heightM;
    if (!std::isfinite(o.roughnessM) || o.roughnessM <= 0 || o.roughnessM > 10)
        throw InputError("", "--roughness", "roughness length must be positive and at most 10 m");
    if (o.heightM <= o.roughnessM)
        throw InputError("", "--height", "height must be above the roughness length " + std::to_string(o.roughnessM) + " m");
    const double I = o.turbulenceIntensity ? *o.turbulenceIntensity : calcDefaultIntensity(o.heightM, o.roughnessM);
    if (!std::isfinite(I) || I < 0 || I > 1)
        throw InputError("", "--turbulence-intensity", "must be between 0 and 1 (sigma_u / mean speed)");
    m.turbulenceIntensity = I;
    if (o.lengthScaleM) positive(*o.lengthScaleM, "--length-scale", "length scale");
    // IEC 61400-1 Ed.3: 8.1 x the turbulence scale parameter 0.7 min(z, 60 m); or EN 1991-1-4 (B.1).
    const double xLuDefault = calcLengthScale(o.lengthLaw, o.heightM, o.roughnessM);
    // sigma ratios (v/u, w/u).
    double rv = 0.8, rw = 0.5;  // IEC 61400-1 Ed.3 Table B.1 (Kaimal)
    switch (o.kind) {
        case SpectrumKind::Kaimal: {
            const double Lu = o.lengthScaleM ? *o.lengthScaleM : xLuDefault;
            m.lengthM[0] = Lu;
            m.lengthM[1] = Lu * 2.7 / 8.1;
            m.lengthM[2] = Lu * 0.66 / 8.1;
            break;
        }
        case SpectrumKind::VonKarman: {
            rv = rw = 1.0;  // isotropic: equal variances, xLv = xLw = xLu / 2
            const double Lu = o.lengthScaleM ? *o.lengthScaleM : xLuDefault;
            m.lengthM[0] = Lu;
            m.lengthM[1] = m.lengthM[2] = 0.5 * Lu;
            break;
        }
        case SpectrumKind::Davenport: {
            m.lengthM[0] = o.lengthScaleM ? *o.lengthScaleM : kDavenportL;
            m.lengthM[1] = xLuDefault * 2.7 / 8.1;  // v, w: IEC Kaimal at the height
            m.lengthM[2] = xLuDefault * 0.66 / 8.1;
            break;
        }
    }
    // E[u^2 + v^2] = U^2 + sigma_u^2 + sigma_v^2 = U^2 (1 + I^2 (1 + rv^2)).
    m.meanSpeedMs = o.speedMs / std::sqrt(1.0 + I * I * (1.0 + rv * rv));
    m.sigma[0] = I * m.meanSpeedMs;
    m.sigma[1] = rv * m.sigma[0];
    m.sigma[2] = rw * m.sigma[0];
    return m;
}

double calcModelPsd(const SpectrumModel& m, int c, double f) {
    if (f < 0 || c < 0 || c > 2) return 0.0;
    const double V = m.meanSpeedMs;
    const double s = m.sigma[c], L = m.lengthM[c];
    if (s == 0) return 0.0;
    switch (m.kind) {
        case SpectrumKind::Kaimal: return kaimal(s, L, V, f);
        case SpectrumKind::VonKarman: return c == 0 ? vonKarmanU(s, L, V, f) : vonKarmanVW(s, L, V, f);
        case SpectrumKind::Davenport: return c == 0 ? davenport(s, L, V, f) : kaimal(s, L, V, f);
    }
    return 0.0;
}

SynthResult synthesizeWind(const SynthOptions& o) {
    SynthResult r;
    r.model = resolveSpectrumModel(o);
    const std::size_t N = static_cast<std::size_t>(std::llround(o.durationS * o.rateHz));
    const std::size_t M = nextSmooth(N);
    r.fftLength = M;
    const double df = o.rateHz / double(M);
    const std::size_t kmax = (M - 1) / 2;  // frequencies strictly below Nyquist
    std::mt19937_64 gen(o.seed);
    Eigen::FFT<double> fft;
    fft.SetFlag(Eigen::FFT<double>::Unscaled);
    std::vector<std::complex<double>> spec(M), out(M);
    std::vector<double> comp[3];
    for (int c = 0; c < 3; ++c) {
        std::fill(spec.begin(), spec.end(), std::complex<double>(0, 0));
        for (std::size_t k = 1; k <= kmax; ++k) {
            const double phase = double(gen() >> 11) * 0x1.0p-53 * 2.0 * units::kPi;
            const double A = std::sqrt(2.0 * calcModelPsd(r.model, c, double(k) * df) * df);
            // x_n = sum_k A_k cos(2 pi k n / M + phi_k) = sum over +-k of (A/2) e^{+-i(...)}.
            spec[k] = std::polar(0.5 * A, phase);
            spec[M - k] = std::conj(spec[k]);
        }
        fft.inv(out.data(), spec.data(), static_cast<Eigen::Index>(M));
        comp[c].resize(N);
        for (std::size_t i = 0; i < N; ++i) comp[c][i] = out[i].real();
    }
    // Mean-wind frame -> east/north/up.
    const double d = o.directionRad;
    const double ax = -std::sin(d), ay = -std::cos(d);  // along-wind unit vector (blowing to)
    const double lx = -ay, ly = ax;                     // lateral = z x along
    WindSeries& s = r.series;
    s.timeKind = TimeKind::Seconds;
    s.startMicros = 0;
    s.startTime = "0";
    s.rateHz = o.rateHz;
    s.t.resize(N);
    s.u.resize(N);
    s.v.resize(N);
    s.w.resize(N);
    s.flags.assign(N, SampleFlag::Original);
    double sum2 = 0;
    for (std::size_t i = 0; i < N; ++i) {
        const double along = r.model.meanSpeedMs + comp[0][i];
        s.t[i] = double(i) / o.rateHz;
        s.u[i] = along * ax + comp[1][i] * lx;
        s.v[i] = along * ay + comp[1][i] * ly;
        s.w[i] = comp[2][i];
        sum2 += s.u[i] * s.u[i] + s.v[i] * s.v[i];
    }
    const double rms = std::sqrt(sum2 / double(N));
    if (!(rms > 0)) throw RunError("synthetic wind has zero RMS horizontal speed");
    r.scale = o.speedMs / rms;
    for (std::size_t i = 0; i < N; ++i) {
        s.u[i] *= r.scale;
        s.v[i] *= r.scale;
        s.w[i] *= r.scale;
    }
    s.quality.records = N;
    return r;
}

std::string formatWindCsv(const WindSeries& s, const std::vector<std::string>& comments) {
    std::string out;
    out.reserve(s.size() * 48 + 256);
    for (const auto& c : comments) out += "# " + c + "\n";
    out += "time,u,v,w\n";
    char line[160];
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double t = double(s.startMicros) / 1e6 + s.t[i];
        std::snprintf(line, sizeof line, "%.6f,%.10g,%.10g,%.10g\n", t, s.u[i], s.v[i], s.w[i]);
        out += line;
    }
    return out;
}

std::vector<std::string> describeSynth(const SynthOptions& o, const SynthResult& r) {
    const SpectrumModel& m = r.model;
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "spectrum=%s rms_speed=%g m/s mean_speed=%.6g m/s turbulence_intensity=%.6g height=%g m "
                  "direction_from=%g deg rate=%g Hz duration=%g s seed=%llu",
                  spectrumName(m.kind).c_str(), o.speedMs, m.meanSpeedMs, m.turbulenceIntensity, m.heightM,
                  units::radToDeg(o.directionRad), o.rateHz, o.durationS, static_cast<unsigned long long>(o.seed));
    std::vector<std::string> lines = {buf};
    std::snprintf(buf, sizeof buf,
                  "sigma_u=%.6g sigma_v=%.6g sigma_w=%.6g m/s; lengths L_u=%.6g L_v=%.6g L_w=%.6g m; scale=%.9f",
                  m.sigma[0], m.sigma[1], m.sigma[2], m.lengthM[0], m.lengthM[1], m.lengthM[2], r.scale);
    lines.push_back(buf);
    return lines;
}

}  // namespace boresight::wind
