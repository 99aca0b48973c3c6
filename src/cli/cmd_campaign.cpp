// boresight campaign: sweeps of run cases (local worker processes or MPI),
// resumable through a SQLite results database, and the report tables.
// Formats and behaviour: docs/campaigns.md.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include "src/campaign/database.hpp"
#include "src/campaign/executor.hpp"
#include "src/campaign/folder.hpp"
#include "src/campaign/merge.hpp"
#include "src/campaign/mpi_link.hpp"
#include "src/campaign/report.hpp"
#include "src/campaign/sweep.hpp"
#include "src/campaign/worker.hpp"
#include "src/cli/common_options.hpp"
#include "src/cli/registry.hpp"
#include "src/cli/output_checks.hpp"
#include "src/common/error.hpp"

namespace fs = std::filesystem;

namespace boresight::cli {
namespace {

using namespace boresight::campaign;

struct CampaignArgs {
    std::string sweep, out, shard, json, solver;
    int workers = 0, maxAttempts = 3;
    double rtf = 0, calibrateS = 0, caseTimeoutS = 0;
    bool dryRun = false, prune = false, quiet = false, noMpi = false;
};

std::string paramsText(const nlohmann::json& p) {
    std::string s;
    for (auto it = p.begin(); it != p.end(); ++it)
        s += (s.empty() ? "" : " ") + it.key() + "=" + (it.value().is_string() ? it.value().get<std::string>() : it.value().dump());
    return s.empty() ? "-" : s;
}

void dryRun(const Sweep& sw, const CampaignArgs& a, const Shard& shard) {
    const std::vector<std::size_t> sel = shardCases(sw.cases, shard);
    std::map<std::string, CaseRow> rows;
    std::unique_ptr<Database> db;
    if (!a.out.empty() && fs::exists(databasePath(a.out))) {
        db = std::make_unique<Database>(databasePath(a.out).string(), true);
        for (auto& r : db->loadCases()) rows.emplace(r.id, std::move(r));
    }
    std::printf("campaign %s (%s): %zu cases%s\n", sw.name.c_str(), sw.file.c_str(), sel.size(),
                shard.active() ? (" in shard " + shard.text() + " of " + std::to_string(sw.cases.size())).c_str() : "");
    if (!sw.description.empty()) std::printf("%s\n", sw.description.c_str());
    std::size_t nameWidth = 4;
    for (std::size_t i : sel) nameWidth = std::max(nameWidth, sw.cases[i].name.size());
    std::printf("%-12s  %-8s  %-*s  %10s  %s\n", "id", "status", static_cast<int>(nameWidth), "name", "duration",
                "parameters");
    nlohmann::json list = nlohmann::json::array();
    std::vector<double> todo;
    std::vector<std::pair<std::string, std::string>> invalid;
    CaseChecker checker;
    for (std::size_t i : sel) {
        const SweepCase& c = sw.cases[i];
        const std::string err = checker.check(sw, c);
        std::string status = "new";
        if (auto it = rows.find(c.id); it != rows.end()) status = caseStatusName(it->second.status);
        if (!err.empty() && status != "done") {
            status = "INVALID";
            invalid.emplace_back(c.name, err);
        }
        if (status != "done" && status != "INVALID" &&
            !(status == "failed" && rows.at(c.id).attempts >= a.maxAttempts))
            todo.push_back(c.durationS);
        char dur[32];
        std::snprintf(dur, sizeof dur, "%.6g s", c.durationS);
        std::printf("%-12s  %-8s  %-*s  %10s  %s\n", c.id.c_str(), status.c_str(), static_cast<int>(nameWidth),
                    c.name.c_str(), dur, paramsText(c.parameters).c_str());
        list.push_back({{"id", c.id}, {"name", c.name}, {"sweep", c.group}, {"status", status},
                        {"duration_s", c.durationS}, {"parameters", c.parameters},
                        {"error", err.empty() ? nlohmann::json() : nlohmann::json(err)}});
    }
    for (const auto& [name, err] : invalid) std::printf("INVALID %s: %s\n", name.c_str(), err.c_str());

    // Real-time factor: stated on the command line, measured now, measured by the folder, or stated in the sweep.
    std::optional<double> rtf;
    double overhead = 0;
    std::string source;
    if (a.rtf > 0) {
        rtf = a.rtf;
        source = "stated with --rtf";
    } else if (a.calibrateS > 0) {
        const SweepCase* first = nullptr;
        for (std::size_t i : sel)
            if (checker.check(sw, sw.cases[i]).empty()) {
                first = &sw.cases[i];
                break;
            }
        if (!first) throw InputError(sw.file, "", "--calibrate: no valid case to run");
        const Calibration cal = calibrate(sw, *first, a.calibrateS);
        rtf = cal.realTimeFactor;
        overhead = cal.overheadS;
        char b[256];
        std::snprintf(b, sizeof b, "measured now by --calibrate: case %s run for %.3g s simulated in this process",
                      first->name.c_str(), cal.simulatedS);
        source = b;
    } else if (db) {
        if (auto m = measuredRealTimeFactor(*db)) {
            rtf = m->first;
            overhead = m->second;
            source = "measured by the done cases in " + a.out + " (sum sim_s / sum wall_s)";
        }
    }
    if (!rtf && sw.statedRealTimeFactor) {
        rtf = sw.statedRealTimeFactor;
        source = "stated in the sweep file (estimate.real_time_factor)";
    }
    const int workers = a.workers > 0 ? a.workers : defaultWorkerCount();
    const CostEstimate e = estimateCost(todo, workers, rtf, overhead, source);
    double simAll = 0;
    for (std::size_t i : sel) simAll += sw.cases[i].durationS;
    std::printf("\ncost: %.6g s simulated in %zu cases; to run: %zu cases, %.6g s simulated\n", simAll, sel.size(),
                e.cases, e.simulatedS);
    if (e.realTimeFactor) {
        std::printf("estimate: real-time factor %.3g (%s), overhead %.3g s per case: %s of worker time, about %s wall on "
                    "%d worker%s (longest cases first). Wind and scan cases may run slower than a tracking calibration.\n",
                    *e.realTimeFactor, e.source.c_str(), e.overheadS, formatDuration(e.cpuS).c_str(),
                    formatDuration(e.wallS).c_str(), e.workers, e.workers == 1 ? "" : "s");
    } else {
        std::printf("estimate: no real-time factor known; give --rtf X, or --calibrate SECONDS to measure one on the "
                    "first case, or estimate.real_time_factor in the sweep file\n");
    }
    if (!a.json.empty()) {
        nlohmann::json j = {{"campaign", sw.name},
                            {"sweep_file", sw.file},
                            {"cases", list},
                            {"estimate",
                             {{"simulated_s", e.simulatedS},
                              {"cases_to_run", e.cases},
                              {"real_time_factor", e.realTimeFactor ? nlohmann::json(*e.realTimeFactor) : nlohmann::json()},
                              {"source", e.source},
                              {"overhead_s", e.overheadS},
                              {"workers", e.workers},
                              {"cpu_s", e.cpuS},
                              {"wall_s", e.wallS}}}};
        writeOutput(a.json, j.dump(2) + "\n");
    }
    if (!invalid.empty()) exitCode() = kExitBadInput;
}

void runCommand(const CampaignArgs& a) {
    std::unique_ptr<mpi::Session> session;
    if (!a.noMpi && mpi::launchedUnderMpi()) {
        if (!mpi::available())
            throw InputError("mpirun", "", "this boresight was built without MPI; run without mpirun (or use --shard)");
        session = std::make_unique<mpi::Session>();
        if (session->size() == 1) session.reset();  // a single rank: plain local run
    }
    RunOptions o;
    o.outDir = a.out;
    o.workers = a.workers;
    o.maxAttempts = a.maxAttempts;
    o.caseTimeoutS = a.caseTimeoutS;
    o.prune = a.prune;
    o.quiet = a.quiet;
    o.mpi = session.get();
    if (session && session->rank() > 0) {
        exitCode() = a.dryRun ? kExitOk : runRelay(o, session->rank());
        return;
    }
    bool stopped = false;
    try {
        if (a.sweep.empty()) throw InputError("campaign", "", "give a sweep file (or a subcommand: report, merge, status)");
        if (!a.shard.empty()) o.shard = parseShard(a.shard);
        Sweep sw = loadSweep(a.sweep);
        if (!a.solver.empty()) setCaseSolver(sw, a.solver);
        resolveScanDurations(sw);  // scan cases without duration_s: the scan's duration, for estimates and shards
        if (a.dryRun) {
            if (session) {
                stopRelays(*session);
                stopped = true;
            }
            dryRun(sw, a, o.shard);
            return;
        }
        if (a.out.empty()) throw InputError("", "--out", "a campaign run needs an output folder (--out DIR)");
        checkOutputLocation(a.out, "--out", OutputKind::Folder);  // before any case runs
        stopped = true;  // from here on runCampaign owns the relays
        exitCode() = runCampaign(sw, o);
    } catch (...) {
        if (session && !stopped) stopRelays(*session);
        throw;
    }
}

// --- status ------------------------------------------------------------------------

void statusCommand(const std::string& dir, bool failedOnly) {
    Database db(databasePath(dir).string(), true);
    const auto rows = db.loadCases();
    std::map<std::string, int> byStatus, byRun;
    for (const auto& r : rows) {
        ++byStatus[caseStatusName(r.status)];
        if (!r.runStatus.empty()) ++byRun[r.runStatus];
    }
    std::printf("campaign %s in %s: %zu cases", db.getMeta("campaign").value_or("?").c_str(), dir.c_str(), rows.size());
    for (const char* s : {"done", "failed", "running", "pending"})
        if (byStatus[s]) std::printf(", %d %s", byStatus[s], s);
    std::printf("\n");
    if (!byRun.empty()) {
        std::printf("run status:");
        for (const auto& [k, n] : byRun) std::printf(" %s %d", k.c_str(), n);
        std::printf("\n");
    }
    if (auto m = measuredRealTimeFactor(db))
        std::printf("measured real-time factor %.3g (sum sim_s / sum wall_s over done cases), overhead %.3g s per case\n",
                    m->first, m->second);
    if (auto sh = db.getMeta("shard"); sh && !sh->empty()) std::printf("shard %s\n", sh->c_str());
    if (byStatus["running"])
        std::printf("'running' cases are in flight, or were when a campaign was killed; the next run of the campaign "
                    "starts them again\n");
    for (const auto& r : rows) {
        if (!failedOnly || r.status != CaseStatus::Failed) continue;
        std::printf("%s  %s  %s (%lld attempt%s): %s\n", r.id.c_str(), r.name.c_str(), r.runStatus.c_str(), r.attempts,
                    r.attempts == 1 ? "" : "s", r.error.c_str());
    }
}

struct ReportArgs {
    std::string dir, out, budget, caseName;
    double minSharePercent = 0.5;
    double speed = 0, budgetElevation = 20;
    bool noMargins = false, noPlots = false;
};

struct WorkerArgs {
    int inFd = 3, outFd = 4;
    std::string label = "worker";
};

CommandRegistrar reg(60, [](CLI::App& app) {
    auto a = std::make_shared<CampaignArgs>();
    CLI::App* cmd = app.add_subcommand(
        "campaign",
        "Run a sweep of cases (docs/campaigns.md): the cartesian product (or zip groups, or an explicit list) of case "
        "keys and model overrides around a base case, each case run exactly like `boresight run` in worker processes "
        "(or MPI ranks under mpirun), results in DIR/campaign.sqlite. Rerunning the same command resumes: done cases "
        "are skipped, failed ones retried. Subcommands: report (tables and plots), merge (join shard folders), status.");
    cmd->add_option("SWEEP", a->sweep, "Sweep file (YAML): base case and axes, see docs/campaigns.md");
    cmd->add_option("--out", a->out, "Campaign folder: campaign.sqlite, runs/<id>-<name>/, logs/ (required to run)");
    cmd->add_option("--workers", a->workers,
                    "Local worker processes (default: the CPUs this process may use). Under mpirun each rank runs one "
                    "worker and this is ignored")
        ->check(CLI::Range(1, 4096));
    cmd->add_flag("--dry-run", a->dryRun,
                  "List the cases (id, status, name, duration, parameters), check each like `boresight run` would, and "
                  "estimate the cost; runs nothing (exit 2 if a case is invalid)");
    cmd->add_option("--rtf", a->rtf,
                    "Real-time factor for the --dry-run estimate (simulated s per wall s of one worker); default: "
                    "measured by done cases in --out, else estimate.real_time_factor of the sweep")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--calibrate", a->calibrateS,
                    "With --dry-run: measure the real-time factor by running the first case for this many simulated "
                    "seconds in this process")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--shard", a->shard,
                    "Run only part I of N (1 <= I <= N; cost-balanced, each case in exactly one part), for job arrays; "
                    "give each part its own --out and join them with `campaign merge`");
    cmd->add_option("--max-attempts", a->maxAttempts,
                    "Retry failed cases until they have this many attempts (default 3)")
        ->check(CLI::Range(1, 1000));
    cmd->add_option("--case-timeout", a->caseTimeoutS,
                    "Wall-clock limit per case in seconds; a case over it is killed and recorded as failed (timeout). "
                    "Default: none")
        ->check(CLI::PositiveNumber);
    cmd->add_flag("--prune", a->prune,
                  "Delete database rows and run directories of cases that are no longer in the sweep");
    cmd->add_flag("--quiet", a->quiet, "No line per finished case; only the first and last lines");
    cmd->add_flag("--no-mpi", a->noMpi, "Do not use MPI even if started by mpirun");
    cmd->add_option("--solver", a->solver,
                    "Set every case's solver: nonlinear or modal (docs/modal.md; the modal solver refuses scan "
                    "cases, which then fail their check)");
    cmd->add_option("--json", a->json, "With --dry-run: also write the case list and estimate as JSON ('-' = stdout)");
    cmd->require_subcommand(0, 1);
    cmd->callback([a, cmd]() {
        if (!cmd->get_subcommands().empty()) return;
        runCommand(*a);
    });

