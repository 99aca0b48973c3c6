#include "src/campaign/executor.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <exception>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "boresight/version.hpp"
#include "src/campaign/folder.hpp"
#include "src/campaign/mpi_link.hpp"
#include "src/campaign/worker.hpp"
#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/utc_time.hpp"
#include "src/sim/run_case.hpp"

namespace fs = std::filesystem;

namespace boresight::campaign {
namespace {

volatile std::sig_atomic_t g_stopSignal = 0;

void onStopSignal(int sig) { g_stopSignal = sig; }

/// SIGINT/SIGTERM set a flag (no SA_RESTART, so poll() returns); SIGPIPE ignored.
class SignalGuard {
public:
    SignalGuard() {
        g_stopSignal = 0;
        struct sigaction sa {};
        sa.sa_handler = onStopSignal;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, &oldInt_);
        sigaction(SIGTERM, &sa, &oldTerm_);
        struct sigaction ign {};
        ign.sa_handler = SIG_IGN;
        sigaction(SIGPIPE, &ign, &oldPipe_);
    }
    ~SignalGuard() {
        sigaction(SIGINT, &oldInt_, nullptr);
        sigaction(SIGTERM, &oldTerm_, nullptr);
        sigaction(SIGPIPE, &oldPipe_, nullptr);
    }

private:
    struct sigaction oldInt_ {}, oldTerm_ {}, oldPipe_ {};
};

// --- slots: where a case can run ------------------------------------------------

class Slot {
public:
    virtual ~Slot() = default;
    virtual std::string label() const = 0;
    virtual void start(const CaseTask& task) = 0;
    virtual std::optional<CaseResult> poll() = 0;
    virtual int fd() const { return -1; }
    virtual void stop() = 0;
    virtual void abandon() = 0;
    bool busy = false;
    std::string caseId;
};

class LocalSlot : public Slot {
public:
    LocalSlot(const std::string& exe, const std::string& log, const std::string& label) : w_(exe, log, label) {}
    std::string label() const override { return w_.label(); }
    void start(const CaseTask& t) override { w_.start(t); }
    std::optional<CaseResult> poll() override { return w_.poll(); }
    int fd() const override { return w_.resultFd(); }
    void stop() override { w_.shutdown(); }
    void abandon() override { w_.kill(); }

private:
    WorkerProcess w_;
};

class RemoteSlot : public Slot {
public:
    explicit RemoteSlot(int rank) : rank_(rank) {}
    std::string label() const override { return "rank-" + std::to_string(rank_); }
    void start(const CaseTask& t) override { mpi::send(rank_, mpi::kTagTask, t.toJson().dump()); }
    std::optional<CaseResult> poll() override {
        auto m = mpi::tryReceive(rank_, mpi::kTagResult);
        if (!m) return std::nullopt;
        try {
            return resultFromJson(nlohmann::json::parse(m->data));
        } catch (const std::exception& e) {
            CaseResult r;
            r.runStatus = "error";
            r.error = std::string("unreadable result from ") + label() + ": " + e.what();
            r.worker = label();
            return r;
        }
    }
    void stop() override {
        if (!stopped_) mpi::send(rank_, mpi::kTagStop, "");
        stopped_ = true;
    }
    void abandon() override {}

private:
    int rank_;
    bool stopped_ = false;
};

// --- helpers -------------------------------------------------------------------

CaseRow rowFor(const SweepCase& c) {
    CaseRow r;
    r.id = c.id;
    r.name = c.name;
    r.group = c.group;
    r.seq = static_cast<long long>(c.seq);
    r.parameters = c.parameters.dump();
    r.caseJson = c.caseJson.dump();
    r.caseYaml = c.caseYaml;
    r.status = CaseStatus::Pending;
    extractCaseKeys(r);
    return r;
}

std::string runDirName(const std::string& id, const std::string& name) { return "runs/" + id + "-" + name; }

std::string figuresText(const CaseResult& r) {
    const auto& s = r.summary;
    auto get = [&](const char* part, const char* coord) -> double {
        try {
            return s.at(part).at(coord).at("dynamic").get<double>();
        } catch (...) {
            return std::nan("");
        }
    };
    char b[200];
    std::snprintf(b, sizeof b, "dynamic PE XEL %.4f EL %.4f arcsec", get("pe_arcsec", "xel"), get("pe_arcsec", "el"));
    return b;
}

std::string firstLine(const std::string& s, std::size_t max = 160) {
    std::string out = s.substr(0, s.find('\n'));
    if (out.size() > max) out = out.substr(0, max - 3) + "...";
    return out;
}

/// Remove half-written run directories a killed worker may have left.
void removeLeftovers(const fs::path& runs) {
    std::error_code ec;
    if (!fs::is_directory(runs, ec)) return;
    for (const auto& e : fs::directory_iterator(runs, ec)) {
        const std::string n = e.path().filename().string();
        if (n.size() > 1 && n[0] == '.' && (n.find(".partial.") != std::string::npos || n.find(".old.") != std::string::npos))
            fs::remove_all(e.path(), ec);
    }
}

}  // namespace

