// The wind and scan sweeps as front-ends of the campaign engine: the sweeps
// they build, the scan table layouts, and end to end through the CLI on the
// reference model with short cases (tables agree with the run summaries,
// feedforward helps, infeasible elevations and mixed sweeps are refused,
// reruns resume).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "src/campaign/studies.hpp"
#include "src/campaign/sweep.hpp"
#include "src/common/error.hpp"
#include "support/test_util.hpp"

namespace fs = std::filesystem;
using namespace boresight;
using namespace boresight::campaign;
using boresight::testing::CliResult;
using boresight::testing::runCli;
using boresight::testing::sourcePath;
using boresight::testing::TempDir;

namespace {

constexpr double kCsvTol = 1e-9;  // CSV tables hold 10 significant digits (relative for values above 1)

const std::string kModel = sourcePath("models/atlast50-lumped/atlast50-lumped.urdf");

/// CSV as rows of cells (no quoted commas in the tables read here).
std::vector<std::vector<std::string>> readCsv(const fs::path& p) {
    std::vector<std::vector<std::string>> rows;
    std::ifstream in(p);
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
        rows.push_back(cells);
    }
    return rows;
}

nlohmann::json readJson(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
}

CaseRow scanRow(double el, bool ff, double base) {
    CaseRow r;
    r.status = CaseStatus::Done;
    r.caseType = "scan";
    r.elevationDeg = el;
    r.scanFeedforward = ff;
    // figureColumns(): {pe,control,residual,pe_corrected,residual_corrected}_{xel,el}_{static,dynamic,peak}
    for (const auto& c : figureColumns()) {
        double v = 0;
        if (c.find("_dynamic") != std::string::npos) {
            const int q = c.rfind("pe_corrected_", 0) == 0        ? 3
                          : c.rfind("residual_corrected_", 0) == 0 ? 4
                          : c.rfind("pe_", 0) == 0                 ? 0
                          : c.rfind("control_", 0) == 0            ? 1
                                                                   : 2;
            const int a = c.find("_xel_") != std::string::npos ? 0 : 1;
            v = base + 10 * q + a;
        }
        r.figures.push_back(v);
    }
    return r;
}

}  // namespace

TEST(StudySweeps, WindSweepExpandsToTheProductWithTheGivenValues) {
    StudyOptions s;
    s.modelPath = kModel;
    WindSweepOptions w;
    w.durationS = 30;
    w.settlingS = 5;
    const std::string text = windSweepText(s, w);
    const Sweep sw = parseSweep(text, "wind-sweep.yaml", "/tmp");
    ASSERT_EQ(sw.cases.size(), 3u * 3u * 5u);
    std::map<std::tuple<double, double, double>, int> seen;
    for (const auto& c : sw.cases) {
        const auto& j = c.caseJson;
        EXPECT_EQ(j.at("type"), "tracking");
        EXPECT_EQ(j.at("duration_s").get<double>(), 30);
        EXPECT_EQ(j.at("settling_s").get<double>(), 5);
        EXPECT_EQ(j.at("model"), kModel);
        ++seen[{j.at("pose").at("elevation_deg").get<double>(), j.at("wind").at("speed_ms").get<double>(),
                j.at("wind").at("angle_of_attack_deg").get<double>()}];
    }
    for (double el : {20.0, 60.0, 90.0})
        for (double v : {3.5, 9.0, 15.0})
            for (double a : {0.0, 45.0, 90.0, 135.0, 180.0}) EXPECT_EQ((seen[{el, v, a}]), 1) << el << " " << v << " " << a;
    // Every case is valid as `boresight run` sees it.
    for (const auto& e : validateCases(sw)) EXPECT_EQ(e, "");
}

