// Campaigns end to end through the CLI on the reference model (2-6 s cases):
// local worker processes and MPI ranks give the same database and tables,
// SIGKILL and resume completes every case once with the same results, shards
// merged equal the unsharded run, failures are recorded without stopping the
// others, and the report is built from partial campaigns.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "src/campaign/database.hpp"
#include "src/campaign/report.hpp"
#include "src/campaign/worker.hpp"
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

constexpr double kLinearityTolRel = 1e-3;  // PE of a linear structure scales with the torque
constexpr double kCsvTolRel = 1e-9;        // CSV and tables hold 10 significant digits

const std::string kModel = sourcePath("models/atlast50-lumped/atlast50-lumped.urdf");

/// Six short tracking cases: two elevations, three torque steps on the M2 unit.
std::string smallSweep(const std::string& name, double durationS) {
    std::ostringstream s;
    s << "campaign: " << name << "\n"
      << "base:\n"
      << "  model: " << kModel << "\n"
      << "  pose: {azimuth_deg: 0, elevation_deg: 45}\n"
      << "  duration_s: " << durationS << "\n"
      << "  settling_s: 0.5\n"
      << "  output: {frames_hz: 0}\n"
      // Half the sample period: the default (one step per sample) is 0.1 %
      // off for this M2 step, and its adaptive steps differ between the
      // torques, which would show as a 0.1 % non-linearity.
      << "  integrator: {max_step_s: 0.0025}\n"
      << "  excitation:\n"
      << "    - {type: torque_step, link: m2_unit, axis: [0, 0, 1], torque_nm: 2e5, time_s: 0.6}\n"
      << "axes:\n"
      << "  pose.elevation_deg: [20, 60]\n"
      << "  excitation.0.torque_nm: [1e5, 2e5, 3e5]\n";
    return s.str();
}

/// The result columns of a campaign database: id -> (name, status, run_status, figures).
using Results = std::map<std::string, std::tuple<std::string, std::string, std::string, std::vector<std::optional<double>>>>;

Results results(const fs::path& dir) {
    Database db((dir / "campaign.sqlite").string(), true);
    Results r;
    for (const CaseRow& row : db.loadCases()) r[row.id] = {row.name, caseStatusName(row.status), row.runStatus, row.figures};
    return r;
}

int countDone(const Results& r) {
    int n = 0;
    for (const auto& [id, v] : r) n += std::get<1>(v) == "done";
    return n;
}

/// Run any program (no shell), capturing output.
CliResult runProgram(const std::vector<std::string>& args) {
    TempDir io;
    const pid_t pid = ::fork();
    if (pid == 0) {
        if (!std::freopen((io / "out").c_str(), "w", stdout) || !std::freopen((io / "err").c_str(), "w", stderr))
            ::_exit(126);
        std::vector<char*> argv;
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        ::execvp(argv[0], argv.data());
        ::_exit(127);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    CliResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = boresight::testing::readText(io / "out");
    r.err = boresight::testing::readText(io / "err");
    return r;
}

bool haveMpirun() { return std::system("command -v mpirun >/dev/null 2>&1") == 0; }

std::vector<std::string> runDirs(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir / "runs")) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

/// The uninterrupted local run every other run is compared with.
class CampaignRun : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir();
        dir_->write("small.yaml", smallSweep("small", 2));
        const CliResult r = runCli({"campaign", (dir_->path() / "small.yaml").string(), "--out",
                                    (dir_->path() / "ref").string(), "--workers", "2"});
        ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
        ref_ = new Results(results(dir_->path() / "ref"));
    }
    static void TearDownTestSuite() {
        delete ref_;
        delete dir_;
    }
    static fs::path sweep() { return dir_->path() / "small.yaml"; }
    static TempDir* dir_;
    static Results* ref_;
};
TempDir* CampaignRun::dir_ = nullptr;
Results* CampaignRun::ref_ = nullptr;

}  // namespace