// --- sharding, estimates -----------------------------------------------------------

Shard parseShard(const std::string& text, const std::string& option) {
    Shard s;
    const std::size_t slash = text.find('/');
    try {
        if (slash == std::string::npos) throw std::invalid_argument(text);
        std::size_t a = 0, b = 0;
        s.index = std::stoi(text.substr(0, slash), &a);
        s.count = std::stoi(text.substr(slash + 1), &b);
        if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument(text);
    } catch (const std::exception&) {
        throw InputError("", option, "expected I/N (shard I of N, 1 <= I <= N), got '" + text + "'");
    }
    if (s.count < 1 || s.index < 1 || s.index > s.count)
        throw InputError("", option, "shard " + text + ": need 1 <= I <= N (for a 0-based job array index use $((ID+1))/N)");
    return s;
}

std::vector<std::size_t> shardCases(const std::vector<SweepCase>& cases, const Shard& shard) {
    std::vector<std::size_t> order(cases.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    if (!shard.active()) return order;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (cases[a].durationS != cases[b].durationS) return cases[a].durationS > cases[b].durationS;
        return cases[a].id < cases[b].id;
    });
    std::vector<double> load(static_cast<std::size_t>(shard.count), 0.0);
    std::vector<std::size_t> mine;
    for (std::size_t i : order) {
        const std::size_t k = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
        load[k] += cases[i].durationS;
        if (static_cast<int>(k) + 1 == shard.index) mine.push_back(i);
    }
    std::sort(mine.begin(), mine.end());
    return mine;
}

int defaultWorkerCount() {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) == 0) {
        const int n = CPU_COUNT(&set);
        if (n > 0) return n;
    }
    const long n = ::sysconf(_SC_NPROCESSORS_ONLN);
    return n > 0 ? static_cast<int>(n) : 1;
}

CostEstimate estimateCost(const std::vector<double>& durationsS, int workers, std::optional<double> rtf,
                          double overheadS, const std::string& source) {
    CostEstimate e;
    e.cases = durationsS.size();
    e.workers = std::max(1, workers);
    e.realTimeFactor = rtf;
    e.overheadS = overheadS;
    e.source = source;
    for (double d : durationsS) e.simulatedS += d;
    if (!rtf || !(*rtf > 0)) return e;
    std::vector<double> costs;
    for (double d : durationsS) costs.push_back(overheadS + d / *rtf);
    std::sort(costs.rbegin(), costs.rend());
    std::vector<double> load(static_cast<std::size_t>(e.workers), 0.0);
    for (double c : costs) {
        e.cpuS += c;
        *std::min_element(load.begin(), load.end()) += c;
    }
    e.wallS = load.empty() ? 0 : *std::max_element(load.begin(), load.end());
    return e;
}

