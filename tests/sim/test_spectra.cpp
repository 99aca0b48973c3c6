// Spectra of a run (src/sim/spectra): the Welch PSD and cumulative RMS of the
// statistics samples against Parseval for a sine and white noise, content
// slower than a segment kept, the segment rule; and on real runs of the mini
// model (both solvers) the cumulative RMS at the top frequency against the
// dynamic PE of summary.json, the files, and the marked modes against
// `boresight modes` at the case pose.
#include <gtest/gtest.h>

#include <H5Cpp.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "src/common/units.hpp"
#include "src/sim/spectra.hpp"
#include "support/test_util.hpp"

namespace fs = std::filesystem;
using namespace boresight;
using boresight::testing::sourcePath;

namespace {

constexpr double kParseval = 0.01;          // issue 17: Parseval and the dynamic PE within 1 %
constexpr double kWhiteLevel = 0.01;        // white-noise level, statistical (2^18 samples, 63 segments)
constexpr double kModeFrequency = 1e-6;     // the run's modes against `boresight modes` (same linearisation)
constexpr double kSinePeakShare = 2.0 / 3;  // share of a bin-centred sine's power in its bin (periodic Hann)

using Channels = std::array<std::vector<double>, sim::kSpectrumChannels>;

std::vector<double> times(std::size_t n, double fs, double t0 = 5.0) {
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = t0 + double(i) / fs;
    return t;
}

}  // namespace

TEST(Spectra, SegmentRule) {
    EXPECT_EQ(sim::spectrumSegmentLength(31), 0u);
    EXPECT_EQ(sim::spectrumSegmentLength(32), 8u);
    EXPECT_EQ(sim::spectrumSegmentLength(20001), 4096u);    // 100 s at 200 Hz: 8 segments
    EXPECT_EQ(sim::spectrumSegmentLength(200001), sim::kMaxSpectrumSegment);
    const std::vector<double> t = times(20, 200);
    Channels x;
    for (auto& v : x) v.assign(20, 1.0);
    EXPECT_TRUE(sim::calcRunSpectra(t, x).empty());
}

TEST(Spectra, SineAndWhiteNoiseObeyParseval) {
    // Channel 0: a sine of amplitude A at bin 100 of the segments, on an
    // offset; channel 1: white noise of standard deviation sigma; channel 2:
    // both; channel 3: a sine slower than a segment (0.3 cycles per segment),
    // which a per-segment mean removal would mostly lose; 4, 5: constant.
    const double fs = 200, A = 3e-6, sigma = 2e-6;
    const std::size_t n = 1 << 18;
    const std::size_t L = sim::spectrumSegmentLength(n);
    ASSERT_EQ(L, sim::kMaxSpectrumSegment);
    const double df = fs / double(L), f0 = 100 * df, fSlow = 0.3 * df;
    std::mt19937_64 gen(7);
    std::normal_distribution<double> noise(0.0, sigma);
    Channels x;
    for (auto& v : x) v.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = double(i) / fs;
        const double s = A * std::sin(2 * units::kPi * f0 * t + 0.4), w = noise(gen);
        x[0][i] = 1e-3 + s;
        x[1][i] = w;
        x[2][i] = s + w;
        x[3][i] = A * std::sin(2 * units::kPi * fSlow * t);
        x[4][i] = x[5][i] = 2e-4;
    }
    const sim::RunSpectra r = sim::calcRunSpectra(times(n, fs), x);
    ASSERT_FALSE(r.empty());
    EXPECT_NEAR(r.sampleRateHz, fs, 1e-9 * fs);
    EXPECT_EQ(r.segmentLength, L);
    EXPECT_EQ(r.segments, (n - L) / (L / 2) + 1);
    ASSERT_EQ(r.freqHz.size(), L / 2 + 1);
    EXPECT_NEAR(r.freqHz[100], f0, 1e-12);
    // Sine: the raw Welch estimate holds its power A^2/2 (scale 1), 2/3 of it
    // in its own bin; the cumulative RMS ends at A / sqrt(2).
    EXPECT_NEAR(r.welchScale[0], 1.0, kParseval);
    EXPECT_NEAR(r.psd[0][100] * df / (A * A / 2), kSinePeakShare, kParseval);
    EXPECT_NEAR(r.cumulativeRms[0].back() / (A / std::sqrt(2.0)), 1.0, kParseval);
    EXPECT_LT(r.cumulativeRms[0][97], 1e-3 * A);   // nothing below the sine's bins
    // White noise: level 2 sigma^2 / fs, raw estimate at the variance.
    double level = 0;
    for (std::size_t k = 1; k + 1 < r.psd[1].size(); ++k) level += r.psd[1][k];
    level /= double(r.psd[1].size() - 2);
    EXPECT_NEAR(level / (2 * sigma * sigma / fs), 1.0, kWhiteLevel);
    EXPECT_NEAR(r.welchScale[1], 1.0, kWhiteLevel);
    EXPECT_NEAR(r.cumulativeRms[1].back() / sigma, 1.0, kParseval);
    // Both: the variances add; the cumulative RMS jumps by the sine's power at f0.
    EXPECT_NEAR(r.cumulativeRms[2].back() / std::sqrt(A * A / 2 + sigma * sigma), 1.0, kParseval);
    const double below = r.cumulativeRms[2][97], above = r.cumulativeRms[2][103];
    EXPECT_NEAR((above * above - below * below) / (A * A / 2), 1.0, 0.05);
    // Slower than a segment: kept in the lowest bins, not removed with segment means.
    EXPECT_NEAR(r.welchScale[3], 1.0, 0.05);
    EXPECT_NEAR(r.cumulativeRms[3][2] / r.cumulativeRms[3].back(), 1.0, 0.02);
    // Constant: no dynamic part (rounding of the mean only).
    EXPECT_LT(r.cumulativeRms[4].back(), 1e-9 * x[4][0]);
}