TEST_F(CampaignRun, LocalRunCompletesEveryCaseLikeBoresightRun) {
    ASSERT_EQ(ref_->size(), 6u);
    EXPECT_EQ(countDone(*ref_), 6);
    EXPECT_EQ(runDirs(dir_->path() / "ref").size(), 6u);
    // The torque step response is linear in the torque: PE doubles with the torque (same elevation).
    std::map<std::string, double> xel;
    for (const auto& [id, v] : *ref_) xel[std::get<0>(v)] = *std::get<3>(v)[1];  // pe_xel_dynamic
    EXPECT_NEAR(xel.at("small-el20-torque200000") / xel.at("small-el20-torque100000"), 2.0, kLinearityTolRel);
    EXPECT_NEAR(xel.at("small-el60-torque300000") / xel.at("small-el60-torque100000"), 3.0, kLinearityTolRel);

    // A case is run exactly like `boresight run`: its case text run on its own gives the same figures.
    Database db((dir_->path() / "ref" / "campaign.sqlite").string(), true);
    const CaseRow row = db.loadCases().front();
    const fs::path caseFile = dir_->write("single.yaml", row.caseYaml);
    const CliResult r = runCli({"run", caseFile.string(), "--out", (dir_->path() / "single").string(), "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json s = nlohmann::json::parse(boresight::testing::readText(dir_->path() / "single" / "summary.json"));
    EXPECT_EQ(s["pe_arcsec"]["xel"]["dynamic"].get<double>(), *row.figure("pe_xel_dynamic"));
    EXPECT_EQ(s["residual_arcsec"]["el"]["peak"].get<double>(), *row.figure("residual_el_peak"));
    EXPECT_EQ(s["control_arcsec"]["xel"]["static"].get<double>(), *row.figure("control_xel_static"));
    // The run directory in the campaign holds the same summary.
    const nlohmann::json inCampaign = nlohmann::json::parse(boresight::testing::readText(dir_->path() / "ref" / row.runDir / "summary.json"));
    EXPECT_EQ(inCampaign["pe_arcsec"], s["pe_arcsec"]);
    EXPECT_EQ(row.runDir, "runs/" + row.id + "-" + row.name);

    // Rerunning skips everything.
    const CliResult again = runCli({"campaign", sweep().string(), "--out", (dir_->path() / "ref").string()});
    EXPECT_EQ(again.exitCode, 0) << again.err;
    EXPECT_NE(again.out.find("6 done before, 0 to run"), std::string::npos) << again.out;
    EXPECT_EQ(results(dir_->path() / "ref"), *ref_);
}

TEST_F(CampaignRun, MpiRunGivesTheSameDatabaseAndTables) {
    if (!haveMpirun()) GTEST_SKIP() << "mpirun not found (openmpi-bin): MPI campaign not tested";
    std::vector<std::string> args = {"mpirun", "-n", "2", "--oversubscribe"};
    if (::geteuid() == 0) args.push_back("--allow-run-as-root");
    for (const std::string& a : {std::string(BORESIGHT_BINARY), std::string("campaign"), sweep().string(),
                                 std::string("--out"), (dir_->path() / "mpi").string()})
        args.push_back(a);
    const CliResult r = runProgram(args);
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("MPI: 2 ranks"), std::string::npos) << r.out;
    EXPECT_EQ(results(dir_->path() / "mpi"), *ref_);
    // Both ranks took cases.
    Database db((dir_->path() / "mpi" / "campaign.sqlite").string(), true);
    std::set<std::string> workers;
    for (const CaseRow& row : db.loadCases()) workers.insert(row.worker);
    EXPECT_EQ(workers, (std::set<std::string>{"rank-0", "rank-1"}));
    // Same tables.
    for (const char* d : {"ref", "mpi"}) {
        const CliResult rep = runCli({"campaign", "report", (dir_->path() / d).string(), "--out",
                                      (dir_->path() / (std::string(d) + "-report")).string(), "--no-plots"});
        ASSERT_EQ(rep.exitCode, 0) << rep.err;
    }
    for (const char* t : {"tables/tracking.csv", "tables/control.csv"})
        EXPECT_EQ(boresight::testing::readText(dir_->path() / "ref-report" / t), boresight::testing::readText(dir_->path() / "mpi-report" / t)) << t;
}

TEST_F(CampaignRun, ShardsMergedEqualTheUnshardedRun) {
    std::set<std::string> seen;
    std::vector<std::string> dirs;
    for (int i = 1; i <= 3; ++i) {
        const std::string out = (dir_->path() / ("shard" + std::to_string(i))).string();
        const CliResult r =
            runCli({"campaign", sweep().string(), "--out", out, "--shard", std::to_string(i) + "/3", "--workers", "1"});
        ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
        const Results part = results(out);
        EXPECT_EQ(part.size(), 2u);  // six equal cases over three shards
        for (const auto& [id, v] : part) EXPECT_TRUE(seen.insert(id).second) << id << " in two shards";
        dirs.push_back(out);
    }
    EXPECT_EQ(seen.size(), 6u);
    // A shard folder refuses another shard.
    const CliResult wrong = runCli({"campaign", sweep().string(), "--out", dirs[0], "--shard", "2/3"});
    EXPECT_EQ(wrong.exitCode, 2);
    EXPECT_NE(wrong.err.find("shard 1/3"), std::string::npos) << wrong.err;

    std::vector<std::string> args = {"campaign", "merge"};
    args.insert(args.end(), dirs.begin(), dirs.end());
    args.push_back("--out");
    args.push_back((dir_->path() / "merged").string());
    const CliResult m = runCli(args);
    ASSERT_EQ(m.exitCode, 0) << m.err;
    EXPECT_NE(m.out.find("6 cases added"), std::string::npos) << m.out;
    EXPECT_EQ(results(dir_->path() / "merged"), *ref_);
    EXPECT_EQ(runDirs(dir_->path() / "merged"), runDirs(dir_->path() / "ref"));
    // Merging again changes nothing; the merged folder resumes as the full campaign with nothing to do.
    const CliResult m2 = runCli(args);
    EXPECT_NE(m2.out.find("6 already there"), std::string::npos) << m2.out;
    const CliResult resume = runCli({"campaign", sweep().string(), "--out", (dir_->path() / "merged").string()});
    EXPECT_EQ(resume.exitCode, 0);
    EXPECT_NE(resume.out.find("6 done before, 0 to run"), std::string::npos) << resume.out;
}

TEST(CampaignResume, KilledMidRunAndRestartedCompletesEveryCaseOnce) {
    TempDir t;
    const fs::path sweep = t.write("long.yaml", smallSweep("long", 6));
    const fs::path dir = t / "killed";
    const pid_t pid = ::fork();
    if (pid == 0) {
        if (!std::freopen((t / "killed.out").c_str(), "w", stdout) || !std::freopen((t / "killed.err").c_str(), "w", stderr))
            ::_exit(126);
        ::execl(BORESIGHT_BINARY, BORESIGHT_BINARY, "campaign", sweep.c_str(), "--out", dir.c_str(), "--workers", "1",
                static_cast<char*>(nullptr));
        ::_exit(127);
    }
    // Kill the coordinator with SIGKILL once two cases are done.
    int done = 0;
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        try {
            if (!fs::exists(dir / "campaign.sqlite")) continue;
            done = countDone(results(dir));
        } catch (const std::exception&) {
            continue;  // created but the schema not yet written
        }
        if (done >= 2) break;
    }
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the campaign ended before it was killed: " << boresight::testing::readText(t / "killed.out");

    // The database is intact and keeps what was done.
    std::map<std::string, std::string> finishedBefore;
    {
        Database db((dir / "campaign.sqlite").string(), true);
        EXPECT_EQ(db.integrityCheck(), "ok");
        for (const CaseRow& r : db.loadCases())
            if (r.status == CaseStatus::Done) finishedBefore[r.id] = r.finishedUtc;
    }
    const int doneBefore = static_cast<int>(finishedBefore.size());
    ASSERT_GE(doneBefore, 2);
    ASSERT_LT(doneBefore, 6) << "all cases finished before the kill: the test did not interrupt anything";

    // Restart: the same command completes the campaign, running only what was not done.
    const CliResult r = runCli({"campaign", sweep.string(), "--out", dir.string(), "--workers", "2"});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find(std::to_string(doneBefore) + " done before, " + std::to_string(6 - doneBefore) + " to run"),
              std::string::npos)
        << r.out;
    Database db((dir / "campaign.sqlite").string(), true);
    const std::vector<CaseRow> rows = db.loadCases();
    ASSERT_EQ(rows.size(), 6u);
    for (const CaseRow& row : rows) {
        EXPECT_EQ(row.status, CaseStatus::Done) << row.name;
        auto it = finishedBefore.find(row.id);
        if (it != finishedBefore.end()) {
            EXPECT_EQ(row.finishedUtc, it->second) << row.name << " was run again";
            EXPECT_EQ(row.attempts, 1) << row.name;
        }
    }
    EXPECT_EQ(runDirs(dir).size(), 6u);  // one run directory per case, no half-written leftovers

    // Identical to an uninterrupted run.
    const CliResult ref = runCli({"campaign", sweep.string(), "--out", (t / "uninterrupted").string(), "--workers", "2"});
    ASSERT_EQ(ref.exitCode, 0) << ref.err;
    EXPECT_EQ(results(dir), results(t / "uninterrupted"));
}