std::optional<std::pair<double, double>> measuredRealTimeFactor(Database& db) {
    double sim = 0, wall = 0, over = 0;
    int n = 0;
    for (const CaseRow& r : db.loadCases()) {
        if (r.status != CaseStatus::Done || !r.simS || !r.wallS || !(*r.wallS > 0)) continue;
        sim += *r.simS;
        wall += *r.wallS;
        if (r.elapsedS) over += std::max(0.0, *r.elapsedS - *r.wallS);
        ++n;
    }
    if (n == 0 || !(wall > 0)) return std::nullopt;
    return std::make_pair(sim / wall, over / n);
}

Calibration calibrate(const Sweep& sweep, const SweepCase& c, double simulatedS) {
    sim::CaseSpec spec = makeCaseSpec(sweep, c);
    spec.durationS = std::min(spec.durationS, simulatedS);
    spec.settlingS = std::min(spec.settlingS, 0.5 * spec.durationS);
    const auto t0 = std::chrono::steady_clock::now();
    const sim::CaseRun run = sim::runCase(spec);
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    Calibration cal;
    cal.simulatedS = run.result.simulatedS;
    cal.realTimeFactor = run.result.wallS > 0 ? run.result.simulatedS / run.result.wallS : 0;
    cal.overheadS = std::max(0.0, total - run.result.wallS);
    if (!run.result.ok())
        throw RunError("calibration run of '" + c.name + "' " + sim::runStatusName(run.result.status) + ": " +
                       run.result.error);
    return cal;
}

