// The campaign report's chosen case (`campaign report --case NAME`): the
// spectra of its run directory and its per-mode contribution table. On a
// mini-model campaign run with the modal solver the table's modal run is the
// campaign's run of the case, so the report's figures are checked against
// the database; the cumulative RMS of the spectra against the dynamic PE
// (issue 17: within 1 %); the shares against the documented rule (they add up
// to 100 %, the sum of own shares is what the sum row says).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "src/campaign/database.hpp"
#include "support/test_util.hpp"

namespace fs = std::filesystem;
using namespace boresight;
using namespace boresight::campaign;
using boresight::testing::CliResult;
using boresight::testing::readText;
using boresight::testing::runCli;
using boresight::testing::sourcePath;
using boresight::testing::TempDir;

namespace {

constexpr double kCumulativeRmsVsDynamic = 0.01;   // issue 17: within 1 %
constexpr double kSameRunRel = 1e-9;               // the same modal run; CSV/JSON hold >= 10 digits
constexpr double kSumOfSharesPercent = 1e-6;       // the rule: shares add up to 100 % (CSV: 10 digits)

/// CSV rows (fields in double quotes may hold commas and doubled quotes).
std::vector<std::vector<std::string>> csvRows(const fs::path& file) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(readText(file));
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> f(1);
        bool quoted = false;
        for (std::size_t i = 0; i < line.size(); ++i) {
            const char ch = line[i];
            if (quoted && ch == '"' && i + 1 < line.size() && line[i + 1] == '"') f.back() += '"', ++i;
            else if (ch == '"') quoted = !quoted;
            else if (ch == ',' && !quoted) f.emplace_back();
            else f.back() += ch;
        }
        rows.push_back(f);
    }
    return rows;
}

/// Two torque steps on the mini model's M2 unit at a held pose, run with the modal solver.
class ReportCase : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir();
        dir_->write("mini.yaml", "campaign: mini-psd\n"
                                 "case_name: \"step{excitation.0.torque_nm}\"\n"
                                 "base:\n"
                                 "  model: " + sourcePath("models/mini/mini.urdf") + "\n"
                                 "  pose: {azimuth_deg: 30, elevation_deg: 40}\n"
                                 "  duration_s: 10\n"
                                 "  settling_s: 1\n"
                                 "  output: {frames_hz: 0}\n"
                                 "  excitation:\n"
                                 "    - {type: torque_step, link: m2_unit, axis: [0, 1, 1], torque_nm: 2000, time_s: 2}\n"
                                 "axes:\n"
                                 "  excitation.0.torque_nm: [1000, 2000]\n");
        const CliResult r = runCli({"campaign", (dir_->path() / "mini.yaml").string(), "--out",
                                    (dir_->path() / "c").string(), "--workers", "2", "--solver", "modal", "--quiet"});
        ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    }
    static void TearDownTestSuite() { delete dir_; }
    static fs::path campaign() { return dir_->path() / "c"; }
    static TempDir* dir_;
};
TempDir* ReportCase::dir_ = nullptr;

}  // namespace