TEST(StudySweeps, WindModelOptionsSetTheirKeysInEveryCase) {
    StudyOptions s;
    s.modelPath = kModel;
    WindSweepOptions w;
    w.elevationsDeg = {20, 60};
    w.speedsMs = {9};
    w.anglesDeg = {0, 90};
    w.durationS = 30;
    w.settlingS = 5;
    // Without the options: none of the keys, so an earlier sweep's folder resumes unchanged.
    const std::string plain = windSweepText(s, w);
    for (const char* key : {"field:", "profile:", "roughness_length_m:", "length_scale_law:", "shear_fluctuations:"})
        EXPECT_EQ(plain.find(key), std::string::npos) << key;
    // The coherent field with the EN 1991-1-4 laws.
    w.field = "coherent";
    w.profile = "log";
    w.roughnessLengthM = 0.05;
    w.lengthScaleLaw = "en1991";
    Sweep sw = parseSweep(windSweepText(s, w), "wind-sweep.yaml", "/tmp");
    ASSERT_EQ(sw.cases.size(), 4u);
    for (const auto& c : sw.cases) {
        const auto& wind = c.caseJson.at("wind");
        EXPECT_EQ(wind.at("field"), "coherent");
        EXPECT_EQ(wind.at("profile"), "log");
        EXPECT_EQ(wind.at("roughness_length_m").get<double>(), 0.05);
        EXPECT_EQ(wind.at("length_scale_law"), "en1991");
        EXPECT_FALSE(wind.contains("shear_fluctuations"));
    }
    for (const auto& e : validateCases(sw)) EXPECT_EQ(e, "");
    // The names as the case parser reads them, written in their canonical form (one case, one id).
    WindSweepOptions u = w;
    u.profile = "LOG";
    u.lengthScaleLaw = "EN";
    EXPECT_EQ(windSweepText(s, u), windSweepText(s, w));
    // The single-series field with the shear on the mean only.
    WindSweepOptions v = w;
    v.field = "series";
    v.profile = "power";
    v.roughnessLengthM.reset();
    v.lengthScaleLaw = "iec";
    v.shearFluctuations = false;
    sw = parseSweep(windSweepText(s, v), "wind-sweep.yaml", "/tmp");
    ASSERT_EQ(sw.cases.size(), 4u);
    for (const auto& c : sw.cases) {
        const auto& wind = c.caseJson.at("wind");
        EXPECT_EQ(wind.at("field"), "series");
        EXPECT_EQ(wind.at("profile"), "power");
        EXPECT_FALSE(wind.contains("roughness_length_m"));
        EXPECT_EQ(wind.at("length_scale_law"), "iec");
        EXPECT_EQ(wind.at("shear_fluctuations").get<bool>(), false);
    }
    for (const auto& e : validateCases(sw)) EXPECT_EQ(e, "");
}

TEST(StudySweeps, BadWindModelValuesAreRefusedNamingTheOption) {
    StudyOptions s;
    s.modelPath = kModel;
    auto refusedFor = [&](const WindSweepOptions& bad) -> std::string {
        try {
            windSweepText(s, bad);
        } catch (const InputError& e) {
            return e.where() + ": " + e.reason();
        }
        return "accepted";
    };
    auto where = [&](const WindSweepOptions& bad) {
        const std::string r = refusedFor(bad);
        return r.substr(0, r.find(':'));
    };
    WindSweepOptions b;
    b.field = "grid";
    EXPECT_EQ(where(b), "--field");
    b = {};
    b.profile = "linear";
    EXPECT_EQ(where(b), "--profile");
    b = {};
    b.lengthScaleLaw = "esdu";
    EXPECT_EQ(where(b), "--length-scale-law");
    for (double z0 : {std::nan(""), -0.1, 0.0, 1e-6, 10.0, 11.0, double(INFINITY)}) {
        b = {};
        b.roughnessLengthM = z0;
        EXPECT_EQ(where(b), "--roughness-length") << z0;
    }
    b = {};
    b.roughnessLengthM = 3;   // fine for the series field (below z_ref = 10 m)...
    EXPECT_EQ(refusedFor(b), "accepted");
    b.field = "coherent";     // ...not for the coherent one, whose grid starts at 2 m
    EXPECT_NE(refusedFor(b).find("lowest row"), std::string::npos) << refusedFor(b);
    b = {};
    b.field = "coherent";
    b.shearFluctuations = false;
    EXPECT_EQ(where(b), "--shear-fluctuations");
    b.field = "series";
    EXPECT_EQ(refusedFor(b), "accepted");
    EXPECT_TRUE(parseBoolOption("true", "--shear-fluctuations"));
    EXPECT_FALSE(parseBoolOption("false", "--shear-fluctuations"));
    for (const char* bad : {"", "yes", "0", "False", "true "}) {
        try {
            parseBoolOption(bad, "--shear-fluctuations");
            ADD_FAILURE() << "accepted '" << bad << "'";
        } catch (const InputError& e) {
            EXPECT_EQ(e.where(), "--shear-fluctuations");
        }
    }
}

