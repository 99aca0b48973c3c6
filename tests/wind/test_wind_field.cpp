// The wind field: mean profiles (power, log), the shear on the mean only,
// the EN 1991-1-4 turbulence with height, the coherent 3-component field
// (PSD per octave band, sigma_u(height), coherence against the targets),
// its convection and interpolation, and the case keys that select it.
#include <gtest/gtest.h>

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <complex>
#include <vector>

#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/common/yaml_util.hpp"
#include "support/test_util.hpp"
#include "wind/coherent_field.hpp"
#include "wind/welch.hpp"
#include "wind/wind_blocks.hpp"
#include "wind/wind_reader.hpp"
#include "wind/wind_case.hpp"
#include "wind/wind_field.hpp"
#include "wind/wind_synth.hpp"

namespace boresight::wind {
namespace {

constexpr double kZ0 = 0.01;        // m, EN 1991-1-4 terrain category I
constexpr double kExact = 1e-12;    // relative, for closed forms
constexpr double kPsdBandTol = 0.10;    // issue 14: PSD within 10 % per octave band
constexpr double kSigmaTol = 0.03;      // issue 14: sigma_u(height) within 3 %
constexpr double kCoherenceTol = 0.05;  // issue 14: coherence within 0.05

// EN 1991-1-4 formulas written out independently of the library.
double enLength(double z, double z0) { return 300.0 * std::pow(std::max(z, 1.0) / 200.0, 0.67 + 0.05 * std::log(z0)); }
double logProfile(double z, double zRef, double z0) { return std::log(z / z0) / std::log(zRef / z0); }

CoherentOptions coherentOptions(double durationS, std::uint64_t seed) {
    CoherentOptions o;
    o.synth.speedMs = 12;
    o.synth.durationS = durationS;
    o.synth.rateHz = 20;
    o.synth.heightM = 10;
    o.synth.roughnessM = kZ0;
    o.synth.lengthLaw = LengthScaleLaw::En1991;
    o.synth.seed = seed;
    o.profile = ProfileLaw::Log;
    return o;
}

// One-sided periodogram of a whole series whose length is its own FFT length:
// for the spectral method it is the realised S(f_k), k = 1..N/2-1.
std::vector<std::complex<double>> spectrum(const double* x, std::size_t n) {
    Eigen::FFT<double> fft;
    std::vector<double> in(x, x + n);
    std::vector<std::complex<double>> out;
    fft.fwd(out, in);
    return out;
}

TEST(WindProfile, PowerAndLogLawsAndTheEnTurbulenceLaws) {
    ProfileSettings p;
    p.referenceHeightM = 10;
    p.shearExponent = 0.15;
    EXPECT_NEAR(calcProfileFactor(p, 30), std::pow(3.0, 0.15), kExact);
    EXPECT_NEAR(calcProfileFactor(p, 0.2), std::pow(0.1, 0.15), kExact);  // below 1 m counts as 1 m
    p.law = ProfileLaw::Log;
    p.roughnessM = 0.05;
    EXPECT_NEAR(calcProfileFactor(p, 30), logProfile(30, 10, 0.05), kExact);
    EXPECT_NEAR(calcProfileFactor(p, 0.5), logProfile(1.0, 10, 0.05), kExact);  // z_min = max(1 m, 10 z0)
    EXPECT_NEAR(calcLengthScale(LengthScaleLaw::En1991, 10, kZ0), enLength(10, kZ0), kExact);
    EXPECT_NEAR(calcLengthScale(LengthScaleLaw::En1991, 10, kZ0), 80.4, 0.1);  // the value docs/wind-data.md quotes
    EXPECT_NEAR(calcLengthScale(LengthScaleLaw::En1991, 300, kZ0), 300.0, kExact);
    EXPECT_NEAR(calcLengthScale(LengthScaleLaw::Iec, 10, kZ0), 56.7, 1e-12);
    EXPECT_NEAR(calcDefaultIntensity(10, kZ0), 1 / std::log(1000.0), kExact);
}

TEST(WindProfile, ShearOnTheMeanOnlyKeepsTheFluctuationsAtEveryHeight) {
    SynthOptions o;
    o.speedMs = 9;
    o.durationS = 200;
    WindSeries s = synthesizeWind(o).series;
    SeriesWindSettings ws;
    ws.rampS = 0;
    ws.frozenTurbulence = false;
    ws.profile = ProfileLaw::Log;
    ws.roughnessM = kZ0;
    SeriesWindSettings whole = ws;
    ws.shearFluctuations = false;
    SeriesWind meanOnly(s, ws), legacy(s, whole);
    const SimTK::Vec3 low(0, 0, 10), high(0, 0, 40);
    const double factor = logProfile(40, 10, kZ0);
    EXPECT_NEAR(meanOnly.meanVelocity(high).norm() / meanOnly.meanVelocity(low).norm(), factor, kExact);
    for (double t : {3.0, 50.0, 123.4}) {
        const SimTK::Vec3 fLow = meanOnly.velocity(low, t) - meanOnly.meanVelocity(low);
        const SimTK::Vec3 fHigh = meanOnly.velocity(high, t) - meanOnly.meanVelocity(high);
        EXPECT_NEAR((fHigh - fLow).norm(), 0.0, 1e-12) << t;  // same fluctuation at both heights
        const SimTK::Vec3 gLow = legacy.velocity(low, t) - legacy.meanVelocity(low);
        const SimTK::Vec3 gHigh = legacy.velocity(high, t) - legacy.meanVelocity(high);
        EXPECT_NEAR((gHigh - factor * gLow).norm(), 0.0, 1e-12) << t;  // historical: scaled by the profile
    }
}

TEST(CoherentField, ModelAtHeightFollowsEn1991) {
    const CoherentOptions o = coherentOptions(100, 1);
    const SpectrumModel ref = resolveSpectrumModel(o.synth);
    for (double z : {5.0, 10.0, 30.0, 60.0}) {
        const SpectrumModel m = resolveModelAtHeight(o, z);
        EXPECT_NEAR(m.meanSpeedMs / ref.meanSpeedMs, logProfile(z, 10, kZ0), kExact) << z;
        EXPECT_NEAR(m.sigma[0], ref.turbulenceIntensity * ref.meanSpeedMs, kExact) << z;  // EN (4.4)
        EXPECT_NEAR(m.sigma[0], ref.meanSpeedMs / std::log(10 / kZ0), kExact) << z;
        EXPECT_NEAR(m.lengthM[0], enLength(z, kZ0), 1e-9) << z;
        EXPECT_NEAR(m.lengthM[1] / m.lengthM[0], 2.7 / 8.1, kExact) << z;  // IEC Kaimal ratios
    }
}

// PSD of u, v, w at two heights, over octave bands 0.01..5 Hz, 3600 s series.
// The realised periodogram of a Veers field at a point other than the first
// is random (|sum_j H_ij e^{i phi_j}|^2), its relative standard deviation per
// bin up to 0.71 and per octave 0.71/sqrt(bins), i.e. up to 12 % in the
// 0.01-0.02 Hz octave of one 3600 s series: the check averages the periodogram
// over kSeeds independent series (then at most 2.2 %; 96 series gave at most
// 0.8 %, so the average converges on the target).
TEST(CoherentField, PsdAtTwoHeightsMatchesTheTargetPerOctave) {
    constexpr int kSeeds = 32;
    constexpr double kDuration = 3600;  // 72000 samples at 20 Hz = 2^6 3^2 5^3: FFT length = N
    const std::vector<std::array<double, 2>> pts = {{0.0, 10.0}, {0.0, 40.0}};
    std::vector<double> acc[2][3];
    CoherentSeries last;
    for (int s = 0; s < kSeeds; ++s) {
        last = synthesizeCoherent(coherentOptions(kDuration, 100 + s), pts);
        ASSERT_EQ(last.fftLength, last.samples);
        const std::size_t N = last.samples;
        for (std::size_t i = 0; i < 2; ++i)
            for (int c = 0; c < 3; ++c) {
                auto X = spectrum(&last.values[c][i * N], N);
                if (acc[i][c].empty()) acc[i][c].assign(N / 2, 0.0);
                for (std::size_t k = 1; k < N / 2; ++k) acc[i][c][k] += 2.0 * std::norm(X[k]) / (N * last.rateHz) / kSeeds;
            }
    }
    const std::size_t N = last.samples;
    const double df = last.rateHz / double(N);
    for (std::size_t i = 0; i < 2; ++i)
        for (int c = 0; c < 3; ++c) {
            std::printf("z = %2.0f m  %c  octave error %%:", pts[i][1], "uvw"[c]);
            for (double lo = 0.01; lo < 5.0; lo *= 2) {
                const double hi = std::min(2 * lo, 5.0);
                double got = 0, want = 0;
                int bins = 0;
                for (std::size_t k = 1; k < N / 2; ++k) {
                    const double f = k * df;
                    if (f < lo || f >= hi) continue;
                    got += acc[i][c][k];
                    want += calcModelPsd(last.models[i], c, f);
                    ++bins;
                }
                ASSERT_GT(bins, 30);
                std::printf(" %+5.1f", 100 * (got / want - 1));
                EXPECT_NEAR(got / want, 1.0, kPsdBandTol)
                    << "height " << pts[i][1] << " m, component " << c << ", band " << lo << "-" << hi << " Hz";
            }
            std::printf("\n");
        }
}

TEST(CoherentField, SigmaUIsTheStandardsAtEveryHeight) {
    constexpr int kSeeds = 8;
    const std::vector<std::array<double, 2>> pts = {{0.0, 10.0}, {0.0, 40.0}};
    double var[2] = {0, 0};
    double sigmaEn = 0;
    for (int s = 0; s < kSeeds; ++s) {
        const CoherentOptions o = coherentOptions(3600, 200 + s);
        const CoherentSeries r = synthesizeCoherent(o, pts);
        const double uRef = resolveSpectrumModel(o.synth).meanSpeedMs;
        sigmaEn = uRef / std::log(10 / kZ0);  // EN 1991-1-4 (4.4), (4.7): k_I = c_0 = 1, constant with height
        for (std::size_t i = 0; i < 2; ++i) {
            double m = 0, m2 = 0;
            for (std::size_t n = 0; n < r.samples; ++n) {
                const double x = r.fluct(0, i, n);
                m += x;
                m2 += x * x;
            }
            m /= r.samples;
            var[i] += (m2 / r.samples - m * m) / kSeeds;
        }
    }
    for (int i = 0; i < 2; ++i) std::printf("z = %2.0f m: sigma_u / sigma_EN = %.4f\n", pts[i][1], std::sqrt(var[i]) / sigmaEn);
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(std::sqrt(var[i]) / sigmaEn, 1.0, kSigmaTol) << pts[i][1];
}

// Co-coherence Re(S_ij) / sqrt(S_ii S_jj) of u, v, w at 5, 15 and 40 m
// lateral separation, in +-10 % bands about 0.05, 0.2 and 1 Hz, over 16
// series of 3600 s (statistical standard error below 0.025 at 0.05 Hz).
TEST(CoherentField, CoherenceAtThreeSeparationsMatchesTheTarget) {
    constexpr int kSeeds = 16;
    const std::vector<std::array<double, 2>> pts = {{0.0, 30.0}, {5.0, 30.0}, {15.0, 30.0}, {40.0, 30.0}};
    const double freqs[] = {0.05, 0.2, 1.0};
    double cross[3][3][3] = {}, auto0[3][3] = {}, autoJ[3][3][3] = {};  // [c][pair][f]
    CoherentOptions o = coherentOptions(3600, 0);
    double uRef = 0;
    std::vector<double> weights[3];  // S at the bins of each band (same height: same S for all points)
    for (int s = 0; s < kSeeds; ++s) {
        o.synth.seed = 300 + s;
        const CoherentSeries r = synthesizeCoherent(o, pts);
        uRef = r.meanSpeedRefMs;
        const std::size_t N = r.samples;
        const double df = r.rateHz / double(N);
        for (int c = 0; c < 3; ++c) {
            std::vector<std::vector<std::complex<double>>> X;
            for (std::size_t i = 0; i < pts.size(); ++i) X.push_back(spectrum(&r.values[c][i * N], N));
            for (int fi = 0; fi < 3; ++fi)
                for (std::size_t k = 1; k < N / 2; ++k) {
                    const double f = k * df;
                    if (std::abs(f - freqs[fi]) > 0.1 * freqs[fi]) continue;
                    auto0[c][fi] += std::norm(X[0][k]);
                    for (int p = 0; p < 3; ++p) {
                        cross[c][p][fi] += std::real(X[0][k] * std::conj(X[p + 1][k]));
                        autoJ[c][p][fi] += std::norm(X[p + 1][k]);
                    }
                }
        }
    }
    const std::size_t N = 72000;
    const double df = 20.0 / N;
    for (int c = 0; c < 3; ++c)
        for (int p = 0; p < 3; ++p)
            for (int fi = 0; fi < 3; ++fi) {
                const double got = cross[c][p][fi] / std::sqrt(auto0[c][fi] * autoJ[c][p][fi]);
                // Target: the coherence averaged over the band with the PSD as weight.
                const SpectrumModel m = resolveModelAtHeight(o, 30.0);
                double num = 0, den = 0;
                for (std::size_t k = 1; k < N / 2; ++k) {
                    const double f = k * df;
                    if (std::abs(f - freqs[fi]) > 0.1 * freqs[fi]) continue;
                    const double S = calcModelPsd(m, c, f);
                    num += S * calcTargetCoherence(o, uRef, c, pts[p + 1][0], f);
                    den += S;
                }
                std::printf("%c r = %2.0f m f = %4.2f Hz: coherence %.3f target %.3f\n", "uvw"[c], pts[p + 1][0],
                            freqs[fi], got, num / den);
                EXPECT_NEAR(got, num / den, kCoherenceTol)
                    << "component " << c << ", separation " << pts[p + 1][0] << " m, " << freqs[fi] << " Hz";
            }
    // The target itself: IEC 61400-1 (B.15) with a = 12, L_c = 8.1 * 0.7 * 10 m.
    EXPECT_NEAR(calcTargetCoherence(o, uRef, 0, 15, 0.2),
                std::exp(-12 * std::sqrt(std::pow(0.2 * 15 / uRef, 2) + std::pow(0.12 * 15 / 56.7, 2))), kExact);
}

TEST(CoherentField, DeterministicFromTheSeed) {
    const std::vector<std::array<double, 2>> pts = {{0.0, 10.0}, {10.0, 20.0}};
    const CoherentSeries a = synthesizeCoherent(coherentOptions(60, 5), pts);
    const CoherentSeries b = synthesizeCoherent(coherentOptions(60, 5), pts);
    const CoherentSeries c = synthesizeCoherent(coherentOptions(60, 6), pts);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(a.values[k], b.values[k]);
        EXPECT_NE(a.values[k], c.values[k]);
    }
}

TEST(CoherentField, GridFieldIsConvectedAndInterpolated) {
    CoherentOptions o = coherentOptions(120, 3);
    CoherentWindSettings s;
    s.fromAzimuth = units::degToRad(30);
    s.rampS = 0;
    s.widthM = 20;
    s.bottomM = 5;
    s.topM = 25;
    s.spacingM = 10;
    CoherentWind w(o, s);
    ASSERT_EQ(w.gridColumns(), 3u);
    ASSERT_EQ(w.gridRows(), 3u);
    const CoherentSeries& r = w.series();
    const SimTK::Vec3 e = w.meanDirection();
    const SimTK::Vec3 lat(-e[1], e[0], 0);
    EXPECT_NEAR(~e * SimTK::Vec3(std::cos(s.fromAzimuth), std::sin(s.fromAzimuth), 0), -1.0, kExact);
    const double U = r.meanSpeedRefMs;
    // Node (iy = 2, iz = 1): lateral +10 m, height 15 m; at a sample time it is the node's series.
    const SimTK::Vec3 node = 10.0 * lat + SimTK::Vec3(0, 0, 15);
    const double meanAt15 = U * logProfile(15, 10, kZ0);
    for (std::size_t n : {0u, 100u, 1234u}) {
        const double t = n / r.rateHz;
        const SimTK::Vec3 v = w.velocity(node, t);
        const std::size_t i = 1 * 3 + 2;
        EXPECT_NEAR(~v * e, meanAt15 + r.fluct(0, i, n), 1e-12);
        EXPECT_NEAR(~v * lat, r.fluct(1, i, n), 1e-12);
        EXPECT_NEAR(v[2], r.fluct(2, i, n), 1e-12);
        // 20 m downwind the same gust arrives 20 / U later.
        EXPECT_NEAR((w.velocity(node + 20.0 * e, t + 20.0 / U) - v).norm(), 0.0, 1e-9);
    }
    // Halfway between two nodes in height: the mean of the two fluctuations.
    const double t = 500 / r.rateHz;
    const SimTK::Vec3 mid = 10.0 * lat + SimTK::Vec3(0, 0, 10);
    const double expectW = 0.5 * (r.fluct(2, 0 * 3 + 2, 500) + r.fluct(2, 1 * 3 + 2, 500));
    EXPECT_NEAR(w.velocity(mid, t)[2], expectW, 1e-12);
    EXPECT_NEAR((w.meanVelocity(mid) - U * logProfile(10, 10, kZ0) * e).norm(), 0.0, 1e-12);
    // The sampler gives the same numbers as velocity().
    std::vector<SimTK::Vec3> pts = {node, mid, SimTK::Vec3(3, -4, 12)};
    auto sampler = w.makeSampler(pts);
    std::vector<SimTK::Vec3> out(pts.size());
    sampler->sample(2.345, out.data());
    for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_NEAR((out[i] - w.velocity(pts[i], 2.345)).norm(), 0.0, 1e-12);
}

YamlNode windSection(const std::string& body) {
    std::string out = "wind:\n";
    std::size_t start = 0;
    while (start < body.size()) {
        const std::size_t end = body.find('\n', start);
        out += "  " + body.substr(start, end - start) + "\n";
        if (end == std::string::npos) break;
        start = end + 1;
    }
    return YamlNode::loadString(out, "case.yaml");
}

TEST(CoherentField, CaseKeysBuildTheFieldAndBadValuesNameTheKey) {
    WindCase wc = makeWindCase(windSection("source: synthetic\nspeed_ms: 9\nfield: coherent\ngrid_width_m: 20\n"
                                           "grid_top_m: 30\ngrid_spacing_m: 10")
                                   .at("wind"),
                               0.0, 20.0, 1, ".");
    ASSERT_NE(dynamic_cast<const CoherentWind*>(wc.field.get()), nullptr);
    EXPECT_NEAR(wc.rmsSpeedMs, 9.0, 1.5);
    EXPECT_NE(wc.description.find("coherent"), std::string::npos);
    const char* bad[][2] = {
        {"field: coherent\nroughness_length_m: -0.1", "roughness_length_m"},
        {"field: coherent\nroughness_length_m: .nan", "roughness_length_m"},
        {"field: coherent\ncoherence_decay: -1", "coherence_decay"},
        {"field: coherent\ncoherence_decay: [12, .inf, 3]", "coherence_decay"},
        {"field: coherent\ncoherence_decay: [12, 3]", "coherence_decay"},
        {"field: coherent\nreference_height_m: -5", "reference_height_m"},
        {"field: coherent\ngrid_bottom_m: -5", "grid_bottom_m"},
        {"field: coherent\nshear_fluctuations: false", "applies to field: series"},
        {"field: series\ngrid_spacing_m: 5", "applies to field: coherent"},
        {"field: gusty", "field must be"},
        {"profile: log\nshear_exponent: 0.2", "applies to profile: power"},
        {"length_scale_law: esdu", "length_scale_law"},
    };
    for (const auto& b : bad) {
        try {
            makeWindCase(windSection(std::string("source: synthetic\nspeed_ms: 9\n") + b[0]).at("wind"), 0.0, 10.0, 1, ".");
            ADD_FAILURE() << "expected an error for " << b[0];
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("case.yaml"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(b[1]), std::string::npos) << e.what();
        }
    }
    // field: coherent needs synthetic wind.
    EXPECT_THROW(makeWindCase(windSection("source: file\nfiles: [x.dat]\nfield: coherent").at("wind"), 0.0, 10.0, 1, "."),
                 InputError);
}

}  // namespace
}  // namespace boresight::wind