TEST_F(ReportCase, ReportHoldsTheSpectraAndTheContributionTableOfTheCase) {
    CaseRow row;
    {
        Database db((campaign() / "campaign.sqlite").string(), true);
        bool found = false;
        for (const CaseRow& r : db.loadCases())
            if (r.name == "step2000") row = r, found = true;
        ASSERT_TRUE(found) << "no case step2000 in the campaign";
    }
    ASSERT_EQ(row.status, CaseStatus::Done) << row.error;
    const fs::path rep = dir_->path() / "rep";
    const CliResult r =
        runCli({"campaign", "report", campaign().string(), "--out", rep.string(), "--no-margins", "--case", "step2000"});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    const std::string md = readText(rep / "report.md");
    EXPECT_NE(md.find("## Case step2000: spectra and per-mode contributions"), std::string::npos) << md;
    EXPECT_NE(md.find("## Per-mode contributions to the dynamic PE of step2000"), std::string::npos) << md;
    if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
        EXPECT_NE(md.find("![step2000: pointing error spectra"), std::string::npos) << md;
        EXPECT_TRUE(fs::exists(rep / "plots" / "case_psd.svg"));
        EXPECT_TRUE(fs::exists(rep / "plots" / "case_psd.png"));
    }

    // The spectra are the case's: their cumulative RMS at the top frequency is its dynamic PE.
    const auto psd = csvRows(rep / "plots" / "case_psd.csv");
    ASSERT_GT(psd.size(), 32u);
    ASSERT_EQ(psd[0].size(), 13u);
    EXPECT_EQ(psd[0][7], "pe_xel_cumulative_rms_arcsec");
    EXPECT_EQ(psd[0][8], "pe_el_cumulative_rms_arcsec");
    const double peXel = *row.figure("pe_xel_dynamic"), peEl = *row.figure("pe_el_dynamic");
    ASSERT_GT(peXel, 0);
    ASSERT_GT(peEl, 0);
    EXPECT_NEAR(std::stod(psd.back()[7]), peXel, kCumulativeRmsVsDynamic * peXel);
    EXPECT_NEAR(std::stod(psd.back()[8]), peEl, kCumulativeRmsVsDynamic * peEl);

    // The contribution table: its modal run is the campaign's run of the case.
    const nlohmann::json j = nlohmann::json::parse(readText(rep / "tables" / "contributions.json"));
    EXPECT_EQ(j["case"], "step2000");
    EXPECT_NEAR(j["dynamic_arcsec"]["pe_xel"].get<double>(), peXel, kSameRunRel * peXel);
    EXPECT_NEAR(j["dynamic_arcsec"]["pe_el"].get<double>(), peEl, kSameRunRel * peEl);
    double jsonShare[2] = {0, 0};
    for (const auto& p : j["parts"]) {
        jsonShare[0] += p["share"]["pe_xel"].get<double>();
        jsonShare[1] += p["share"]["pe_el"].get<double>();
    }
    // Rows: part, f, damping, motion, share XEL, share EL, own XEL, own EL; the last row the sums.
    const auto t = csvRows(rep / "tables" / "contributions.csv");
    ASSERT_GE(t.size(), 4u);
    ASSERT_EQ(t[0].size(), 8u);
    EXPECT_EQ(t[0][4], "share XEL [%]");
    EXPECT_EQ(t.back()[0], "sum");
    double share[2] = {0, 0}, own[2] = {0, 0};
    int modes = 0;
    for (std::size_t i = 1; i + 1 < t.size(); ++i) {
        ASSERT_EQ(t[i].size(), 8u) << i;
        modes += t[i][0].rfind("mode ", 0) == 0;
        for (int c = 0; c < 2; ++c) {
            share[c] += std::stod(t[i][4 + c]);
            own[c] += std::stod(t[i][6 + c]);
        }
    }
    EXPECT_GE(modes, 1);
    for (int c = 0; c < 2; ++c) {
        EXPECT_NEAR(100 * jsonShare[c], 100, kSumOfSharesPercent) << c;
        EXPECT_NEAR(share[c], 100, kSumOfSharesPercent) << c;
        EXPECT_NEAR(std::stod(t.back()[4 + c]), 100, kSumOfSharesPercent) << c;
        // Sum of own shares: what the sum row says (1 - it = the cross terms).
        EXPECT_NEAR(std::stod(t.back()[6 + c]), own[c], kSumOfSharesPercent) << c;
        EXPECT_NEAR(std::stod(t.back()[6 + c]),
                    100 * j["sum_own_shares"][c == 0 ? "pe_xel" : "pe_el"].get<double>(), kSumOfSharesPercent)
            << c;
    }
}

TEST_F(ReportCase, CaseByIdAndUnknownCaseRefused) {
    std::string id;
    {
        Database db((campaign() / "campaign.sqlite").string(), true);
        for (const CaseRow& r : db.loadCases())
            if (r.name == "step1000") id = r.id;
    }
    ASSERT_FALSE(id.empty());
    CliResult r = runCli({"campaign", "report", campaign().string(), "--out", (dir_->path() / "by-id").string(),
                          "--no-margins", "--no-plots", "--case", id});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(readText(dir_->path() / "by-id" / "report.md").find("## Case step1000:"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir_->path() / "by-id" / "plots" / "case_psd.svg"));   // --no-plots: the data only
    EXPECT_TRUE(fs::exists(dir_->path() / "by-id" / "plots" / "case_psd.csv"));

    const fs::path bad = dir_->path() / "bad";
    r = runCli({"campaign", "report", campaign().string(), "--out", bad.string(), "--no-margins", "--case", "step3000"});
    EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("--case"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("step3000"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("step1000"), std::string::npos) << r.err;   // the cases it has
    EXPECT_FALSE(fs::exists(bad));   // refused before any output
}