TEST(StudySweeps, ScanSweepRunsEachElevationWithoutAndWithFeedforward) {
    StudyOptions s;
    s.modelPath = kModel;
    ScanSweepOptions o;
    o.elevationsDeg = {20, 45};
    const Sweep sw = parseSweep(scanSweepText(s, o), "scan-sweep.yaml", "/tmp");
    ASSERT_EQ(sw.cases.size(), 4u);
    int ffOn = 0;
    for (const auto& c : sw.cases) {
        EXPECT_EQ(c.caseJson.at("scan").at("pattern"), "lissajous_daisy");
        EXPECT_FALSE(c.caseJson.contains("duration_s"));  // the whole pattern
        ffOn += c.caseJson.at("scan").at("feedforward").get<bool>() ? 1 : 0;
    }
    EXPECT_EQ(ffOn, 2);
}

TEST(StudySweeps, BadListsAreRefusedNamingTheOption) {
    EXPECT_EQ(parseNumberList("20, 60,90", "--elevations"), (std::vector<double>{20, 60, 90}));
    for (const char* bad : {"", "20,,60", "20,x", "1e400", "20;60"}) {
        try {
            parseNumberList(bad, "--elevations");
            ADD_FAILURE() << "accepted '" << bad << "'";
        } catch (const InputError& e) {
            EXPECT_EQ(e.where(), "--elevations");
        }
    }
    StudyOptions s;
    s.modelPath = kModel;
    WindSweepOptions w;
    w.elevationsDeg = {20, 20};
    EXPECT_THROW(windSweepText(s, w), InputError);
    w.elevationsDeg = {95};
    EXPECT_THROW(windSweepText(s, w), InputError);
    w.elevationsDeg = {20};
    w.speedsMs = {-3};
    EXPECT_THROW(windSweepText(s, w), InputError);
    w.speedsMs = {9};
    w.settlingS = w.durationS;
    EXPECT_THROW(windSweepText(s, w), InputError);
    s.modelPath = "/nonexistent/model.urdf";
    w.settlingS = 20;
    EXPECT_THROW(windSweepText(s, w), InputError);
    s.modelPath = kModel;
    // Values the tables would merge into one row, and the same angle twice.
    auto refusedFor = [&](const WindSweepOptions& bad) -> std::string {
        try {
            windSweepText(s, bad);
        } catch (const InputError& e) {
            return e.where();
        }
        return "accepted";
    };
    WindSweepOptions ok;
    EXPECT_NO_THROW(windSweepText(s, ok));
    WindSweepOptions b = ok;
    b.speedsMs = {9, 9.03};
    EXPECT_EQ(refusedFor(b), "--speeds");
    b = ok;
    b.elevationsDeg = {20, 20.005};
    EXPECT_EQ(refusedFor(b), "--elevations");
    b = ok;
    b.anglesDeg = {0, 360};
    EXPECT_EQ(refusedFor(b), "--angles");
    b = ok;
    b.anglesDeg = {-90, 270};
    EXPECT_EQ(refusedFor(b), "--angles");
    b = ok;
    b.azimuthDeg = std::nan("");
    EXPECT_EQ(refusedFor(b), "--azimuth");
    b = ok;
    b.budgetElevationDeg = 30;  // given, and not one of the elevations
    EXPECT_EQ(refusedFor(b), "--budget-elevation");
    b = ok;
    b.elevationsDeg = {60};  // the default budget elevation (20) need not be simulated
    EXPECT_NO_THROW(windSweepText(s, b));
    b = ok;
    b.azimuthDeg = 1e-310;  // subnormal: a number, not a crash
    EXPECT_NO_THROW(windSweepText(s, b));
    for (const char* bad : {"0x14", "20,", "nan", "inf"}) EXPECT_THROW(parseNumberList(bad, "--speeds"), InputError) << bad;
    EXPECT_EQ(parseNumberList("1e-310", "--azimuth").size(), 1u);
}

