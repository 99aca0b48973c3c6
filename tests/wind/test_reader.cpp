// Wind file readers: the shipped TOA5 files, CSV forms, quality handling
// (gaps, spikes, NAN, diagnostics), and clear errors for malformed files.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "support/test_util.hpp"
#include "wind/wind_blocks.hpp"
#include "wind/wind_reader.hpp"

namespace boresight::wind {
namespace {

using boresight::testing::runCli;
using boresight::testing::sourcePath;
using boresight::testing::TempDir;

const std::string kFile1 = "data/wind/TOA5_6843.ts_Above_2012_06_07_1245.dat";
const std::string kFile2 = "data/wind/TOA5_6843.ts_Above_2012_06_07_1300.dat";

// Independent parse: plain getline, skip 4 header lines, fields 3 and 4 (Ux, Uy).
void readUxUy(const std::string& path, std::vector<double>& ux, std::vector<double>& uy) {
    std::ifstream in(path);
    ASSERT_TRUE(in) << path;
    std::string line;
    for (int i = 0; i < 4; ++i) std::getline(in, line);
    while (std::getline(in, line)) {
        if (line.empty() || line == "\r") continue;
        std::stringstream ss(line);
        std::string f[5];
        for (auto& x : f) std::getline(ss, x, ',');
        ux.push_back(std::stod(f[2]));
        uy.push_back(std::stod(f[3]));
    }
}

// Three-line TOA5 header for the column set of the shipped files.
const std::string kToa5Header =
    "\"TOA5\",\"6843\",\"CR3000\",\"6843\",\"CR3000.Std.22\",\"CPU:x.CR3\",\"24006\",\"ts_Above\"\n"
    "\"TIMESTAMP\",\"RECORD\",\"Ux\",\"Uy\",\"Uz\",\"co2\",\"h2o\",\"Ts\",\"press\",\"diag_csat\"\n"
    "\"TS\",\"RN\",\"m/s\",\"m/s\",\"m/s\",\"mg/m^3\",\"g/m^3\",\"C\",\"kPa\",\"m/s\"\n"
    "\"\",\"\",\"Smp\",\"Smp\",\"Smp\",\"Smp\",\"Smp\",\"Smp\",\"Smp\",\"Smp\"\n";

std::string toa5Row(const std::string& time, int record, const std::string& ux, const std::string& uy = "-1.5",
                    const std::string& uz = "0.1", const std::string& diag = "0") {
    return "\"" + time + "\"," + std::to_string(record) + "," + ux + "," + uy + "," + uz +
           ",667.4,8.78,27.6,100.2," + diag + "\n";
}

// n rows at 20 Hz from 12:00:00.05.
std::string toa5Rows(int n, int first = 0) {
    std::string s;
    for (int i = first; i < first + n; ++i) {
        const int ms = 50 * (i + 1);
        char t[64];
        std::snprintf(t, sizeof t, "2012-06-07 12:%02d:%02d.%03d", ms / 60000, ms / 1000 % 60, ms % 1000);
        s += toa5Row(t, 1000 + i, std::to_string(2.0 + 0.01 * (i % 7)));
    }
    return s;
}

TEST(WindReader, ShippedFilesJoinIntoThirtyMinutesAt20Hz) {
    const std::string f1 = sourcePath(kFile1), f2 = sourcePath(kFile2);
    WindSeries s = readWindFiles({f1, f2});
    EXPECT_EQ(s.size(), 36000u);
    EXPECT_DOUBLE_EQ(s.rateHz, 20.0);
    EXPECT_DOUBLE_EQ(s.getDurationS(), 1800.0);
    EXPECT_NEAR(s.t.back(), 1799.95, 1e-9);
    EXPECT_EQ(s.startTime, "2012-06-07 12:45:00.05");
    EXPECT_EQ(s.timeKind, TimeKind::Timestamp);
    ASSERT_EQ(s.sourceFiles.size(), 2u);
    EXPECT_EQ(s.quality.records, 36000u);
    EXPECT_EQ(s.quality.missing, 0u);
    EXPECT_EQ(s.quality.interpolated, 0u);  // the files join without a gap (13:00:00 -> 13:00:00.05)
    EXPECT_EQ(s.quality.nanRecords, 0u);
    EXPECT_EQ(s.quality.offGridRecords, 0u);

    // Block RMS horizontal speed against an independent parse of the files.
    std::vector<double> ux, uy;
    readUxUy(f1, ux, uy);
    readUxUy(f2, ux, uy);
    ASSERT_EQ(ux.size(), 36000u);
    for (double blockS : {1000.0, 300.0}) {
        const std::size_t per = static_cast<std::size_t>(blockS * 20);
        BlockOptions bo;
        bo.blockS = blockS;
        BlockCatalog cat = calcBlockCatalog(s, bo);
        ASSERT_EQ(cat.blocks.size(), (36000 + per - 1) / per) << blockS;
        for (const auto& b : cat.blocks) {
            double sum = 0;
            const std::size_t end = std::min<std::size_t>(ux.size(), (b.index + 1) * per);
            for (std::size_t i = b.index * per; i < end; ++i) sum += ux[i] * ux[i] + uy[i] * uy[i];
            const double rms = std::sqrt(sum / double(end - b.index * per));
            EXPECT_NEAR(b.rmsSpeedMs, rms, 1e-12 * rms) << "block " << b.index << " of " << blockS << " s";
        }
        // 1000 s: one full block and a partial 800 s one; 300 s: six full blocks.
        if (blockS == 1000.0) {
            EXPECT_EQ(cat.blocks[0].status, BlockStatus::Classified);
            EXPECT_EQ(cat.blocks[1].status, BlockStatus::Partial);
            EXPECT_DOUBLE_EQ(cat.blocks[1].durationS, 800.0);
            EXPECT_EQ(cat.blocks[1].startTime, "2012-06-07 13:01:40.05");
        } else {
            for (const auto& b : cat.blocks) EXPECT_EQ(b.status, BlockStatus::Classified);
        }
    }
    // The whole 30 minutes: about 2.03 m/s (data/wind/README.md).
    double sum = 0;
    for (std::size_t i = 0; i < ux.size(); ++i) sum += ux[i] * ux[i] + uy[i] * uy[i];
    BlockStats whole = calcBlockStats(s, 0, s.size());
    EXPECT_NEAR(whole.rmsSpeedMs, std::sqrt(sum / 36000.0), 1e-12);
    EXPECT_NEAR(whole.rmsSpeedMs, 2.03, 0.005);
}

TEST(WindReader, FilesInWrongOrderOrOverlappingAreAnErrorNamingBoth) {
    const std::string f1 = sourcePath(kFile1), f2 = sourcePath(kFile2);
    try {
        readWindFiles({f2, f1});
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), f1);
        EXPECT_EQ(e.where(), "line 5");
        EXPECT_NE(e.reason().find(f2), std::string::npos) << e.what();
        EXPECT_NE(e.reason().find("out of order"), std::string::npos) << e.what();
    }
    EXPECT_THROW(readWindFiles({f1, f1}), InputError);
    TempDir dir;
    auto a = dir.write("a.dat", kToa5Header + toa5Rows(100));
    auto b = dir.write("b.dat", kToa5Header + toa5Rows(100, 50));  // overlaps a by 50 records
    try {
        readWindFiles({a.string(), b.string()});
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), b.string());
        EXPECT_NE(e.reason().find(a.string()), std::string::npos) << e.what();
        EXPECT_NE(e.reason().find("overlap"), std::string::npos) << e.what();
    }
}