    auto r = std::make_shared<ReportArgs>();
    CLI::App* rep = cmd->add_subcommand(
        "report",
        "Tables and plots from a campaign folder's database (markdown, CSV, LaTeX booktabs; SVG/PNG plots): control "
        "characteristics (PM, GM, bandwidth per axis and elevation), wind-induced dynamic PE per elevation at one "
        "speed (mean over angles of attack), the EL 20 budget comparison, the scan decomposition, tracking cases. "
        "Works on incomplete campaigns and on campaigns holding only some kinds of cases.");
    rep->add_option("DIR", r->dir, "Campaign folder (holds campaign.sqlite)")->required();
    rep->add_option("--out", r->out, "Report folder: report.md, results.csv, tables/, plots/")->required();
    rep->add_option("--speed", r->speed,
                    "Wind speed of the per-elevation wind table, m/s (default 9; the nearest simulated speed is used)")
        ->check(CLI::PositiveNumber);
    rep->add_option("--budget-elevation", r->budgetElevation, "Elevation of the budget comparison, deg (default 20)");
    rep->add_option("--budget", r->budget,
                    "Allocations as SPEED:ARCSEC pairs (default 3.5:0.30,9:2.0,15:5.5: dynamic PE allowed at each wind "
                    "speed)");
    rep->add_option("--case", r->caseName,
                    "A case (name or id) whose pointing-error spectra (PSD and cumulative RMS from its run directory, "
                    "modes marked) and per-mode contribution table (the case run again with the modal solver) go "
                    "into the report; a tracking case");
    rep->add_option("--min-share", r->minSharePercent,
                    "With --case: contribution-table rows for modes whose share or own share of XEL or EL reaches "
                    "this many percent (default 0.5; the rest in one row)");
    rep->add_flag("--no-margins", r->noMargins, "Leave out the control characteristics (no linearisation)");
    rep->add_flag("--no-plots", r->noPlots, "Leave out the plots (no gnuplot)");
    rep->callback([r]() {
        ReportOptions o;
        o.campaignDir = r->dir;
        o.outDir = r->out;
        if (r->speed > 0) o.speedMs = r->speed;
        o.budgetElevationDeg = r->budgetElevation;
        if (!r->budget.empty()) o.budget = parseBudget(r->budget);
        o.spectraCase = r->caseName;
        if (!(r->minSharePercent >= 0) || !(r->minSharePercent <= 100))
            throw InputError("", "--min-share", "must be a percentage in [0, 100]");
        o.contributionMinShare = r->minSharePercent / 100;
        o.margins = !r->noMargins;
        o.plots = !r->noPlots;
        const ReportResult res = writeReport(o);
        std::printf("report of %d cases (%d done, %d failed, %d not run) -> %s/report.md (%zu files)\n", res.cases,
                    res.done, res.failed, res.pending, r->out.c_str(), res.files.size());
        for (const auto& n : res.notes) std::printf("note: %s\n", n.c_str());
    });