namespace boresight::wind {
namespace {

using boresight::testing::runCli;
using boresight::testing::TempDir;

TEST(WindSynthPoints, WritesOneColumnSetPerPointAndChecksTheField) {
    TempDir dir;
    const auto pts = dir.path() / "points.csv";
    std::ofstream(pts) << "# two heights and a point 20 m downwind\nx,y,z\n0,0,10\n0,0,30\n\n20,0,30\n";
    const auto out = dir.path() / "field.csv", json = dir.path() / "check.json";
    auto r = runCli({"wind", "synth", "--speed", "10", "--duration", "600", "--points", pts.string(), "--out",
                     out.string(), "--check", "--check-json", json.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("Co-coherence"), std::string::npos) << r.out;
    const std::string text = testing::readText(out);
    EXPECT_NE(text.find("\ntime,u_0,v_0,w_0,u_1,v_1,w_1,u_2,v_2,w_2\n"), std::string::npos);
    // Points 1 and 2 share their lateral position and height: point 2 is point 1
    // delayed by 20 m / U_ref (frozen turbulence). Compare the along-wind column
    // (wind from 270 deg: u is along-wind) of point 2 at t with point 1 at t - delay.
    std::istringstream in(text);
    std::string line;
    std::vector<std::vector<double>> rows;
    double uRef = 0;
    while (std::getline(in, line)) {
        const auto at = line.find("mean_speed_ref=");
        if (at != std::string::npos) uRef = std::stod(line.substr(at + 15));
        if (line.empty() || line[0] == '#' || line[0] == 't') continue;
        std::vector<double> row;
        std::stringstream ss(line);
        std::string f;
        while (std::getline(ss, f, ',')) row.push_back(std::stod(f));
        rows.push_back(row);
    }
    ASSERT_EQ(rows.size(), 12000u);
    ASSERT_GT(uRef, 5.0);
    // 20 m / U samples of delay, generally not a whole number: compare the
    // variance of the difference with a shift of the nearest whole samples
    // against that of unrelated points (the heights 10 and 30 m).
    const long shift = std::lround(20.0 / uRef * 20.0);
    double dDelayed = 0, dOther = 0;
    for (std::size_t n = 1000; n < 11000; ++n) {
        dDelayed += std::pow(rows[n][7] - rows[n - shift][4], 2);
        dOther += std::pow(rows[n][4] - rows[n][1], 2);
    }
    EXPECT_LT(dDelayed, 0.05 * dOther);
    const std::string j = testing::readText(json);
    EXPECT_NE(j.find("boresight.wind-field-check/1"), std::string::npos);
    EXPECT_NE(j.find("\"std_error\""), std::string::npos);
}

TEST(WindSynthPoints, BadInputExitsTwoNamingFileAndLine) {
    TempDir dir;
    struct Case {
        const char* content;
        const char* expect;
    };
    const Case cases[] = {
        {"x,y,z\n", "line 1: the file has no points"},
        {"# nothing\n", "no header"},
        {"x,y,z\n0,0,10\n1,2\n", "line 3: expected 3 values"},
        {"x,y,z\n0,0,10\n1,2,abc\n", "line 3: 'abc' (z) is not a finite number"},
        {"x,y,z\n0,0,10\n1,nan,3\n", "line 3: 'nan' (y) is not a finite number"},
        {"x,y,z\n0,0,-10\n", "line 2: z (height above the ground) must be positive"},
        {"a,b,c\n0,0,10\n", "line 1: the first line must be the header"},
    };
    int i = 0;
    for (const Case& c : cases) {
        const auto f = dir.path() / ("p" + std::to_string(i++) + ".csv");
        std::ofstream(f) << c.content;
        auto r = runCli({"wind", "synth", "--speed", "10", "--duration", "60", "--points", f.string(), "--out",
                         (dir.path() / "o.csv").string()});
        EXPECT_EQ(r.exitCode, 2) << c.content;
        EXPECT_NE(r.err.find(f.filename().string()), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    }
    const auto good = dir.path() / "good.csv";
    std::ofstream(good) << "x,y,z\n0,0,10\n0,5,10\n";
    const std::vector<std::vector<std::string>> badOptions = {
        {"--roughness", "-0.1"}, {"--roughness", "nan"}, {"--coherence-decay", "-3"},
        {"--coherence-decay", "12,inf,3"}, {"--height", "-5"}, {"--height", "nan"}, {"--coherence-scale", "-1"}};
    for (const auto& o : badOptions) {
        std::vector<std::string> args = {"wind", "synth", "--speed", "10", "--duration", "60", "--points",
                                         good.string(), "--out", (dir.path() / "o.csv").string(), o[0], o[1]};
        auto r = runCli(args);
        EXPECT_EQ(r.exitCode, 2) << o[0] << " " << o[1] << ": " << r.err;
        EXPECT_NE(r.err.find(o[0]), std::string::npos) << r.err;
    }
}

}  // namespace
}  // namespace boresight::wind

namespace boresight::wind {
namespace {

// Non-dimensional spectrum f S(f) / sigma^2 of u (mean removed) at n = f / U
// (L, the eddy size, is the same before and after the rescaling).
struct NonDimSpectrum {
    std::vector<double> n, fS;
};
NonDimSpectrum nonDim(const WindSeries& s, std::size_t segment) {
    std::vector<double> u(s.u.begin(), s.u.end());
    double mean = 0, var = 0, U = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        mean += u[i];
        U += std::hypot(s.u[i], s.v[i]);
    }
    mean /= u.size();
    U /= u.size();
    for (double& x : u) var += (x - mean) * (x - mean);
    var /= u.size();
    const WelchPsd p = calcWelchPsd(u, s.rateHz, segment);
    NonDimSpectrum r;
    for (std::size_t k = 1; k < p.freqHz.size(); ++k) {
        r.n.push_back(p.freqHz[k] / U);
        r.fS.push_back(p.freqHz[k] * p.psd[k] / var);
    }
    return r;
}

TEST(WindRescale, SimilarityKeepsTheNonDimensionalSpectrumAndAmplitudeScalingDoesNot) {
    const std::vector<std::string> files = {testing::sourcePath("data/wind/TOA5_6843.ts_Above_2012_06_07_1245.dat"),
                                            testing::sourcePath("data/wind/TOA5_6843.ts_Above_2012_06_07_1300.dat")};
    YamlNode n = YamlNode::loadString("wind:\n  source: file\n  files: [" + files[0] + ", " + files[1] +
                                          "]\n  block_s: 300\n  block: 0\n  rescale_to_ms: 6\n  ramp_s: 0\n",
                                      "case.yaml");
    constexpr double kRun = 300;
    const WindCase wc = makeWindCase(n.at("wind"), 0.0, kRun, 1, ".");
    const auto* field = dynamic_cast<const SeriesWind*>(wc.field.get());
    ASSERT_NE(field, nullptr);
    const WindSeries& scaled = field->series();
    // The original data behind it: the same samples from the start of block 0.
    const WindSeries all = readWindFiles(files, ReadOptions{});
    const WindSeries block0 = selectBlock(all, 300, 0);
    double acc = 0;
    for (std::size_t i = 0; i < block0.size(); ++i) acc += block0.u[i] * block0.u[i] + block0.v[i] * block0.v[i];
    const double r = 6.0 / std::sqrt(acc / block0.size());
    ASSERT_GT(r, 1.5);
    EXPECT_NEAR(wc.rmsSpeedMs / std::sqrt(acc / block0.size()), r, 0.2 * r);  // over the longer stretch, about r
    // It covers the run: the block was continued by the data after it.
    EXPECT_GE(scaled.t.back() + 1 / scaled.rateHz, kRun - 1e-9);
    EXPECT_NEAR(scaled.rateHz, r * all.rateHz, 1e-9);
    const WindSeries original = extractSamples(all, 0, scaled.size(), true);
    constexpr std::size_t kSegment = 1024;
    const NonDimSpectrum a = nonDim(original, kSegment), b = nonDim(scaled, kSegment);
    ASSERT_EQ(a.n.size(), b.n.size());
    for (std::size_t k = 0; k < a.n.size(); ++k) {
        EXPECT_NEAR(b.n[k] / a.n[k], 1.0, 1e-9) << k;  // same f / U at every bin
        EXPECT_NEAR(b.fS[k], a.fS[k], 1e-9 * std::max(1e-3, a.fS[k])) << k;
    }
    // Amplitude only (the historical speed_scale): f stays, U grows by r, so the
    // same f S / sigma^2 now sits at f / U r times lower: the spectrum moved.
    WindSeries amp = original;
    for (std::size_t i = 0; i < amp.size(); ++i) {
        amp.u[i] *= r;
        amp.v[i] *= r;
        amp.w[i] *= r;
    }
    const NonDimSpectrum c = nonDim(amp, kSegment);
    EXPECT_NEAR(c.n[10] / a.n[10], 1 / r, 1e-9);
    // The rescaled series has the spectrum at U2 = 6 m/s of eddies of the same size;
    // expressed in Hz it is r times higher: the peak frequency (of f S) moves up by r.
    auto peak = [](const NonDimSpectrum& s) {
        std::size_t best = 0;
        for (std::size_t k = 0; k < s.fS.size(); ++k)
            if (s.fS[k] > s.fS[best]) best = k;
        return s.n[best];
    };
    EXPECT_NEAR(peak(b) / peak(a), 1.0, 1e-9);
    EXPECT_NEAR(peak(c) / peak(a), 1 / r, 1e-9);
    // Bad values name the key.
    for (const char* bad : {"rescale_to_ms: -1\n", "rescale_to_ms: 600\n", "rescale_to_ms: 6\n  speed_scale: 2\n",
                            "rescale_to_ms: 60\n"}) {
        YamlNode m = YamlNode::loadString("wind:\n  source: file\n  files: [" + files[0] + ", " + files[1] +
                                              "]\n  block_s: 300\n  block: 0\n  " + bad,
                                          "case.yaml");
        try {
            makeWindCase(m.at("wind"), 0.0, kRun, 1, ".");
            ADD_FAILURE() << bad;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("case.yaml"), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace boresight::wind

namespace boresight::wind {
namespace {

double wrapAngle(double a) { return std::remainder(a, 2 * units::kPi); }

TEST(WindDirection, MeasuredDirectionIsATimeVaryingAngleOfAttackOrFixedOnRequest) {
    SynthOptions o;
    o.speedMs = 6;
    o.durationS = 120;
    o.turbulenceIntensity = 0.4;  // light-wind like: direction swings of tens of degrees
    o.directionRad = units::degToRad(200);
    const WindSeries s = synthesizeWind(o).series;
    double mu = 0, mv = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        mu += s.u[i];
        mv += s.v[i];
    }
    const double meanAngle = std::atan2(mv, mu);
    SeriesWindSettings ws;
    ws.rampS = 0;
    ws.frozenTurbulence = false;
    ws.fromAzimuth = units::degToRad(40);
    SeriesWind measured(s, ws);
    ws.measuredDirection = false;
    SeriesWind fixed(s, ws);
    const double meanTo = std::atan2(measured.meanDirection()[1], measured.meanDirection()[0]);
    double maxSwing = 0;
    for (std::size_t i = 0; i < s.size(); i += 37) {
        const double t = s.t[i];
        const SimTK::Vec3 a = measured.velocity(SimTK::Vec3(0, 0, 10), t), b = fixed.velocity(SimTK::Vec3(0, 0, 10), t);
        const double measuredSwing = wrapAngle(std::atan2(s.v[i], s.u[i]) - meanAngle);
        EXPECT_NEAR(wrapAngle(std::atan2(a[1], a[0]) - meanTo), measuredSwing, 1e-9) << t;
        EXPECT_NEAR(std::hypot(a[0], a[1]), std::hypot(s.u[i], s.v[i]), 1e-9);
        EXPECT_NEAR(wrapAngle(std::atan2(b[1], b[0]) - meanTo), 0.0, 1e-9) << t;  // fixed angle of attack
        EXPECT_NEAR(std::hypot(b[0], b[1]), std::hypot(s.u[i], s.v[i]), 1e-9);   // same speed
        EXPECT_NEAR(b[2], s.w[i], 1e-12);
        maxSwing = std::max(maxSwing, std::abs(measuredSwing));
    }
    EXPECT_GT(maxSwing, units::degToRad(20));  // the test has direction changes to see
    // The case key.
    const WindCase wc = makeWindCase(windSection("source: synthetic\nspeed_ms: 6\ndirection: mean").at("wind"), 0.0, 10.0,
                                     1, ".");
    EXPECT_GT(wc.meanSpeedMs, 0.0);
    EXPECT_THROW(makeWindCase(windSection("source: synthetic\nspeed_ms: 6\ndirection: gusty").at("wind"), 0.0, 10.0, 1, "."),
                 InputError);
}

}  // namespace
}  // namespace boresight::wind