TEST(WindReader, GapBetweenFilesIsHandledLikeAnyGap) {
    TempDir dir;
    // a: records 0..99, b: records 110..209 -> 10 absent samples (0.5 s): interpolated.
    auto a = dir.write("a.dat", kToa5Header + toa5Rows(100));
    auto b = dir.write("b.dat", kToa5Header + toa5Rows(100, 110));
    WindSeries s = readWindFiles({a.string(), b.string()});
    EXPECT_EQ(s.size(), 210u);
    EXPECT_EQ(s.quality.interpolated, 10u);
    EXPECT_EQ(s.quality.shortGaps, 1u);
    EXPECT_EQ(s.quality.missing, 0u);
    EXPECT_NEAR(s.quality.longestGapS, 0.5, 1e-9);
    // The same with a 2 s gap: kept missing.
    auto c = dir.write("c.dat", kToa5Header + toa5Rows(100, 140));
    WindSeries s2 = readWindFiles({a.string(), c.string()});
    EXPECT_EQ(s2.quality.missing, 40u);
    EXPECT_EQ(s2.quality.longGaps, 1u);
    EXPECT_EQ(s2.quality.interpolated, 0u);
    EXPECT_TRUE(std::isnan(s2.u[120]));
    EXPECT_EQ(s2.flags[120], SampleFlag::Missing);
}