TEST(CampaignFailures, RecordedWithTheirErrorsWithoutStoppingTheOthers) {
    TempDir t;
    const fs::path sweep = t.write("fail.yaml", "campaign: fail\n"
                                                "base:\n"
                                                "  model: " + kModel + "\n"
                                                "  pose: {azimuth_deg: 0, elevation_deg: 45}\n"
                                                "  duration_s: 2\n"
                                                "  output: {frames_hz: 0}\n"
                                                "  excitation:\n"
                                                "    - {type: torque_step, link: m2_unit, axis: [0, 0, 1], torque_nm: 2e5, time_s: 0.6}\n"
                                                "cases:\n"
                                                "  - {label: good}\n"
                                                "  - {excitation.0.torque_nm: 1e12, label: diverges}\n"
                                                "  - {overrides: \"bs:beam[nosuchbeam]/section@iz=5e-4\", label: badoverride}\n"
                                                "  - {pose.elevation_deg: 95, label: badpose}\n");
    const std::string dir = (t / "c").string();
    const CliResult r = runCli({"campaign", sweep.string(), "--out", dir, "--workers", "2"});
    EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("fail-badpose"), std::string::npos) << r.err;
    std::map<std::string, CaseRow> byName;
    {
        Database db(dir + "/campaign.sqlite", true);
        for (const CaseRow& row : db.loadCases()) byName[row.name] = row;
    }
    ASSERT_EQ(byName.size(), 4u);
    EXPECT_EQ(byName["fail-good"].status, CaseStatus::Done);
    EXPECT_EQ(byName["fail-diverges"].status, CaseStatus::Failed);
    EXPECT_EQ(byName["fail-diverges"].runStatus, "diverged");
    EXPECT_NE(byName["fail-diverges"].error.find("diverged"), std::string::npos) << byName["fail-diverges"].error;
    EXPECT_TRUE(fs::exists(fs::path(dir) / byName["fail-diverges"].runDir / "summary.json"));  // partial run kept
    EXPECT_EQ(byName["fail-badoverride"].runStatus, "invalid");  // the model is loaded when the case is checked
    EXPECT_NE(byName["fail-badoverride"].error.find("nosuchbeam"), std::string::npos) << byName["fail-badoverride"].error;
    EXPECT_EQ(byName["fail-badpose"].runStatus, "invalid");
    EXPECT_NE(byName["fail-badpose"].error.find("pose.elevation_deg"), std::string::npos);
    for (const auto& [name, row] : byName) EXPECT_EQ(row.attempts, 1) << name;

    // Rerun: failed cases are retried, the done one is not.
    const CliResult again = runCli({"campaign", sweep.string(), "--out", dir, "--max-attempts", "2"});
    EXPECT_EQ(again.exitCode, 1);
    EXPECT_NE(again.out.find("1 done before, 1 to run, 2 invalid"), std::string::npos) << again.out;
    {
        Database db(dir + "/campaign.sqlite", true);
        for (const CaseRow& row : db.loadCases()) EXPECT_EQ(row.attempts, row.name == "fail-good" ? 1 : 2) << row.name;
    }
    const CliResult third = runCli({"campaign", sweep.string(), "--out", dir, "--max-attempts", "2"});
    EXPECT_NE(third.out.find("3 failed and not retried"), std::string::npos) << third.out;

    const CliResult st = runCli({"campaign", "status", dir, "--failed"});
    EXPECT_EQ(st.exitCode, 0);
    EXPECT_NE(st.out.find("1 done, 3 failed"), std::string::npos) << st.out;
    EXPECT_NE(st.out.find("nosuchbeam"), std::string::npos) << st.out;

    // The report copes with a campaign of tracking cases and failures only.
    const CliResult rep = runCli({"campaign", "report", dir, "--out", (t / "rep").string(), "--no-plots"});
    ASSERT_EQ(rep.exitCode, 0) << rep.err;
    const std::string md = boresight::testing::readText(t / "rep" / "report.md");
    EXPECT_NE(md.find("## Failed cases"), std::string::npos);
    EXPECT_NE(md.find("fail-good"), std::string::npos);
    EXPECT_NE(md.find("no completed tracking case with wind"), std::string::npos);
    EXPECT_NE(md.find("no completed scan case"), std::string::npos);
    EXPECT_TRUE(fs::exists(t / "rep" / "tables" / "control.tex"));
}