TEST(StudySweeps, APoseOutsideTheJointLimitsIsRefusedBeforeRunning) {
    TempDir dir;
    // The reference model's elevation joint runs from 5 deg.
    const CliResult r = runCli({"wind", "sweep", kModel, "--elevations", "0,20", "--speeds", "9", "--angles", "0",
                                "--budget-elevation", "20", "--duration", "2", "--settling", "0", "--quiet", "--out",
                                (dir / "w").string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("outside the limits"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("el0"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "w" / "campaign" / "runs"));
}

TEST(StudySweeps, ScanLayoutPutsEachFigureInItsRowAndColumn) {
    const std::vector<CaseRow> rows = {scanRow(20, false, 100), scanRow(20, true, 1), scanRow(45, false, 200),
                                       scanRow(45, true, 2)};
    const Table t = scanLayoutTable(rows);
    ASSERT_EQ(t.header, (std::vector<std::string>{"quantity", "axis", "feedforward", "EL 20 deg [arcsec]",
                                                  "EL 45 deg [arcsec]"}));
    ASSERT_EQ(t.rows.size(), 5u * 2u * 2u);
    for (const auto& r : t.rows) {
        const int q = r[0].text == "total"                           ? 0
                      : r[0].text == "control"                       ? 1
                      : r[0].text == "residual"                      ? 2
                      : r[0].text == "total after pointing model"    ? 3
                                                                     : 4;
        const int a = r[1].text == "XEL" ? 0 : 1;
        const bool ff = r[2].text == "on";
        ASSERT_TRUE(r[3].value && r[4].value);
        EXPECT_DOUBLE_EQ(*r[3].value, (ff ? 1 : 100) + 10 * q + a);
        EXPECT_DOUBLE_EQ(*r[4].value, (ff ? 2 : 200) + 10 * q + a);
    }
    const Table g = feedforwardGainTable(rows);
    ASSERT_EQ(g.rows.size(), 4u);  // XEL, EL x 20, 45
    // control XEL at EL 20: off 110, on 11
    EXPECT_EQ(g.rows[0][0].text, "XEL");
    EXPECT_DOUBLE_EQ(*g.rows[0][4].value, 110.0 / 11.0);
}

// End to end: 12 s of the scan at EL 20 and 30 deg, feedforward off and on.
TEST(StudySweeps, ScanSweepWritesTheDecompositionTheTimePlotsAndAgreesWithTheRuns) {
    TempDir dir;
    const fs::path out = dir / "scan";
    const CliResult r = runCli({"scan", "sweep", kModel, "--elevations", "20,30", "--duration", "12", "--settling",
                                "2", "--workers", "2", "--quiet", "--out", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    ASSERT_TRUE(fs::exists(out / "report.md"));
    const auto csv = readCsv(out / "tables" / "scan_layout.csv");
    ASSERT_EQ(csv.size(), 1u + 20u);   // 5 quantities x 2 axes x 2 feedforward settings
    EXPECT_EQ(csv[0], (std::vector<std::string>{"quantity", "axis", "feedforward", "EL 20 deg [arcsec]",
                                                "EL 30 deg [arcsec]"}));
    // Each cell equals the summary.json of its run.
    std::map<std::string, nlohmann::json> summaries;  // "el-ff" -> summary
    for (const auto& e : fs::directory_iterator(out / "campaign" / "runs")) {
        const nlohmann::json j = readJson(e.path() / "summary.json");
        const double el = j.at("pose_deg").at("elevation").get<double>();
        const bool ff = e.path().filename().string().find("ffon") != std::string::npos;
        summaries[std::to_string(std::lround(el)) + (ff ? "-on" : "-off")] = j;
    }
    ASSERT_EQ(summaries.size(), 4u);
    const std::map<std::string, std::string> group = {{"total", "pe_arcsec"}, {"control", "control_arcsec"},
                                                      {"residual", "residual_arcsec"},
                                                      {"total after pointing model", "pe_corrected_arcsec"},
                                                      {"residual after pointing model", "residual_corrected_arcsec"}};
    for (std::size_t i = 1; i < csv.size(); ++i) {
        const auto& row = csv[i];
        ASSERT_EQ(row.size(), 5u);
        for (int k = 0; k < 2; ++k) {
            const std::string key = std::string(k == 0 ? "20" : "30") + "-" + row[2];
            const double want = summaries.at(key).at(group.at(row[0])).at(row[1] == "XEL" ? "xel" : "el").at("dynamic");
            EXPECT_NEAR(std::stod(row[3 + k]), want, kCsvTol * std::max(1.0, want)) << row[0] << " " << row[1] << " " << key;
        }
    }
    // Feedforward reduces the control contribution of both axes.
    for (const char* el : {"20", "30"})
        for (const char* ax : {"xel", "el"})
            EXPECT_LT(summaries.at(std::string(el) + "-on").at("control_arcsec").at(ax).at("dynamic").get<double>(),
                      summaries.at(std::string(el) + "-off").at("control_arcsec").at(ax).at("dynamic").get<double>());
    EXPECT_TRUE(fs::exists(out / "tables" / "scan_feedforward.csv"));
    EXPECT_TRUE(fs::exists(out / "tables" / "scan_layout.tex"));
    for (const char* p : {"plots/scan_el20_ff-off_pe.png", "plots/scan_el20_ff-on_pe.svg"})
        EXPECT_TRUE(fs::exists(out / p)) << p;
    const std::string md = boresight::testing::readText(out / "report.md");
    EXPECT_NE(md.find("Scan-induced pointing error: quantity x axis x elevation"), std::string::npos);
    EXPECT_NE(md.find("plots/scan_el20_ff-on_pe.png"), std::string::npos);

    // The same command again: nothing to run, same table.
    const std::string before = boresight::testing::readText(out / "tables" / "scan_layout.csv");
    const CliResult again = runCli({"scan", "sweep", kModel, "--elevations", "20,30", "--duration", "12", "--settling",
                                    "2", "--workers", "2", "--quiet", "--out", out.string()});
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_NE(again.out.find("4 done before, 0 to run"), std::string::npos) << again.out;
    EXPECT_EQ(boresight::testing::readText(out / "tables" / "scan_layout.csv"), before);

    // Other settings into the same folder: refused (the tables would mix sweeps) unless --prune.
    const CliResult mixed = runCli({"scan", "sweep", kModel, "--elevations", "20", "--duration", "10", "--settling", "2",
                                    "--quiet", "--out", out.string()});
    EXPECT_EQ(mixed.exitCode, 2);
    EXPECT_NE(mixed.err.find("--prune"), std::string::npos) << mixed.err;
}

TEST(StudySweeps, AFolderHoldingOtherFilesIsNotWrittenInto) {
    TempDir dir;
    dir.write("mine/report.md", "my notes\n");
    const CliResult r = runCli({"scan", "sweep", kModel, "--elevations", "20", "--duration", "5", "--settling", "1",
                                "--quiet", "--out", (dir / "mine").string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("not a sweep folder"), std::string::npos) << r.err;
    EXPECT_EQ(boresight::testing::readText(dir / "mine" / "report.md"), "my notes\n");
}

TEST(StudySweeps, AScanSweepAboveTheFeasibleElevationIsRefusedBeforeRunning) {
    TempDir dir;
    const CliResult r = runCli({"scan", "sweep", kModel, "--elevations", "20,50", "--duration", "5", "--settling", "1", "--quiet", "--out",
                                (dir / "s").string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("Highest feasible centre elevation"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("el50"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "s" / "campaign" / "runs"));
}

// End to end: 2 speeds x 2 angles at EL 20, 6 s each.
TEST(StudySweeps, WindSweepTablesAreMeansOverTheAnglesOfTheRuns) {
    TempDir dir;
    const fs::path out = dir / "wind";
    const CliResult r = runCli({"wind", "sweep", kModel, "--elevations", "20", "--speeds", "3.5,9", "--angles", "0,90",
                                "--duration", "6", "--settling", "1", "--workers", "2", "--quiet", "--out",
                                out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    // Mean over the angles from the run summaries.
    std::map<long, std::vector<nlohmann::json>> bySpeed;  // speed*10 -> summaries
    for (const auto& e : fs::directory_iterator(out / "campaign" / "runs")) {
        const std::string name = e.path().filename().string();
        bySpeed[name.find("-v3.5-") != std::string::npos ? 35 : 90].push_back(readJson(e.path() / "summary.json"));
    }
    ASSERT_EQ(bySpeed[35].size(), 2u);
    ASSERT_EQ(bySpeed[90].size(), 2u);
    const auto all = readCsv(out / "tables" / "wind_pe_all.csv");
    ASSERT_EQ(all.size(), 3u);
    const auto& h = all[0];
    const auto col = [&](const std::string& name) {
        for (std::size_t i = 0; i < h.size(); ++i)
            if (h[i] == name) return i;
        ADD_FAILURE() << "no column " << name;
        return std::size_t(0);
    };
    for (std::size_t i = 1; i < all.size(); ++i) {
        const long key = std::lround(std::stod(all[i][col("wind [m/s]")]) * 10);
        double xel = 0, ctrlEl = 0;
        for (const auto& j : bySpeed.at(key)) {
            xel += j.at("pe_arcsec").at("xel").at("dynamic").get<double>() / 2;
            ctrlEl += j.at("control_arcsec").at("el").at("dynamic").get<double>() / 2;
        }
        EXPECT_NEAR(std::stod(all[i][col("PE XEL mean")]), xel, kCsvTol);
        EXPECT_NEAR(std::stod(all[i][col("control EL mean")]), ctrlEl, kCsvTol);
    }
    // Budget rows for the three default allocations; 15 m/s was not simulated (n/a).
    const auto budget = readCsv(out / "tables" / "budget.csv");
    ASSERT_EQ(budget.size(), 4u);
    EXPECT_TRUE(fs::exists(out / "plots" / "wind_pe_vs_speed.png"));
    EXPECT_NE(boresight::testing::readText(out / "report.md").find("## Wind sweep"), std::string::npos);
}