namespace {

struct CsvTable {
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
    std::size_t column(const std::string& name) const {
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == name) return i;
        ADD_FAILURE() << "no column " << name;
        return 0;
    }
};

CsvTable readCsv(const fs::path& p) {
    CsvTable t;
    std::istringstream in(boresight::testing::readText(p));
    std::string line;
    bool first = true;
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        std::string cell;
        std::vector<double> row;
        while (std::getline(ls, cell, ',')) {
            if (first) t.header.push_back(cell);
            else row.push_back(std::stod(cell));
        }
        if (!first) t.rows.push_back(row);
        first = false;
    }
    return t;
}

void checkRunDirectory(const fs::path& dir, bool expectPlot) {
    const nlohmann::json j = nlohmann::json::parse(boresight::testing::readText(dir / "summary.json"));
    const CsvTable csv = readCsv(dir / "psd.csv");
    ASSERT_FALSE(csv.rows.empty());
    const auto& top = csv.rows.back();
    const char* groups[3][2] = {{"pe_arcsec", "pe"}, {"control_arcsec", "ctrl"}, {"residual_arcsec", "res"}};
    for (const auto& g : groups)
        for (const char* axis : {"xel", "el"}) {
            const double dynamic = j[g[0]][axis]["dynamic"].get<double>();
            const double cum = top[csv.column(std::string(g[1]) + "_" + axis + "_cumulative_rms_arcsec")];
            ASSERT_GT(dynamic, 0) << g[0] << " " << axis;
            EXPECT_NEAR(cum / dynamic, 1.0, kParseval) << dir << ": " << g[1] << "_" << axis;
            ::testing::Test::RecordProperty(std::string("welch_scale_") + g[1] + "_" + axis,
                                            j["spectra"]["welch_scale"][std::string(g[1]) + "_" + axis].dump());
        }
    EXPECT_EQ(j["spectra"]["window"], "hann");
    EXPECT_EQ(csv.rows.size(), j["spectra"]["segment_length"].get<std::size_t>() / 2 + 1);
    // The same spectra in SI units in timeseries.h5.
    H5::H5File f((dir / "timeseries.h5").string(), H5F_ACC_RDONLY);
    H5::DataSet ds = f.openDataSet("/psd/pe_el_cumulative_rms");
    hsize_t dims[1];
    ds.getSpace().getSimpleExtentDims(dims);
    ASSERT_EQ(dims[0], csv.rows.size());
    std::vector<double> v(dims[0]);
    ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
    const double csvTop = top[csv.column("pe_el_cumulative_rms_arcsec")];
    EXPECT_NEAR(units::radToArcsec(v.back()), csvTop, 1e-8 * csvTop);   // 10 digits in the CSV
    EXPECT_EQ(fs::exists(dir / "psd.png"), expectPlot);
}

}  // namespace

TEST(Spectra, MiniModelRunsMatchTheirDynamicPointingError) {
    boresight::testing::TempDir dir;
    const std::string model = sourcePath("models/mini/mini.urdf");
    const fs::path c = dir.write(
        "mini.yaml", "name: mini-psd\nmodel: " + model +
                         "\npose: {azimuth_deg: 30, elevation_deg: 40}\nduration_s: 12\nsettling_s: 2\n"
                         "output: {frames_hz: 0}\n"
                         "excitation:\n"
                         "  - {type: command_sine, axis: az, amplitude_arcsec: 20, frequency_hz: 0.7, start_s: 0.5}\n"
                         "  - {type: command_sine, axis: el, amplitude_arcsec: 5, frequency_hz: 3.1, start_s: 0.5}\n"
                         "  - {type: torque_step, link: m2_unit, axis: [0, 1, 0], torque_nm: 2000, time_s: 4}\n");
    for (const std::string solver : {"nonlinear", "modal"}) {
        const fs::path out = dir.path() / solver;
        const auto r = boresight::testing::runCli({"run", c.string(), "--solver", solver, "--out", out.string(), "--quiet"});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        checkRunDirectory(out, true);
    }
    // The marked modes are the locked-rotor modes `boresight modes` lists at the pose.
    const auto m = boresight::testing::runCli({"modes", model, "--azimuth", "30", "--elevation", "40", "--count", "0",
                                               "--json", (dir.path() / "modes.json").string()});
    ASSERT_EQ(m.exitCode, 0) << m.err;
    const nlohmann::json modes = nlohmann::json::parse(boresight::testing::readText(dir.path() / "modes.json"));
    for (const std::string solver : {"nonlinear", "modal"}) {
        const nlohmann::json s =
            nlohmann::json::parse(boresight::testing::readText(dir.path() / solver / "summary.json"));
        ASSERT_EQ(s["modes"].size(), modes["modes"].size()) << solver;
        ASSERT_FALSE(s["modes"].empty());
        for (std::size_t i = 0; i < s["modes"].size(); ++i) {
            const double a = s["modes"][i]["frequency_hz"].get<double>();
            const double b = modes["modes"][i]["frequency_hz"].get<double>();
            EXPECT_NEAR(a / b, 1.0, kModeFrequency) << solver << " mode " << i;
        }
    }
}