TEST(CampaignCli, BadInputsAreRefusedWithExitCode2) {
    TempDir t;
    const fs::path bad = t.write("bad.yaml", "base: {model: " + kModel + "}\naxes:\n  pose.elevation: [20]\n");
    CliResult r = runCli({"campaign", bad.string(), "--out", (t / "x").string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("bad.yaml: key 'axes.pose.elevation' (line 3): unknown key 'elevation'"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(t / "x"));

    r = runCli({"campaign", "report", (t / "nothing").string(), "--out", (t / "rep").string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("not a campaign folder"), std::string::npos) << r.err;

    // A folder in use by another process is refused.
    const fs::path good = t.write("good.yaml", smallSweep("good", 2));
    fs::create_directories(t / "busy");
    {
        const int fd = ::open((t / "busy" / "campaign.lock").c_str(), O_RDWR | O_CREAT, 0644);
        ASSERT_GE(fd, 0);
        ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
        r = runCli({"campaign", good.string(), "--out", (t / "busy").string()});
        ::close(fd);
    }
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("in use by another boresight process"), std::string::npos) << r.err;

    // Dry run: every case listed with its id, the estimate says where its real-time factor comes from.
    r = runCli({"campaign", good.string(), "--dry-run", "--rtf", "20", "--workers", "2", "--json",
                (t / "dry.json").string()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("6 cases"), std::string::npos);
    EXPECT_NE(r.out.find("real-time factor 20 (stated with --rtf)"), std::string::npos) << r.out;
    const nlohmann::json j = nlohmann::json::parse(boresight::testing::readText(t / "dry.json"));
    EXPECT_EQ(j["cases"].size(), 6u);
    // 6 cases x 2 s at RTF 20 = 0.6 s of worker time, 0.3 s on two workers (no overhead known).
    EXPECT_DOUBLE_EQ(j["estimate"]["cpu_s"].get<double>(), 0.6);
    EXPECT_DOUBLE_EQ(j["estimate"]["wall_s"].get<double>(), 0.3);

    // Another campaign in the same folder is refused.
    fs::create_directories(t / "one");
    ASSERT_EQ(runCli({"campaign", good.string(), "--out", (t / "one").string(), "--workers", "2", "--quiet"}).exitCode, 0);
    const fs::path other = t.write("other.yaml", smallSweep("other", 2));
    r = runCli({"campaign", other.string(), "--out", (t / "one").string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("holds campaign 'good'"), std::string::npos) << r.err;
}

TEST(CampaignWorkers, ExecuteCaseReportsErrorsAsResults) {
    TempDir t;
    CaseTask task;
    task.id = "0123456789ab";
    task.name = "direct";
    task.label = (t / "sweep.yaml#0123456789ab").string();
    task.baseDir = t.path().string();
    task.runDir = (t / "runs" / "direct").string();
    task.runDirRelative = "runs/direct";
    task.caseYaml = "name: direct\nmodel: " + kModel + "\npose: {elevation_deg: 45}\nduration_s: 1\noutput: {frames_hz: 0}\n";
    const CaseResult ok = executeCase(task, "test");
    EXPECT_EQ(ok.runStatus, "ok") << ok.error;
    EXPECT_EQ(ok.runDir, "runs/direct");
    EXPECT_TRUE(fs::exists(t / "runs" / "direct" / "summary.json"));
    EXPECT_EQ(ok.summary["status"], "ok");
    EXPECT_GT(ok.elapsedS, 0);

    task.caseYaml += "overrides: [\"bs:beam[nosuchbeam]/section@iz=1\"]\n";
    const CaseResult bad = executeCase(task, "test");
    EXPECT_EQ(bad.runStatus, "input-error");
    EXPECT_NE(bad.error.find("nosuchbeam"), std::string::npos) << bad.error;
    EXPECT_TRUE(bad.summary.is_null());

    task.caseYaml = "name: [\n";
    const CaseResult syntax = executeCase(task, "test");
    EXPECT_EQ(syntax.runStatus, "input-error");
    EXPECT_NE(syntax.error.find("sweep.yaml#0123456789ab"), std::string::npos) << syntax.error;
}

TEST(CampaignWorkers, CrashAndTimeoutOfAWorkerProcessAreCaseFailures) {
    TempDir t;
    // The scripts read the task first, as a worker would, then crash or hang.
    const fs::path crash = t.write("crash.sh", "#!/bin/sh\nread line <&3\nkill -SEGV $$\n");
    const fs::path hang = t.write("hang.sh", "#!/bin/sh\nexec sleep 30\n");
    fs::permissions(crash, fs::perms::owner_all);
    fs::permissions(hang, fs::perms::owner_all);
    CaseTask task;
    task.id = "abc";
    task.name = "x";
    auto wait = [](WorkerProcess& w) {
        for (int i = 0; i < 1000; ++i) {
            if (auto r = w.poll()) return *r;
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        return CaseResult{};
    };
    WorkerProcess a(crash.string(), (t / "crash.log").string(), "local-1");
    a.start(task);
    const CaseResult ra = wait(a);
    EXPECT_EQ(ra.runStatus, "crashed");
    EXPECT_NE(ra.error.find("signal 11"), std::string::npos) << ra.error;
    EXPECT_FALSE(a.busy());

    task.timeoutS = 0.3;
    WorkerProcess b(hang.string(), (t / "hang.log").string(), "local-2");
    const auto t0 = std::chrono::steady_clock::now();
    b.start(task);
    const CaseResult rb = wait(b);
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(rb.runStatus, "timeout");
    EXPECT_GE(took, 0.3);
    EXPECT_LT(took, 5.0);
}

TEST(CampaignReport, WindBudgetAndScanTablesFromTheDatabase) {
    // A database with known figures: dynamic PE XEL = a V^2 (a = 0.01 at AoA 0, 0.02 at AoA 90), EL 0,
    // so XEL+EL = XEL and the mean over the two angles is 0.015 V^2.
    TempDir t;
    fs::create_directories(t / "c");
    {
        Database db((t / "c" / "campaign.sqlite").string());
        db.setMeta("campaign", "synthetic");
        long long seq = 0;
        auto add = [&](const nlohmann::json& caseJson, const nlohmann::json& params, double peXel, double peEl,
                       double ctrlXel, double residXel) {
            CaseRow r;
            r.id = "id" + std::to_string(seq);
            r.name = "case" + std::to_string(seq);
            r.group = "synthetic";
            r.seq = seq++;
            r.caseJson = caseJson.dump();
            r.parameters = params.dump();
            r.caseYaml = "{}";
            extractCaseKeys(r);
            r.status = CaseStatus::Done;
            r.runStatus = "ok";
            r.figures.assign(figureColumns().size(), 0.0);
            const auto& cols = figureColumns();
            auto set = [&](const std::string& c, double v) {
                r.figures[std::find(cols.begin(), cols.end(), c) - cols.begin()] = v;
            };
            set("pe_xel_dynamic", peXel);
            set("pe_el_dynamic", peEl);
            set("control_xel_dynamic", ctrlXel);
            set("residual_xel_dynamic", residXel);
            set("pe_corrected_xel_dynamic", 0.75 * peXel);   // what a scan's pointing model leaves (made up)
            db.putCase(r);
        };
        for (double el : {20.0, 60.0})
            for (double v : {3.5, 8.0, 10.0, 15.0})
                for (double aoa : {0.0, 90.0}) {
                    const double a = aoa == 0 ? 0.01 : 0.02;
                    add({{"type", "tracking"}, {"pose", {{"elevation_deg", el}}}, {"wind", {{"speed_ms", v}, {"angle_of_attack_deg", aoa}}}},
                        {{"pose.elevation_deg", el}, {"wind.speed_ms", v}, {"wind.angle_of_attack_deg", aoa}},
                        a * v * v, 0.0, 0.1 * a * v * v, 0.9 * a * v * v);
                }
        for (double el : {20.0, 30.0})
            for (bool ff : {false, true})
                add({{"type", "scan"}, {"pose", {{"elevation_deg", el}}}, {"scan", {{"pattern", "lissajous_daisy"}, {"feedforward", ff}}}},
                    {{"pose.elevation_deg", el}, {"scan.feedforward", ff}}, ff ? 1.0 : 2.0, 0.5, ff ? 0.2 : 1.5, 1.1);
    }
    ReportOptions o;
    o.campaignDir = (t / "c").string();
    o.outDir = (t / "rep").string();
    o.margins = false;
    o.speedMs = 10;
    const ReportResult res = writeReport(o);
    EXPECT_EQ(res.done, 20);

    auto csvRows = [&](const std::string& name) {
        std::vector<std::vector<std::string>> rows;
        std::istringstream in(boresight::testing::readText(t / "rep" / "tables" / name));
        for (std::string line; std::getline(in, line);) {
            std::vector<std::string> f;
            std::stringstream ls(line);
            for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
            rows.push_back(f);
        }
        return rows;
    };
    constexpr double kTol = 1e-9;  // CSV holds 10 significant digits
    // Budget at EL 20: mean 0.015 V^2, worst 0.02 V^2; 9 m/s was not simulated and is interpolated
    // in log-log between 8 and 10 m/s, exact for a power law.
    const auto b = csvRows("budget.csv");
    ASSERT_EQ(b.size(), 4u);
    const double speeds[] = {3.5, 9.0, 15.0}, alloc[] = {0.30, 2.0, 5.5};
    for (int i = 0; i < 3; ++i) {
        const auto& row = b[static_cast<std::size_t>(i) + 1];
        const double mean = 0.015 * speeds[i] * speeds[i], worst = 0.02 * speeds[i] * speeds[i];
        EXPECT_DOUBLE_EQ(std::stod(row[0]), speeds[i]);
        EXPECT_NEAR(std::stod(row[2]), mean, kTol * mean);
        EXPECT_NEAR(std::stod(row[3]), worst, kTol * worst);
        EXPECT_NEAR(std::stod(row[4]), alloc[i] / mean, kTol * alloc[i] / mean);
        EXPECT_NEAR(std::stod(row[5]), alloc[i] / worst, kTol * alloc[i] / worst);
        EXPECT_EQ(row[7], i == 1 ? "interpolated 8-10 m/s" : "simulated");
    }
    EXPECT_EQ(b[1][6], "meets");  // 0.30 / 0.245 = 1.22
    // Per elevation at 10 m/s: mean over the angles 1.5 arcsec, worst 2.0, control 10 %, residual 90 %.
    const auto w = csvRows("wind_pe.csv");
    ASSERT_EQ(w.size(), 3u);
    EXPECT_EQ(w[1][0], "20");
    EXPECT_EQ(w[1][1], "2");
    EXPECT_NEAR(std::stod(w[1][2]), 1.5, kTol);
    EXPECT_NEAR(std::stod(w[1][4]), 1.5, kTol);
    EXPECT_NEAR(std::stod(w[1][5]), 2.0, kTol);
    EXPECT_NEAR(std::stod(w[1][6]), 0.15, kTol);
    EXPECT_NEAR(std::stod(w[1][8]), 1.35, kTol);
    EXPECT_EQ(csvRows("wind_pe_all.csv").size(), 9u);  // 2 elevations x 4 speeds + header
    // Scan decomposition: one row per elevation and feedforward setting.
    const auto s = csvRows("scan.csv");
    ASSERT_EQ(s.size(), 5u);
    EXPECT_EQ(s[1][0], "lissajous_daisy");
    EXPECT_EQ(s[1][1], "off");
    EXPECT_NEAR(std::stod(s[1][3]), 2.0, kTol);
    EXPECT_NEAR(std::stod(s[1][5]), 1.5, kTol);   // after the pointing model
    EXPECT_NEAR(std::stod(s[1][7]), 1.5, kTol);   // control
    EXPECT_EQ(s[2][1], "on");
    EXPECT_NEAR(std::stod(s[2][5]), 0.75, kTol);
    EXPECT_NEAR(std::stod(s[2][7]), 0.2, kTol);
    EXPECT_FALSE(fs::exists(t / "rep" / "tables" / "tracking.csv"));  // no tracking case without wind
    const std::string tex = boresight::testing::readText(t / "rep" / "tables" / "budget.tex");
    EXPECT_NE(tex.find("\\toprule"), std::string::npos);
    if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
        EXPECT_TRUE(fs::exists(t / "rep" / "plots" / "wind_pe_vs_speed.svg"));
    }
}

TEST(CampaignReport, WindCampaignBudgetFromTheRunsThemselves) {
    // A small wind campaign on the reference model; the report's budget rows are checked against
    // the figures in the database, computed here independently.
    TempDir t;
    const fs::path sweep = t.write("wind.yaml", "campaign: windsmall\n"
                                                "base:\n"
                                                "  model: " + kModel + "\n"
                                                "  type: tracking\n"
                                                "  pose: {azimuth_deg: 0, elevation_deg: 20}\n"
                                                "  duration_s: 4\n"
                                                "  settling_s: 1\n"
                                                "  output: {frames_hz: 0}\n"
                                                "  wind: {source: synthetic, speed_ms: 9, spectrum: kaimal, angle_of_attack_deg: 0}\n"
                                                "axes:\n"
                                                "  wind.speed_ms: [3.5, 9]\n"
                                                "  wind.angle_of_attack_deg: [0, 90]\n");
    const CliResult r = runCli({"campaign", sweep.string(), "--out", (t / "c").string(), "--workers", "2", "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    std::map<double, std::vector<double>> combined;  // speed -> sqrt(XEL^2 + EL^2) per angle
    {
        Database db((t / "c" / "campaign.sqlite").string(), true);
        for (const CaseRow& row : db.loadCases()) {
            ASSERT_EQ(row.status, CaseStatus::Done) << row.error;
            ASSERT_TRUE(row.windSpeedMs && row.windAoaDeg);
            combined[*row.windSpeedMs].push_back(std::hypot(*row.figure("pe_xel_dynamic"), *row.figure("pe_el_dynamic")));
        }
    }
    ASSERT_EQ(combined.size(), 2u);
    for (const auto& [v, c] : combined) {
        ASSERT_EQ(c.size(), 2u);
        EXPECT_GT(c[0], 0) << "wind at " << v << " m/s gives no pointing error";
    }
    EXPECT_GT(combined[9.0][0], combined[3.5][0]);  // more wind, more error

    const CliResult rep = runCli({"campaign", "report", (t / "c").string(), "--out", (t / "rep").string(), "--no-plots"});
    ASSERT_EQ(rep.exitCode, 0) << rep.err;
    std::istringstream in(boresight::testing::readText(t / "rep" / "tables" / "budget.csv"));
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> f;
        std::stringstream ls(line);
        for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
        rows.push_back(f);
    }
    ASSERT_EQ(rows.size(), 4u);
    const double alloc[] = {0.30, 2.0};
    const double speed[] = {3.5, 9.0};
    for (int i = 0; i < 2; ++i) {
        const auto& c = combined[speed[i]];
        const double mean = 0.5 * (c[0] + c[1]), worst = std::max(c[0], c[1]);
        const auto& row = rows[static_cast<std::size_t>(i) + 1];
        EXPECT_NEAR(std::stod(row[2]), mean, kCsvTolRel * mean);
        EXPECT_NEAR(std::stod(row[3]), worst, kCsvTolRel * worst);
        EXPECT_NEAR(std::stod(row[4]), alloc[i] / mean, kCsvTolRel * alloc[i] / mean);
        EXPECT_EQ(row[7], "simulated");
    }
    EXPECT_EQ(rows[3][2], "n/a");  // 15 m/s: beyond the simulated speeds
    EXPECT_EQ(rows[3][7], "outside the simulated speeds");
}
