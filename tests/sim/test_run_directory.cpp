// The run directory as a sim format: what writeRunDirectory writes,
// readRunDirectory reads back (every parsed value against what was written),
// and anything missing or malformed is an InputError naming file and key or
// dataset.
#include <gtest/gtest.h>

#include <H5Cpp.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/sim/run_directory.hpp"
#include "src/sim/run_output.hpp"
#include "support/test_util.hpp"

namespace fs = std::filesystem;

namespace boresight::sim {
namespace {

/// arcsec in summary.json -> rad again: a conversion each way.
constexpr double kUnitRoundTripRel = 4 * std::numeric_limits<double>::epsilon();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* kCaseText = R"(name: round-trip
model: m.urdf
control: c.yaml
pose: {azimuth_deg: 10, elevation_deg: 60}
overrides:
  - "link[a]/inertial/mass@value=2"
  - "joint[b]/limit@effort=3"
)";

struct Written {
    CaseSpec c;
    RunResult r;
    Provenance p;
};

Written makeRun(const testing::TempDir& tmp) {
    Written w;
    w.c.file = (tmp / "case.yaml").string();
    w.c.name = "round-trip";
    w.c.type = CaseType::Tracking;
    w.c.azimuth = units::degToRad(10);
    w.c.elevation = units::degToRad(60);
    w.c.seed = 7;
    w.c.yamlText = kCaseText;
    w.p.modelFile = "/models/m.urdf";
    w.p.modelSha256 = std::string(64, 'a');
    w.p.controlFile = "/models/c.yaml";
    w.p.controlSha256 = std::string(64, 'b');
    w.p.version = "0.1.0";
    w.p.gitCommit = "0123456789ab";
    w.p.startedUtc = "2026-01-02T03:04:05Z";
    w.p.host = "host: with \"quotes\"";
    RunResult& r = w.r;
    r.warnings = {"first warning", "second"};
    r.integratorDescription = "RungeKuttaMerson accuracy 1e-06";
    r.simulatedS = 0.4;
    r.wallS = 0.25;
    r.statsStart = 0.1;
    r.statsEnd = 0.4;
    r.total.xel = {1.1e-6, 2.2e-7, 3.3e-7};
    r.total.el = {-4.4e-6, 5.5e-7, 6.6e-7};
    r.control.xel = {7e-7, 8e-8, 9e-8};
    r.control.el = {1e-8, 2e-9, 3e-9};
    r.residual.xel = {4e-9, 5e-10, 6e-10};
    r.residual.el = {7e-9, 8e-10, kNaN};  // written as null
    Recording& rec = r.recording;
    rec.names = {"t", "pe_xel", "pe_el", "az_enc"};
    rec.units = {"s", "rad", "rad", "rad"};
    rec.channels = {{0, 0.1, 0.2, 0.3, 0.4}, {1e-6, 2e-6, -3e-6, 4e-6, 5e-6}, {0, -1e-7, 2e-7, 1e-9, 0.5},
                    {0.17, 0.17, 0.18, 0.19, 0.2}};
    rec.frameTime = {0, 0.2, 0.4};
    rec.frameNq = 3;
    rec.frameQ = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, kNaN};
    return w;
}

void expectStats(const SeriesStats& got, const SeriesStats& want) {
    for (auto [g, e] : {std::pair{got.staticValue, want.staticValue}, {got.dynamic, want.dynamic},
                        {got.peak, want.peak}}) {
        if (std::isnan(e)) EXPECT_TRUE(std::isnan(g));
        else EXPECT_NEAR(g, e, kUnitRoundTripRel * std::abs(e));
    }
}