// Expect an InputError naming file and line, with `reason` in the message.
void expectInputError(const std::string& file, const std::string& where, const std::string& reason,
                      const ReadOptions& opt = {}) {
    try {
        readWindFiles({file}, opt);
        FAIL() << "no error for " << file;
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), file);
        EXPECT_EQ(e.where(), where) << e.what();
        EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
    }
}

TEST(WindReader, MalformedToa5FilesGiveFileLineAndReason) {
    TempDir dir;
    const std::string good = kToa5Header + toa5Rows(20);
    // Truncated line (record 10 on line 14 cut after Uy).
    std::string trunc = kToa5Header + toa5Rows(9) + "\"2012-06-07 12:00:00.500\",1009,2.0,-1.5\n" + toa5Rows(5, 10);
    auto ft = dir.write("truncated.dat", trunc);
    expectInputError(ft.string(), "line 14", "has 4 fields, expected 10 as in the header (truncated line?)");
    // Text in a number field (Uy of line 7).
    std::string text = kToa5Header + toa5Rows(2) + toa5Row("2012-06-07 12:00:00.150", 1002, "2.1", "abc") +
                       toa5Rows(3, 3);
    auto fx = dir.write("text.dat", text);
    expectInputError(fx.string(), "line 7", "column 4 (v): 'abc' is not a number");
    // Non-monotonic time (line 8 goes back).
    std::string back = kToa5Header + toa5Rows(3) + toa5Row("2012-06-07 12:00:00.100", 1003, "2.0") + toa5Rows(3, 4);
    auto fb = dir.write("backwards.dat", back);
    expectInputError(fb.string(), "line 8", "is before the previous record's '2012-06-07 12:00:00.150' (line 7)");
    // Duplicate time.
    std::string dup = kToa5Header + toa5Rows(3) + toa5Row("2012-06-07 12:00:00.150", 1003, "2.0");
    auto fd = dir.write("dup.dat", dup);
    expectInputError(fd.string(), "line 8", "repeats the previous record's");
    // Unknown column: header without Uz; and a mapping to a missing name.
    std::string noUz = kToa5Header;
    noUz.replace(noUz.find("\"Uz\""), 4, "\"Wz\"");
    auto fu = dir.write("nouz.dat", noUz + toa5Rows(3));
    expectInputError(fu.string(), "line 2", "unknown column 'Uz'");
    ReadOptions mapped;
    mapped.columns = parseColumnMap("u=Ux_sonic");
    auto fg = dir.write("good.dat", good);
    expectInputError(fg.string(), "line 2", "unknown column 'Ux_sonic' (given with --columns u=Ux_sonic)", mapped);
    // Bad timestamp text.
    auto fts = dir.write("badtime.dat", kToa5Header + toa5Row("2012-13-07 12:00:00.05", 1, "2.0"));
    expectInputError(fts.string(), "line 5", "month out of range");
    // Wrong units.
    std::string cms = kToa5Header;
    cms.replace(cms.find("\"m/s\""), 5, "\"cm/s\"");
    auto fc = dir.write("cms.dat", cms + toa5Rows(3));
    expectInputError(fc.string(), "line 3", "column 'Ux' has units 'cm/s', expected m/s");
    // Latin-1 bytes (not UTF-8) in a header: shown as \xNN, so the message
    // stays valid UTF-8 wherever it is stored.
    std::string latin = kToa5Header;
    latin.replace(latin.find("\"m/s\""), 5, "\"\xb5m/s\"");
    auto fl = dir.write("latin1.dat", latin + toa5Rows(3));
    expectInputError(fl.string(), "line 3", "column 'Ux' has units '\\xB5m/s', expected m/s");
    // Header only.
    auto fh = dir.write("header.dat", kToa5Header);
    expectInputError(fh.string(), "", "no data records");
    // Header cut short.
    auto fs = dir.write("short.dat", kToa5Header.substr(0, kToa5Header.find('\n') + 1));
    expectInputError(fs.string(), "line 2", "file ends inside the 4-line TOA5 header");
}