std::string formatDuration(double s) {
    char b[64];
    if (!std::isfinite(s) || s < 0) return "?";
    if (s < 60) std::snprintf(b, sizeof b, "%.1f s", s);
    else if (s < 3600) std::snprintf(b, sizeof b, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
    else if (s < 86400 * 2) std::snprintf(b, sizeof b, "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
    else std::snprintf(b, sizeof b, "%.1f days", s / 86400);
    return b;
}

// --- the coordinator ---------------------------------------------------------------

void stopRelays(mpi::Session& session) {
    for (int r = 1; r < session.size(); ++r) mpi::send(r, mpi::kTagStop, "");
}

int runCampaign(const Sweep& sweep, const RunOptions& o) {
    // Under MPI, errors before scheduling must release the waiting ranks.
    struct RelayGuard {
        mpi::Session* session;
        bool armed = true;
        ~RelayGuard() {
            if (session && armed && std::uncaught_exceptions() > 0) {
                try {
                    stopRelays(*session);
                } catch (...) {
                }
            }
        }
    } relayGuard{o.mpi};
    if (o.outDir.empty()) throw InputError("", "--out", "a campaign needs an output folder");
    const fs::path dir = fs::absolute(o.outDir).lexically_normal();
    std::error_code ec;
    fs::create_directories(dir / "runs", ec);
    fs::create_directories(dir / "logs", ec);
    if (!fs::is_directory(dir)) throw InputError(o.outDir, "", "cannot create the campaign folder");
    FolderLock lock(dir);
    removeLeftovers(dir / "runs");
    Database db(databasePath(dir).string());

    // The folder must hold this campaign (or nothing yet).
    const std::string shardText = o.shard.active() ? o.shard.text() : "";
    if (auto name = db.getMeta("campaign"); name && *name != sweep.name)
        throw InputError(o.outDir, "", "the folder holds campaign '" + *name + "', not '" + sweep.name +
                                           "'; use another --out");
    if (auto sh = db.getMeta("shard"); sh && !sh->empty() && !shardText.empty() && *sh != shardText)
        throw InputError(o.outDir, "", "the folder holds shard " + *sh + " of the campaign; give each shard its own --out "
                                       "and join them with `boresight campaign merge`");
    const std::string sweepDirAbs = fs::absolute(sweep.dir.empty() ? fs::path(".") : fs::path(sweep.dir)).lexically_normal().string();
    db.transaction([&] {
        if (!db.getMeta("created_utc")) db.setMeta("created_utc", utcNow());
        db.setMeta("campaign", sweep.name);
        db.setMeta("description", sweep.description);
        db.setMeta("sweep_file", sweep.file.empty() ? "" : fs::absolute(sweep.file).lexically_normal().string());
        db.setMeta("sweep_dir", sweepDirAbs);
        db.setMeta("sweep_sha256", sweep.sha256);
        db.setMeta("sweep_text", sweep.text);
        db.setMeta("boresight_version", std::string(kVersion) + " (" + kGitCommit + ")");
        if (shardText.empty() || !db.getMeta("shard") || !db.getMeta("shard")->empty()) db.setMeta("shard", shardText);
        db.setMeta("updated_utc", utcNow());
    });
    writeFileAtomic(dir / "sweep.yaml", sweep.text);

    // Sync the database with the expansion.
    const std::vector<std::size_t> selected = shardCases(sweep.cases, o.shard);
    std::map<std::string, CaseRow> existing;
    for (auto& r : db.loadCases()) existing.emplace(r.id, std::move(r));
    std::set<std::string> inSweep;
    for (const auto& c : sweep.cases) inSweep.insert(c.id);
    std::vector<std::string> stale;
    for (const auto& [id, r] : existing)
        if (!inSweep.count(id)) stale.push_back(id);

    int interrupted = 0, doneBefore = 0, exhausted = 0;
    std::vector<std::size_t> todo;
    std::vector<std::pair<std::size_t, std::string>> invalid;
    db.transaction([&] {
        interrupted = db.resetInterrupted();
        for (std::size_t i : selected) {
            const SweepCase& c = sweep.cases[i];
            auto it = existing.find(c.id);
            if (it == existing.end()) {
                db.putCase(rowFor(c));
            } else if (it->second.status == CaseStatus::Done) {
                ++doneBefore;
                continue;
            } else {
                db.refreshCase(rowFor(c));
                if (it->second.status == CaseStatus::Failed && it->second.attempts >= o.maxAttempts) {
                    ++exhausted;
                    continue;
                }
            }
            todo.push_back(i);
        }
        if (o.prune)
            for (const auto& id : stale) {
                const CaseRow& r = existing.at(id);
                if (!r.runDir.empty()) fs::remove_all(dir / r.runDir, ec);
                db.deleteCase(id);
            }
    });
    // Validate before spending CPU: invalid cases are recorded as failed at once.
    std::vector<std::size_t> runnable;
    CaseChecker checker;
    for (std::size_t i : todo) {
        std::string err = checker.check(sweep, sweep.cases[i]);
        if (err.empty()) runnable.push_back(i);
        else invalid.emplace_back(i, err);
    }
    for (const auto& [i, err] : invalid) {
        const SweepCase& c = sweep.cases[i];
        CaseResult r;
        r.runStatus = "invalid";
        r.error = err;
        r.worker = "coordinator";
        r.host = hostName();
        r.finishedUtc = utcNow();
        db.transaction([&] {
            db.markRunning(c.id, "coordinator", r.finishedUtc);
            db.recordResult(c.id, r);
        });
    }
    // Longest cases first: the schedule's tail is short.
    std::stable_sort(runnable.begin(), runnable.end(), [&](std::size_t a, std::size_t b) {
        return sweep.cases[a].durationS > sweep.cases[b].durationS;
    });

    const int remoteRanks = o.mpi ? o.mpi->size() - 1 : 0;
    const int localWorkers = o.mpi ? 1 : (o.workers > 0 ? o.workers : defaultWorkerCount());
    const int slotsWanted = std::max(1, std::min<int>(localWorkers + remoteRanks, static_cast<int>(runnable.size())));
    const std::string exe = o.workerExecutable.empty() ? selfExecutable() : o.workerExecutable;

    std::printf("campaign %s: %zu cases%s; %d done before, %zu to run", sweep.name.c_str(), selected.size(),
                o.shard.active() ? (" in shard " + o.shard.text() + " of " + std::to_string(sweep.cases.size())).c_str() : "",
                doneBefore, runnable.size());
    if (interrupted) std::printf(" (%d interrupted earlier)", interrupted);
    if (exhausted) std::printf(", %d failed and not retried (%d attempts; --max-attempts)", exhausted, o.maxAttempts);
    if (!invalid.empty()) std::printf(", %zu invalid", invalid.size());
    if (o.mpi) std::printf("; MPI: %d ranks, one worker each", o.mpi->size());
    else {
        const int shown = std::min(localWorkers, std::max<int>(1, static_cast<int>(runnable.size())));
        std::printf("; %d worker process%s", shown, shown == 1 ? "" : "es");
    }
    std::printf("\n");
    for (const auto& [i, err] : invalid)
        std::fprintf(stderr, "boresight: case %s (%s) is invalid and recorded as failed: %s\n",
                     sweep.cases[i].name.c_str(), sweep.cases[i].id.c_str(), err.c_str());
    if (!stale.empty()) {
        if (o.prune) std::printf("pruned %zu cases that are no longer in the sweep\n", stale.size());
        else
            std::fprintf(stderr,
                         "boresight: warning: %s holds %zu cases that are not in this sweep (the sweep, its base case or "
                         "the model changed); they stay in the database and in reports; --prune deletes them\n",
                         o.outDir.c_str(), stale.size());
    }
    std::fflush(stdout);

    // Slots: local worker processes (rank 0 keeps one under MPI) and remote ranks.
    std::vector<std::unique_ptr<Slot>> slots;
    const int nLocal = std::min(localWorkers, slotsWanted);
    for (int k = 0; k < nLocal; ++k) {
        const std::string label = o.mpi ? "rank-0" : "local-" + std::to_string(k + 1);
        slots.push_back(std::make_unique<LocalSlot>(exe, (dir / "logs" / ("worker-" + label + ".log")).string(), label));
    }
    for (int r = 1; r <= remoteRanks; ++r) slots.push_back(std::make_unique<RemoteSlot>(r));

    SignalGuard signals;
    std::size_t next = 0, finished = 0, failedNow = 0;
    double simRemaining = 0, simDone = 0;
    for (std::size_t i : runnable) simRemaining += sweep.cases[i].durationS;
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t total = runnable.size();
    std::map<std::string, std::size_t> indexOf;
    for (std::size_t i : runnable) indexOf[sweep.cases[i].id] = i;

    relayGuard.armed = false;  // from here on the remote slots stop their ranks
    auto anyBusy = [&] {
        return std::any_of(slots.begin(), slots.end(), [](const auto& s) { return s->busy; });
    };
    try {
        while ((next < runnable.size() || anyBusy()) && !g_stopSignal) {
            for (auto& s : slots) {
                if (s->busy || next >= runnable.size() || g_stopSignal) continue;
                const SweepCase& c = sweep.cases[runnable[next++]];
                CaseTask t;
                t.id = c.id;
                t.name = c.name;
                t.caseYaml = c.caseYaml;
                t.label = caseLabel(sweep, c);
                t.baseDir = sweepDirAbs;
                t.runDirRelative = runDirName(c.id, c.name);
                t.runDir = (dir / t.runDirRelative).string();
                t.timeoutS = o.caseTimeoutS;
                db.transaction([&] { db.markRunning(c.id, s->label(), utcNow()); });
                s->start(t);
                s->busy = true;
                s->caseId = c.id;
            }
            std::vector<pollfd> fds;
            for (auto& s : slots)
                if (s->busy && s->fd() >= 0) fds.push_back({s->fd(), POLLIN, 0});
            ::poll(fds.data(), fds.size(), remoteRanks > 0 ? 5 : 250);
            for (auto& s : slots) {
                if (!s->busy) continue;
                std::optional<CaseResult> r = s->poll();
                if (!r) continue;
                s->busy = false;
                const SweepCase& c = sweep.cases[indexOf.at(s->caseId)];
                if (g_stopSignal && r->runStatus == "crashed") {
                    // Most likely killed by the same signal that stops the campaign: not the case's fault.
                    db.setStatus(c.id, CaseStatus::Pending);
                    continue;
                }
                if (r->worker.empty()) r->worker = s->label();
                db.transaction([&] { db.recordResult(c.id, *r); });
                ++finished;
                simRemaining -= c.durationS;
                simDone += c.durationS;
                const bool ok = r->runStatus == "ok";
                if (!ok) ++failedNow;
                if (!o.quiet) {
                    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                    const double eta = simDone > 0 ? simRemaining * elapsed / simDone : -1;
                    std::printf("[%*zu/%zu] %-6s %s %s  %s  %.1f s on %s%s\n", static_cast<int>(std::to_string(total).size()),
                                finished, total, ok ? "done" : "FAILED", c.id.c_str(), c.name.c_str(),
                                ok ? figuresText(*r).c_str() : (r->runStatus + ": " + firstLine(r->error)).c_str(),
                                r->elapsedS, r->worker.c_str(),
                                finished < total ? ("  ETA " + formatDuration(eta)).c_str() : "");
                    std::fflush(stdout);
                }
            }
        }
    } catch (const std::exception& e) {
        // A database or system error: in-flight cases back to pending, workers gone.
        for (auto& s : slots)
            if (s->busy) {
                s->abandon();
                try {
                    db.setStatus(s->caseId, CaseStatus::Pending);
                } catch (...) {
                }
            }
        std::fflush(stdout);
        if (o.mpi) {  // ranks may be busy: end the whole job
            std::fprintf(stderr, "boresight: failed: %s\n", e.what());
            mpi::abortAll(kExitRunFailure);
        }
        throw;
    }

    if (g_stopSignal) {
        int back = 0;
        for (auto& s : slots)
            if (s->busy) {
                s->abandon();
                db.setStatus(s->caseId, CaseStatus::Pending);
                ++back;
            }
        std::printf("interrupted (signal %d): %d case%s in flight returned to pending; run the same command again to "
                    "continue\n",
                    static_cast<int>(g_stopSignal), back, back == 1 ? "" : "s");
        if (o.mpi) mpi::abortAll(130);
        return 130;
    }
    for (auto& s : slots) s->stop();  // remote ranks get their stop message here

    // Final state of the selection.
    int done = 0, failed = 0, other = 0;
    std::set<std::string> mine;
    for (std::size_t i : selected) mine.insert(sweep.cases[i].id);
    for (const CaseRow& r : db.loadCases()) {
        if (!mine.count(r.id)) continue;
        if (r.status == CaseStatus::Done) ++done;
        else if (r.status == CaseStatus::Failed) ++failed;
        else ++other;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("campaign %s: %d of %zu cases done, %d failed%s; this run: %zu cases in %s (%zu failed). Database: %s\n",
                sweep.name.c_str(), done, selected.size(), failed, other ? (", " + std::to_string(other) + " pending").c_str() : "",
                finished, formatDuration(wall).c_str(), failedNow, databasePath(dir).c_str());
    if (failed) std::printf("failed cases: `boresight campaign status %s --failed`\n", o.outDir.c_str());
    return failed || other ? kExitRunFailure : kExitOk;
}

int runRelay(const RunOptions& o, int rank) {
    const fs::path dir = fs::absolute(o.outDir).lexically_normal();
    std::error_code ec;
    fs::create_directories(dir / "logs", ec);
    const std::string label = "rank-" + std::to_string(rank);
    WorkerProcess w(o.workerExecutable.empty() ? selfExecutable() : o.workerExecutable,
                    (dir / "logs" / ("worker-" + label + ".log")).string(), label);
    struct sigaction ign {};
    ign.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &ign, nullptr);
    while (true) {
        mpi::Message m = mpi::receive(0, -1);
        if (m.tag == mpi::kTagStop) break;
        if (m.tag != mpi::kTagTask) continue;
        CaseResult r;
        try {
            w.start(CaseTask::fromJson(nlohmann::json::parse(m.data)));
            std::optional<CaseResult> res;
            while (!(res = w.poll())) {
                pollfd p{w.resultFd(), POLLIN, 0};
                ::poll(&p, 1, 250);
            }
            r = *res;
        } catch (const std::exception& e) {
            r.runStatus = "error";
            r.error = label + ": " + e.what();
            r.worker = label;
            r.host = hostName();
            r.finishedUtc = utcNow();
        }
        mpi::send(0, mpi::kTagResult, resultToJson(r).dump());
    }
    w.shutdown();
    return kExitOk;
}

}  // namespace boresight::campaign