/// The InputError that fn throws (fails the test if it throws none).
template <class F>
InputError inputErrorOf(F&& fn) {
    try {
        fn();
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError";
    return InputError("", "", "");
}

TEST(RunDirectory, ReadsBackWhatWasWritten) {
    testing::TempDir tmp;
    const Written w = makeRun(tmp);
    const std::string dir = writeRunDirectory((tmp / "run").string(), w.c, w.r, w.p);
    const RunDirectory d = readRunDirectory(dir);

    EXPECT_EQ(d.summaryPath, (fs::path(dir) / "summary.json").string());
    EXPECT_EQ(d.summary.caseName, "round-trip");
    EXPECT_EQ(d.summary.type, caseTypeName(w.c.type));
    EXPECT_EQ(d.summary.status, "ok");
    EXPECT_EQ(d.summary.error, "");
    EXPECT_EQ(d.summary.warnings, w.r.warnings);
    expectStats(d.summary.total.xel, w.r.total.xel);
    expectStats(d.summary.total.el, w.r.total.el);
    expectStats(d.summary.control.xel, w.r.control.xel);
    expectStats(d.summary.control.el, w.r.control.el);
    expectStats(d.summary.residual.xel, w.r.residual.xel);
    expectStats(d.summary.residual.el, w.r.residual.el);
    EXPECT_EQ(d.summary.statsStart, w.r.statsStart);
    EXPECT_EQ(d.summary.statsEnd, w.r.statsEnd);
    EXPECT_EQ(d.summary.simulatedS, w.r.simulatedS);
    EXPECT_EQ(d.summary.wallS, w.r.wallS);
    EXPECT_EQ(d.summary.json.dump(), summaryJson(w.c, w.r).dump());  // NaN is written as null

    EXPECT_EQ(d.resolved.caseText, kCaseText);
    EXPECT_EQ(d.resolved.caseFile, fs::absolute(w.c.file).string());
    EXPECT_EQ(d.resolved.overrides,
              (std::vector<std::string>{"link[a]/inertial/mass@value=2", "joint[b]/limit@effort=3"}));
    const Provenance& p = d.resolved.provenance;
    EXPECT_EQ(p.modelFile, w.p.modelFile);
    EXPECT_EQ(p.modelSha256, w.p.modelSha256);
    EXPECT_EQ(p.controlFile, w.p.controlFile);
    EXPECT_EQ(p.controlSha256, w.p.controlSha256);
    EXPECT_EQ(p.version, w.p.version);
    EXPECT_EQ(p.gitCommit, w.p.gitCommit);
    EXPECT_EQ(p.startedUtc, w.p.startedUtc);
    EXPECT_EQ(p.host, w.p.host);
    EXPECT_EQ(d.resolved.seed, 7u);
    EXPECT_EQ(d.resolved.integrator, w.r.integratorDescription);
    EXPECT_EQ(d.resolved.status, "ok");
    EXPECT_EQ(d.resolved.wallS, w.r.wallS);

    // Channels in recording order with their units, data bit for bit.
    ASSERT_EQ(d.channels.size(), w.r.recording.names.size());
    for (std::size_t i = 0; i < d.channels.size(); ++i) {
        EXPECT_EQ(d.channels[i].name, w.r.recording.names[i]);
        EXPECT_EQ(d.channels[i].unit, w.r.recording.units[i]);
        EXPECT_EQ(d.readChannel(d.channels[i].name), w.r.recording.channels[i]);
    }
    EXPECT_TRUE(d.hasChannel("pe_el"));
    EXPECT_FALSE(d.hasChannel("el_enc"));

    // Frames, with the non-finite coordinate of the last frame kept.
    const RecordedFrames f = d.readFrames();
    ASSERT_EQ(f.count(), 3u);
    ASSERT_EQ(f.nq, 3);
    EXPECT_EQ(f.time, w.r.recording.frameTime);
    for (std::size_t i = 0; i < 2; ++i)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(f.row(i)[k], w.r.recording.frameQ[i * 3 + k]);
    EXPECT_TRUE(std::isnan(f.row(2)[2]));
    EXPECT_EQ(firstNonFiniteFrame(f), 2u);

    // CSV export: t first, then the recording order.
    const std::string csv = timeseriesToCsv(d.timeseriesPath);
    EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,pe_xel,pe_el,az_enc");
}

TEST(RunDirectory, MissingOrIncompleteDirectoriesAreInputErrors) {
    testing::TempDir tmp;
    InputError e = inputErrorOf([&] { readRunDirectory((tmp / "nothing").string()); });
    EXPECT_EQ(e.file(), (tmp / "nothing").string());
    EXPECT_NE(e.reason().find("no such run directory"), std::string::npos) << e.what();

    fs::create_directories(tmp / "empty");
    e = inputErrorOf([&] { readRunDirectory((tmp / "empty").string()); });
    EXPECT_NE(e.reason().find("not a run directory"), std::string::npos) << e.what();

    const Written w = makeRun(tmp);
    const std::string dir = writeRunDirectory((tmp / "run").string(), w.c, w.r, w.p);
    fs::remove(fs::path(dir) / "summary.json");
    e = inputErrorOf([&] { readRunDirectory(dir); });
    EXPECT_EQ(e.where(), "summary.json");
    EXPECT_NE(e.reason().find("incomplete"), std::string::npos) << e.what();
}

TEST(RunDirectory, MalformedFilesNameFileAndKeyOrDataset) {
    testing::TempDir tmp;
    const Written w = makeRun(tmp);
    const std::string dir = writeRunDirectory((tmp / "run").string(), w.c, w.r, w.p);
    const fs::path summary = fs::path(dir) / "summary.json", resolved = fs::path(dir) / "case.resolved.yaml",
                   h5 = fs::path(dir) / "timeseries.h5";
    const std::string goodSummary = testing::readText(summary), goodResolved = testing::readText(resolved);

    struct SummaryCase {
        const char* pointer;  // JSON pointer of the changed key
        nlohmann::json value; // null: remove the key
        const char* where;
    };
    for (const SummaryCase& k : {SummaryCase{"/status", nullptr, "status"},
                                 SummaryCase{"/case", 3, "case"},
                                 SummaryCase{"/pe_arcsec/xel/dynamic", "x", "pe_arcsec.xel.dynamic"},
                                 SummaryCase{"/control_arcsec/el", nullptr, "control_arcsec.el"},
                                 SummaryCase{"/statistics_window_s", nlohmann::json::array({1}), "statistics_window_s"},
                                 SummaryCase{"/warnings", "w", "warnings"}}) {
        nlohmann::json j = nlohmann::json::parse(goodSummary);
        const nlohmann::json::json_pointer ptr(k.pointer);
        if (k.value.is_null()) j[ptr.parent_pointer()].erase(ptr.back());
        else j[ptr] = k.value;
        fs::remove(summary);
        std::ofstream(summary) << j.dump(2);
        const InputError e = inputErrorOf([&] { readRunDirectory(dir); });
        EXPECT_EQ(e.file(), summary.string()) << k.pointer;
        EXPECT_EQ(e.where(), k.where) << e.what();
    }
    fs::remove(summary);
    std::ofstream(summary) << "{\"case\": ";
    InputError e = inputErrorOf([&] { readRunDirectory(dir); });
    EXPECT_EQ(e.file(), summary.string());
    EXPECT_NE(e.reason().find("not valid JSON"), std::string::npos) << e.what();
    fs::remove(summary);
    std::ofstream(summary) << goodSummary;

    // case.resolved.yaml without the model's SHA-256.
    std::string text = goodResolved;
    const auto at = text.find("  model_sha256:");
    ASSERT_NE(at, std::string::npos);
    text.erase(at, text.find('\n', at) + 1 - at);
    fs::remove(resolved);
    std::ofstream(resolved) << text;
    e = inputErrorOf([&] { readRunDirectory(dir); });
    EXPECT_EQ(e.file(), resolved.string());
    EXPECT_NE(e.where().find("provenance"), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find("model_sha256"), std::string::npos) << e.what();
    fs::remove(resolved);
    std::ofstream(resolved) << goodResolved;

    // A channel that was not recorded, and a time-series file that is not HDF5.
    const RunDirectory d = readRunDirectory(dir);
    e = inputErrorOf([&] { d.readChannel("el_enc"); });
    EXPECT_EQ(e.file(), h5.string());
    EXPECT_EQ(e.where(), "/timeseries/el_enc");
    fs::remove(h5);
    std::ofstream(h5) << "not hdf5";
    e = inputErrorOf([&] { readRunDirectory(dir); });
    EXPECT_EQ(e.file(), h5.string()) << e.what();
    e = inputErrorOf([&] { d.readFrames(); });
    EXPECT_EQ(e.file(), h5.string()) << e.what();
}

TEST(RunDirectory, FramesAndChannelsOfTheWrongShapeAreRefused) {
    testing::TempDir tmp;
    Written w = makeRun(tmp);
    w.r.recording.frameTime = {0, 0.2, 0.2};  // not strictly increasing
    const std::string dir = writeRunDirectory((tmp / "run").string(), w.c, w.r, w.p);
    const RunDirectory d = readRunDirectory(dir);
    InputError e = inputErrorOf([&] { d.readFrames(); });
    EXPECT_EQ(e.where(), "/frames/t");
    EXPECT_NE(e.reason().find("strictly increasing"), std::string::npos) << e.what();

    // /frames removed: named as the missing group.
    {
        H5::H5File f(d.timeseriesPath, H5F_ACC_RDWR);
        f.unlink("/frames");
    }
    e = inputErrorOf([&] { d.readFrames(); });
    EXPECT_EQ(e.where(), "/frames");
}

TEST(RunDirectory, SpectraAndModesReadBackAsWritten) {
    testing::TempDir tmp;
    Written w = makeRun(tmp);
    // Without spectra (a window under 32 samples): empty, the modes list empty too.
    {
        const RunDirectory d = readRunDirectory(writeRunDirectory((tmp / "none").string(), w.c, w.r, w.p));
        EXPECT_TRUE(d.readSpectra().empty());
        EXPECT_TRUE(d.summary.modes.empty());
    }
    // 512 samples of a sine and a ramp at 200 Hz in the six channels.
    std::vector<double> t(512);
    std::array<std::vector<double>, kSpectrumChannels> x;
    for (std::size_t i = 0; i < t.size(); ++i) {
        t[i] = double(i) / 200;
        for (int c = 0; c < kSpectrumChannels; ++c)
            x[c].push_back(1e-6 * std::sin(2 * units::kPi * (3 + c) * t[i]) + 1e-8 * double(c) * double(i));
    }
    w.r.spectra = calcRunSpectra(t, x);
    ASSERT_FALSE(w.r.spectra.empty());
    w.r.modes = {{1.25, 0.02, "m2_unit translation along y (site)"}, {7.5, 0.015, "bus rotation about z (site)"}};
    const RunDirectory d = readRunDirectory(writeRunDirectory((tmp / "run").string(), w.c, w.r, w.p));
    const RunSpectra sp = d.readSpectra();
    const RunSpectra& want = w.r.spectra;
    EXPECT_EQ(sp.freqHz, want.freqHz);
    EXPECT_EQ(sp.sampleRateHz, want.sampleRateHz);
    EXPECT_EQ(sp.samples, want.samples);
    EXPECT_EQ(sp.segmentLength, want.segmentLength);
    EXPECT_EQ(sp.segments, want.segments);
    for (int c = 0; c < kSpectrumChannels; ++c) {
        EXPECT_EQ(sp.psd[c], want.psd[c]) << c;
        EXPECT_EQ(sp.cumulativeRms[c], want.cumulativeRms[c]) << c;
        EXPECT_EQ(sp.welchScale[c], want.welchScale[c]) << c;
    }
    ASSERT_EQ(d.summary.modes.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(d.summary.modes[i].frequencyHz, w.r.modes[i].frequencyHz);
        EXPECT_EQ(d.summary.modes[i].dampingRatio, w.r.modes[i].dampingRatio);
        EXPECT_EQ(d.summary.modes[i].label, w.r.modes[i].label);
    }
    // A channel removed: named as the missing dataset; the group removed: named as /psd.
    {
        H5::H5File f(d.timeseriesPath, H5F_ACC_RDWR);
        f.unlink("/psd/pe_el_cumulative_rms");
    }
    InputError e = inputErrorOf([&] { d.readSpectra(); });
    EXPECT_EQ(e.where(), "/psd/pe_el_cumulative_rms");
    {
        H5::H5File f(d.timeseriesPath, H5F_ACC_RDWR);
        f.unlink("/psd");
    }
    e = inputErrorOf([&] { d.readSpectra(); });
    EXPECT_EQ(e.where(), "/psd");
}

}  // namespace
}  // namespace boresight::sim