    auto m = std::make_shared<std::pair<std::vector<std::string>, std::string>>();
    CLI::App* mer = cmd->add_subcommand(
        "merge",
        "Join campaign folders (e.g. the shards of a job array) into one: rows taken done over failed over pending, "
        "run directories hard-linked (or copied). The result can be reported or resumed like any campaign folder.");
    mer->add_option("DIRS", m->first, "Campaign folders to merge")->required();
    mer->add_option("--out", m->second, "Merged campaign folder (created; may already hold part of the campaign)")
        ->required();
    mer->callback([m]() {
        const MergeStats st = mergeCampaigns(m->first, m->second);
        for (const auto& w : st.warnings) std::fprintf(stderr, "boresight: warning: %s\n", w.c_str());
        std::printf("merged %d folders into %s: %d cases added, %d replaced by better results, %d already there%s\n",
                    st.sources, m->second.c_str(), st.added, st.replaced, st.kept,
                    st.differing ? (", " + std::to_string(st.differing) + " done with differing figures").c_str() : "");
    });

    auto s = std::make_shared<std::pair<std::string, bool>>();
    CLI::App* sta = cmd->add_subcommand("status", "Progress of a campaign folder: cases per status, measured "
                                                  "real-time factor; --failed lists failed cases with their errors.");
    sta->add_option("DIR", s->first, "Campaign folder")->required();
    sta->add_flag("--failed", s->second, "List the failed cases with their errors");
    sta->callback([s]() { statusCommand(s->first, s->second); });

    auto w = std::make_shared<WorkerArgs>();
    CLI::App* wk = cmd->add_subcommand("worker", "Internal: a campaign worker process (started by the coordinator)");
    wk->group("");  // hidden from --help
    wk->add_option("--in-fd", w->inFd, "Descriptor the tasks arrive on");
    wk->add_option("--out-fd", w->outFd, "Descriptor the results go to");
    wk->add_option("--label", w->label, "Worker name in the results");
    wk->callback([w]() { exitCode() = workerLoop(w->inFd, w->outFd, w->label); });
});

}  // namespace
}  // namespace boresight::cli