TEST(WindReader, CliExitsWithCode2AndNamesFileAndLine) {
    TempDir dir;
    std::string trunc = kToa5Header + toa5Rows(9) + "\"2012-06-07 12:00:00.500\",1009,2.0,-1.5\n";
    auto ft = dir.write("truncated.dat", trunc);
    auto r = runCli({"wind", "blocks", ft.string()});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find(ft.string() + ": line 14: has 4 fields"), std::string::npos) << r.err;
    std::string text = kToa5Header + toa5Rows(2) + toa5Row("2012-06-07 12:00:00.150", 1002, "x1.0");
    auto fx = dir.write("text.dat", text);
    r = runCli({"wind", "blocks", fx.string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(fx.string() + ": line 7: column 3 (u): 'x1.0' is not a number"), std::string::npos) << r.err;
    std::string back = kToa5Header + toa5Rows(3) + toa5Row("2012-06-07 12:00:00.100", 1003, "2.0");
    auto fb = dir.write("backwards.dat", back);
    r = runCli({"wind", "blocks", fb.string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(fb.string() + ": line 8: time '2012-06-07 12:00:00.100' is before"), std::string::npos)
        << r.err;
    auto fg = dir.write("good.dat", kToa5Header + toa5Rows(30));
    r = runCli({"wind", "blocks", fg.string(), "--columns", "w=Uw"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(fg.string() + ": line 2: unknown column 'Uw'"), std::string::npos) << r.err;
    r = runCli({"wind", "blocks", fg.string(), "--columns", "x=Ux"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--columns: unknown role 'x'"), std::string::npos) << r.err;
    r = runCli({"wind", "blocks", (dir / "missing.dat").string()});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    // The good file works, with a block length that fits it.
    r = runCli({"wind", "blocks", fg.string(), "--block-s", "1"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("30 samples at 20 Hz"), std::string::npos) << r.out;
}

TEST(WindReader, GarbageNeverCrashes) {
    TempDir dir;
    std::mt19937_64 gen(42);
    for (int trial = 0; trial < 40; ++trial) {
        std::string bytes;
        const int n = 1 + static_cast<int>(gen() % 2000);
        for (int i = 0; i < n; ++i) {
            // Mostly printable CSV-ish characters, some control bytes.
            const char alphabet[] = "0123456789.,-\"\n\r eNAT:xyz#";
            bytes += gen() % 10 == 0 ? static_cast<char>(gen() % 256) : alphabet[gen() % (sizeof alphabet - 1)];
        }
        if (trial % 4 == 0) bytes = kToa5Header + bytes;
        if (trial % 4 == 1) bytes = "time,u,v,w\n" + bytes;
        auto f = dir.write("g" + std::to_string(trial) + ".dat", bytes);
        try {
            WindSeries s = readWindFiles({f.string()});
            EXPECT_EQ(s.u.size(), s.t.size());
        } catch (const InputError& e) {
            EXPECT_EQ(e.file(), f.string()) << e.what();
        }
    }
}

TEST(WindReader, CsvComponentsSecondsAndComments) {
    TempDir dir;
    auto f = dir.write("w.csv",
                       "# a comment\n"
                       "time,u,v,w\n"
                       "10.0,1,2,0.5\n"
                       "10.1,1.5,2,0.5\n"
                       "\n"
                       "10.2,2,2,0.5\n"
                       "# another comment\n"
                       "10.3,2.5,2,0.5\r\n");
    WindSeries s = readWindFiles({f.string()});
    EXPECT_EQ(s.timeKind, TimeKind::Seconds);
    EXPECT_EQ(s.startTime, "10");
    EXPECT_DOUBLE_EQ(s.rateHz, 10.0);
    ASSERT_EQ(s.size(), 4u);
    EXPECT_DOUBLE_EQ(s.u[3], 2.5);
    EXPECT_EQ(formatSeriesTime(s, 0.3), "10.3");
    // No header line.
    auto nh = dir.write("nh.csv", "0,1,2,3\n0.1,1,2,3\n");
    expectInputError(nh.string(), "line 1", "no header line");
    // Mixed time kinds.
    auto mix = dir.write("mix.csv", "time,u,v,w\n0,1,2,3\n2012-06-07 12:00:00,1,2,3\n");
    expectInputError(mix.string(), "line 3", "is not a number of seconds");
}

TEST(WindReader, CsvSpeedDirectionUsesMeteorologicalConvention) {
    TempDir dir;
    // From north (0 deg): blows towards -y. From east (90): towards -x.
    auto f = dir.write("sd.csv",
                       "time,speed,direction\n"
                       "2012-06-07T12:00:00,10,0\n"
                       "2012-06-07T12:00:01,10,90\n"
                       "2012-06-07T12:00:02,10,180\n"
                       "2012-06-07T12:00:03Z,10,270\n");
    WindSeries s = readWindFiles({f.string()});
    EXPECT_EQ(s.timeKind, TimeKind::Timestamp);
    EXPECT_EQ(s.startTime, "2012-06-07 12:00:00");
    EXPECT_DOUBLE_EQ(s.rateHz, 1.0);
    const double tol = 1e-12;
    EXPECT_NEAR(s.u[0], 0, tol);
    EXPECT_NEAR(s.v[0], -10, tol);
    EXPECT_NEAR(s.u[1], -10, tol);
    EXPECT_NEAR(s.v[1], 0, tol);
    EXPECT_NEAR(s.v[2], 10, tol);
    EXPECT_NEAR(s.u[3], 10, tol);
    EXPECT_DOUBLE_EQ(s.w[0], 0.0);
    // The block mean direction gives back the convention: all from 90 deg.
    auto g = dir.write("east.csv", "time,speed,direction\n0,5,90\n1,5,90\n2,5,90\n");
    WindSeries e = readWindFiles({g.string()});
    BlockStats b = calcBlockStats(e, 0, e.size());
    EXPECT_NEAR(b.meanDirectionRad, units::degToRad(90), 1e-12);
    EXPECT_NEAR(b.rmsSpeedMs, 5, 1e-12);
    // Negative speed: out of range (missing), not silently used.
    auto n = dir.write("neg.csv", "time,speed,direction\n0,5,90\n1,-5,90\n2,5,90\n");
    WindSeries ns = readWindFiles({n.string()});
    EXPECT_EQ(ns.quality.outOfRangeRecords, 1u);
    EXPECT_EQ(ns.quality.interpolated, 1u);
}

TEST(WindReader, ColumnMappingForCsvAndToa5) {
    TempDir dir;
    auto f = dir.write("m.csv", "Zeit,Ux,Uy,Uz,T\n0,1,2,3,20\n0.5,1,2,3,20\n1.0,1,2,3,20\n");
    ReadOptions o;
    o.columns = parseColumnMap("time=Zeit, u=Ux, v=Uy, w=Uz");
    WindSeries s = readWindFiles({f.string()}, o);
    EXPECT_DOUBLE_EQ(s.rateHz, 2.0);
    EXPECT_DOUBLE_EQ(s.w[1], 3.0);
    // Case-insensitive default names.
    auto g = dir.write("c.csv", "Time,U,V,W\n0,1,2,3\n1,1,2,3\n");
    EXPECT_EQ(readWindFiles({g.string()}).size(), 2u);
    // TOA5 with u and v swapped by mapping.
    auto t = dir.write("t.dat", kToa5Header + toa5Rows(10));
    ReadOptions sw;
    sw.columns = parseColumnMap("u=Uy,v=Ux");
    WindSeries ts = readWindFiles({t.string()}, sw);
    EXPECT_DOUBLE_EQ(ts.u[0], -1.5);
    EXPECT_THROW(parseColumnMap("u=Ux,u=Uy"), InputError);
    EXPECT_THROW(parseColumnMap("u"), InputError);
    EXPECT_THROW(parseColumnMap("u="), InputError);
    EXPECT_NO_THROW(parseColumnMap("diag="));
}

TEST(WindReader, NanAndDiagnosticRecordsBecomeGaps) {
    TempDir dir;
    std::string rows = toa5Rows(10);
    rows += toa5Row("2012-06-07 12:00:00.550", 1010, "\"NAN\"", "\"NAN\"", "\"NAN\"");
    rows += toa5Row("2012-06-07 12:00:00.600", 1011, "2.0", "-1.5", "0.1", "61440");  // CSAT3 flags set
    rows += toa5Rows(10, 12);
    auto f = dir.write("nan.dat", kToa5Header + rows);
    WindSeries s = readWindFiles({f.string()});
    EXPECT_EQ(s.quality.nanRecords, 1u);
    EXPECT_EQ(s.quality.diagnosticRecords, 1u);
    EXPECT_EQ(s.quality.interpolated, 2u);
    EXPECT_EQ(s.quality.missing, 0u);
    EXPECT_EQ(s.flags[10], SampleFlag::Interpolated);
    // Linear interpolation between record 9 (u = 2.02) and 12 (u = 2.05).
    EXPECT_NEAR(s.u[10], 2.02 + (2.05 - 2.02) / 3, 1e-12);
    EXPECT_NEAR(s.u[11], 2.02 + 2 * (2.05 - 2.02) / 3, 1e-12);
    // diag= disables the diagnostic column: the record is used.
    ReadOptions o;
    o.columns = parseColumnMap("diag=");
    WindSeries s2 = readWindFiles({f.string()}, o);
    EXPECT_EQ(s2.quality.diagnosticRecords, 0u);
    EXPECT_EQ(s2.flags[11], SampleFlag::Original);
}

// Records at 10 Hz of a smooth signal; used by the gap and spike tests.
std::vector<WindRecord> smoothRecords(std::size_t n) {
    std::vector<WindRecord> r(n);
    for (std::size_t i = 0; i < n; ++i) {
        r[i].timeMicros = static_cast<std::int64_t>(i) * 100000;
        r[i].u = 5 + std::sin(0.05 * double(i));
        r[i].v = 1 + 0.5 * std::cos(0.03 * double(i));
        r[i].w = 0.2 * std::sin(0.11 * double(i));
    }
    return r;
}

TEST(WindQuality, ShortGapsInterpolatedLongGapsMissingAndCounted) {
    std::vector<WindRecord> r = smoothRecords(400);
    // Remove 10 records (1.0 s at 10 Hz: the limit, interpolated) and 11 (1.1 s: missing).
    std::vector<WindRecord> kept;
    for (std::size_t i = 0; i < r.size(); ++i)
        if (!(i >= 100 && i < 110) && !(i >= 200 && i < 211)) kept.push_back(r[i]);
    QualityOptions q;
    q.spikes.enabled = false;
    WindSeries s = assembleSeries(kept, TimeKind::Seconds, q);
    ASSERT_EQ(s.size(), 400u);
    EXPECT_DOUBLE_EQ(s.rateHz, 10.0);
    EXPECT_EQ(s.quality.interpolated, 10u);
    EXPECT_EQ(s.quality.missing, 11u);
    EXPECT_EQ(s.quality.shortGaps, 1u);
    EXPECT_EQ(s.quality.longGaps, 1u);
    EXPECT_NEAR(s.quality.longestGapS, 1.1, 1e-9);
    for (std::size_t i = 100; i < 110; ++i) {
        const double f = double(i - 99) / 11.0;
        EXPECT_NEAR(s.u[i], r[99].u + f * (r[110].u - r[99].u), 1e-12) << i;
        EXPECT_EQ(s.flags[i], SampleFlag::Interpolated);
    }
    for (std::size_t i = 200; i < 211; ++i) {
        EXPECT_TRUE(std::isnan(s.u[i]) && std::isnan(s.v[i]) && std::isnan(s.w[i])) << i;
        EXPECT_EQ(s.flags[i], SampleFlag::Missing);
    }
    EXPECT_EQ(countMissing(s), 11u);
    // A larger limit interpolates both.
    q.maxGapS = 1.1;
    WindSeries s2 = assembleSeries(kept, TimeKind::Seconds, q);
    EXPECT_EQ(s2.quality.interpolated, 21u);
    EXPECT_EQ(s2.quality.missing, 0u);
}

TEST(WindQuality, IrregularTimestampsAreResampled) {
    std::vector<WindRecord> r = smoothRecords(50);
    // Jitter record 20 by 30 ms (0.3 of an interval): off-grid, grid point 20 interpolated.
    r[20].timeMicros += 30000;
    r[20].u = 5 + std::sin(0.05 * 20.3);
    QualityOptions q;
    q.spikes.enabled = false;
    WindSeries s = assembleSeries(r, TimeKind::Seconds, q);
    EXPECT_DOUBLE_EQ(s.rateHz, 10.0);
    EXPECT_EQ(s.quality.offGridRecords, 1u);
    EXPECT_EQ(s.quality.interpolated, 1u);
    EXPECT_EQ(s.flags[20], SampleFlag::Interpolated);
    const double expect = r[19].u + (r[20].u - r[19].u) * (100000.0 / 130000.0);
    EXPECT_NEAR(s.u[20], expect, 1e-12);
    // A record 5 ms off stays on the grid (tolerance 10 % of an interval).
    std::vector<WindRecord> r2 = smoothRecords(50);
    r2[30].timeMicros += 5000;
    WindSeries s2 = assembleSeries(r2, TimeKind::Seconds, q);
    EXPECT_EQ(s2.quality.offGridRecords, 0u);
    EXPECT_DOUBLE_EQ(s2.u[30], r2[30].u);
}

TEST(WindQuality, SpikesFlaggedAndReplacedGustsLeftAlone) {
    std::vector<WindRecord> r = smoothRecords(600);
    // Add small deterministic "turbulence" so the MAD is not zero.
    std::mt19937_64 gen(7);
    for (auto& x : r) x.u += 0.05 * (double(gen() >> 11) * 0x1.0p-53 - 0.5);
    const std::vector<WindRecord> clean = r;
    r[100].u += 8.0;                 // single-sample spike
    r[300].v -= 5.0;                 // single-sample spike in v
    r[301].v -= 5.0;                 // ... two samples long
    for (int i = 450; i < 465; ++i)  // a 1.5 s excursion: not a spike (too long)
        r[i].u += 3.0;
    QualityOptions q;
    WindSeries s = assembleSeries(r, TimeKind::Seconds, q);
    EXPECT_EQ(s.quality.spikes, 3u);
    EXPECT_EQ(s.quality.spikesReplaced, 3u);
    EXPECT_EQ(s.flags[100], SampleFlag::SpikeReplaced);
    EXPECT_EQ(s.flags[300], SampleFlag::SpikeReplaced);
    EXPECT_EQ(s.flags[301], SampleFlag::SpikeReplaced);
    // Replaced by the interpolation of the neighbours (all components).
    EXPECT_NEAR(s.u[100], 0.5 * (r[99].u + r[101].u), 1e-12);
    EXPECT_NEAR(s.v[300], r[299].v + (r[302].v - r[299].v) / 3, 1e-12);
    for (int i = 450; i < 465; ++i) EXPECT_EQ(s.flags[i], SampleFlag::Original) << i;
    EXPECT_DOUBLE_EQ(s.u[455], r[455].u);
    // The clean series has no spike.
    WindSeries c = assembleSeries(clean, TimeKind::Seconds, q);
    EXPECT_EQ(c.quality.spikes, 0u);
    // keep: flagged and counted but unchanged.
    q.spikes.replace = false;
    WindSeries k = assembleSeries(r, TimeKind::Seconds, q);
    EXPECT_EQ(k.quality.spikes, 3u);
    EXPECT_EQ(k.quality.spikesReplaced, 0u);
    EXPECT_EQ(k.flags[100], SampleFlag::SpikeKept);
    EXPECT_DOUBLE_EQ(k.u[100], r[100].u);
}

TEST(WindQuality, FindSpikesThresholdAndFloor) {
    // Constant signal with one outlier: MAD = 0, so the floor decides.
    std::vector<double> x(101, 3.0);
    x[50] = 3.4;
    SpikeOptions o;  // floor 0.5 m/s
    EXPECT_FALSE(findSpikes(x, 21, o)[50]);
    x[50] = 3.6;
    EXPECT_TRUE(findSpikes(x, 21, o)[50]);
    // NaNs are skipped and never flagged.
    x[49] = std::nan("");
    auto f = findSpikes(x, 21, o);
    EXPECT_FALSE(f[49]);
    EXPECT_TRUE(f[50]);
    // Pattern -1, 0, 1 repeated: in a 51-sample window, median 0 and MAD 1,
    // so the threshold is 7 * 1.4826 = 10.378 (spike placed on a 0).
    std::vector<double> y(201);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = double(i % 3) - 1.0;
    ASSERT_EQ(y[100], 0.0);
    y[100] = 10.3;
    EXPECT_FALSE(findSpikes(y, 51, o)[100]);
    y[100] = 10.5;
    EXPECT_TRUE(findSpikes(y, 51, o)[100]);
    // Three consecutive outliers are a spike; five are an excursion, left alone.
    std::vector<double> z = y;
    for (std::size_t i = 99; i <= 101; ++i) z[i] = 30;
    auto f3 = findSpikes(z, 51, o);
    EXPECT_TRUE(f3[99] && f3[100] && f3[101]);
    EXPECT_FALSE(f3[98] || f3[102]);
    for (std::size_t i = 98; i <= 102; ++i) z[i] = 30;
    auto f5 = findSpikes(z, 51, o);
    for (std::size_t i = 90; i <= 110; ++i) EXPECT_FALSE(f5[i]) << i;
}

TEST(WindTime, TimestampsRoundTripAndReject) {
    auto t = parseTimestamp("2012-06-07 12:45:00.05");
    ASSERT_TRUE(t);
    EXPECT_EQ(formatTimestamp(*t), "2012-06-07 12:45:00.05");
    EXPECT_EQ(*parseTimestamp("2012-06-07 12:45:00.05") - *parseTimestamp("2012-06-07 12:45:00"), 50000);
    EXPECT_EQ(*parseTimestamp("1970-01-01 00:00:00"), 0);
    EXPECT_EQ(*parseTimestamp("2000-03-01 00:00:00") - *parseTimestamp("2000-02-28 00:00:00"), 2LL * 86400000000LL);
    EXPECT_EQ(formatTimestamp(*parseTimestamp("2012-12-31T23:59:59.999999")), "2012-12-31 23:59:59.999999");
    std::string why;
    EXPECT_FALSE(parseTimestamp("2013-02-29 00:00:00", &why));
    EXPECT_NE(why.find("day out of range"), std::string::npos);
    EXPECT_FALSE(parseTimestamp("2012-06-07 24:00:00", &why));
    EXPECT_FALSE(parseTimestamp("2012-06-07 12:00:00+02:00", &why));
    EXPECT_NE(why.find("time-zone"), std::string::npos);
    EXPECT_FALSE(parseTimestamp("12.5"));
    EXPECT_FALSE(parseTimestamp("2012-06-07 12:00"));
}

}  // namespace
}  // namespace boresight::wind
