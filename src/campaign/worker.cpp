#include "src/campaign/worker.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "src/campaign/sweep.hpp"
#include "src/common/error.hpp"
#include "src/common/utc_time.hpp"
#include "src/sim/run_case.hpp"
#include "src/sim/run_output.hpp"

namespace fs = std::filesystem;

namespace boresight::campaign {
namespace {

/// Write all of `data`; false on a closed pipe or another error.
bool writeAll(int fd, const std::string& data) {
    std::size_t done = 0;
    while (done < data.size()) {
        ssize_t n = ::write(fd, data.data() + done, data.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        done += static_cast<std::size_t>(n);
    }
    return true;
}

std::string signalText(int sig) {
    const char* name = ::strsignal(sig);
    return "signal " + std::to_string(sig) + (name ? std::string(" (") + name + ")" : "");
}

/// Move `fd` to `target` in a child before exec (no CLOEXEC on the target).
void placeFd(int fd, int target) {
    if (fd == target) {
        int flags = ::fcntl(fd, F_GETFD);
        ::fcntl(fd, F_SETFD, flags & ~FD_CLOEXEC);
    } else {
        ::dup2(fd, target);
    }
}

}  // namespace

nlohmann::json CaseTask::toJson() const {
    return {{"id", id},           {"name", name},       {"case_yaml", caseYaml},
            {"label", label},     {"base_dir", baseDir}, {"run_dir", runDir},
            {"run_dir_relative", runDirRelative}, {"timeout_s", timeoutS}};
}

CaseTask CaseTask::fromJson(const nlohmann::json& j) {
    CaseTask t;
    t.id = j.at("id").get<std::string>();
    t.name = j.at("name").get<std::string>();
    t.caseYaml = j.at("case_yaml").get<std::string>();
    t.label = j.at("label").get<std::string>();
    t.baseDir = j.at("base_dir").get<std::string>();
    t.runDir = j.at("run_dir").get<std::string>();
    t.runDirRelative = j.at("run_dir_relative").get<std::string>();
    t.timeoutS = j.value("timeout_s", 0.0);
    return t;
}

nlohmann::json resultToJson(const CaseResult& r) {
    return {{"run_status", r.runStatus}, {"error", r.error},     {"run_dir", r.runDir},
            {"worker", r.worker},        {"host", r.host},       {"finished_utc", r.finishedUtc},
            {"elapsed_s", r.elapsedS},   {"summary", r.summary}};
}

CaseResult resultFromJson(const nlohmann::json& j) {
    CaseResult r;
    r.runStatus = j.at("run_status").get<std::string>();
    r.error = j.value("error", "");
    r.runDir = j.value("run_dir", "");
    r.worker = j.value("worker", "");
    r.host = j.value("host", "");
    r.finishedUtc = j.value("finished_utc", "");
    r.elapsedS = j.value("elapsed_s", 0.0);
    r.summary = j.contains("summary") ? j["summary"] : nlohmann::json();
    return r;
}

std::string hostName() {
    char host[256] = {0};
    ::gethostname(host, sizeof host - 1);
    return host;
}

std::string selfExecutable() {
    std::error_code ec;
    fs::path p = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw RunError("cannot find the running executable (/proc/self/exe): " + ec.message());
    return p.string();
}

CaseResult executeCase(const CaseTask& task, const std::string& workerLabel, sim::ModelCache* cache) {
    CaseResult r;
    r.worker = workerLabel;
    r.host = hostName();
    const auto t0 = std::chrono::steady_clock::now();
    try {
        sim::CaseSpec c = parseCaseText(task.caseYaml, task.label, task.baseDir);
        sim::PrepareOptions po;
        po.cache = cache;
        const sim::CaseRun run = sim::runCase(c, {}, po);
        r.summary = sim::summaryJson(c, run.result);
        r.runStatus = sim::runStatusName(run.result.status);
        r.error = run.result.error;
        sim::writeRunDirectory(task.runDir, c, run.result, run.provenance);
        r.runDir = task.runDirRelative;
    } catch (const InputError& e) {
        r.runStatus = "input-error";
        r.error = e.what();
    } catch (const RunError& e) {
        if (r.runStatus.empty() || r.runStatus == "ok") r.runStatus = "failed";
        r.error = r.error.empty() ? std::string(e.what()) : r.error + "; " + e.what();
    } catch (const std::exception& e) {
        r.runStatus = "error";
        r.error = std::string("internal error: ") + e.what();
    }
    r.elapsedS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.finishedUtc = utcNow();
    return r;
}

int workerLoop(int inFd, int outFd, const std::string& workerLabel) {
    ::signal(SIGPIPE, SIG_IGN);
    ::signal(SIGINT, SIG_IGN);  // the coordinator decides when a worker stops
    FILE* in = ::fdopen(inFd, "r");
    if (!in) {
        std::fprintf(stderr, "boresight campaign worker: cannot read descriptor %d\n", inFd);
        return kExitRunFailure;
    }
    char* line = nullptr;
    std::size_t cap = 0;
    int code = kExitOk;
    sim::ModelCache cache;  // one immutable model (and controller file) per worker, parsed once
    while (::getline(&line, &cap, in) > 0) {
        CaseResult r;
        try {
            const CaseTask task = CaseTask::fromJson(nlohmann::json::parse(line));
            r = executeCase(task, workerLabel, &cache);
        } catch (const std::exception& e) {
            r.runStatus = "error";
            r.error = std::string("worker: bad task message: ") + e.what();
            r.worker = workerLabel;
            r.host = hostName();
            r.finishedUtc = utcNow();
        }
        if (!writeAll(outFd, resultToJson(r).dump() + "\n")) {
            code = kExitRunFailure;  // the coordinator is gone
            break;
        }
    }
    std::free(line);
    std::fclose(in);
    return code;
}

// --- WorkerProcess ---------------------------------------------------------------

WorkerProcess::WorkerProcess(std::string executable, std::string logPath, std::string label)
    : exe_(std::move(executable)), log_(std::move(logPath)), label_(std::move(label)) {}

WorkerProcess::~WorkerProcess() { kill(); }

void WorkerProcess::spawn() {
    int in[2], out[2];
    if (::pipe2(in, O_CLOEXEC) != 0) throw RunError(std::string("cannot create a pipe: ") + std::strerror(errno));
    if (::pipe2(out, O_CLOEXEC) != 0) {
        ::close(in[0]);
        ::close(in[1]);
        throw RunError(std::string("cannot create a pipe: ") + std::strerror(errno));
    }
    if (!log_.empty()) {
        std::error_code ec;
        fs::create_directories(fs::path(log_).parent_path(), ec);
    }
    const pid_t parent = ::getpid();
    // Everything the child needs is prepared before fork (only async-signal-safe calls after it).
    std::vector<std::string> args = {exe_, "campaign", "worker", "--in-fd", "3", "--out-fd", "4", "--label", label_};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string logPath = log_.empty() ? "/dev/null" : log_;
    const pid_t pid = ::fork();
    if (pid < 0) {
        for (int fd : {in[0], in[1], out[0], out[1]}) ::close(fd);
        throw RunError(std::string("cannot start a worker process: ") + std::strerror(errno));
    }
    if (pid == 0) {
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(127);
        // Own process group: a Ctrl-C on the terminal reaches the coordinator only,
        // which returns the cases in flight to pending and then stops its workers.
        ::setpgid(0, 0);
        // Free descriptors 3 and 4 first if the pipe ends sit elsewhere there.
        int rd = in[0], wr = out[1];
        if (rd == 4) rd = ::fcntl(rd, F_DUPFD_CLOEXEC, 5);
        if (wr == 3) wr = ::fcntl(wr, F_DUPFD_CLOEXEC, 5);
        placeFd(rd, 3);
        placeFd(wr, 4);
        const int logFd = ::open(logPath.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
        if (logFd >= 0) {
            ::dup2(logFd, 2);
            ::dup2(logFd, 1);
        }
        ::execv(exe_.c_str(), argv.data());
        ::_exit(127);
    }
    ::close(in[0]);
    ::close(out[1]);
    pid_ = pid;
    toChild_ = in[1];
    fromChild_ = out[0];
    ::fcntl(fromChild_, F_SETFL, ::fcntl(fromChild_, F_GETFL) | O_NONBLOCK);
    buffer_.clear();
}

void WorkerProcess::start(const CaseTask& task) {
    if (busy_) throw RunError("internal: worker " + label_ + " is busy");
    task_ = task;
    const std::string msg = task.toJson().dump() + "\n";
    for (int attempt = 0; attempt < 2; ++attempt) {
        if (pid_ < 0) spawn();
        if (writeAll(toChild_, msg)) {
            busy_ = true;
            started_ = std::chrono::steady_clock::now();
            return;
        }
        reap(true);  // the child died between tasks: start a fresh one
    }
    throw RunError("worker " + label_ + ": cannot send a case to a fresh worker process (" + exe_ + ")");
}

CaseResult WorkerProcess::failure(const std::string& runStatus, const std::string& error) const {
    CaseResult r;
    r.runStatus = runStatus;
    r.error = error;
    r.worker = label_;
    r.host = hostName();
    r.finishedUtc = utcNow();
    r.elapsedS = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    return r;
}

void WorkerProcess::reap(bool force) {
    if (toChild_ >= 0) ::close(toChild_);
    if (fromChild_ >= 0) ::close(fromChild_);
    toChild_ = fromChild_ = -1;
    if (pid_ > 0) {
        if (force) ::kill(pid_, SIGKILL);
        int status = 0;
        while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
        }
        lastStatus_ = status;
    }
    pid_ = -1;
    buffer_.clear();
}

std::optional<CaseResult> WorkerProcess::poll() {
    if (!busy_) return std::nullopt;
    char chunk[65536];
    while (true) {
        ssize_t n = ::read(fromChild_, chunk, sizeof chunk);
        if (n > 0) {
            buffer_.append(chunk, static_cast<std::size_t>(n));
            const std::size_t nl = buffer_.find('\n');
            if (nl != std::string::npos) {
                const std::string line = buffer_.substr(0, nl);
                buffer_.erase(0, nl + 1);
                busy_ = false;
                try {
                    return resultFromJson(nlohmann::json::parse(line));
                } catch (const std::exception& e) {
                    reap(true);
                    return failure("error", std::string("unreadable result from worker: ") + e.what());
                }
            }
            continue;
        }
        if (n == 0) {  // EOF: the child died mid-case
            reap(false);
            busy_ = false;
            std::string how = WIFSIGNALED(lastStatus_) ? "was killed by " + signalText(WTERMSIG(lastStatus_))
                              : WIFEXITED(lastStatus_) ? "exited with code " + std::to_string(WEXITSTATUS(lastStatus_))
                                                       : "ended";
            return failure("crashed", "the worker process " + how + " while running this case (worker log: " + log_ + ")");
        }
        if (errno == EINTR) continue;
        break;  // EAGAIN: nothing yet
    }
    if (task_.timeoutS > 0) {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
        if (elapsed > task_.timeoutS) {
            reap(true);
            busy_ = false;
            char b[160];
            std::snprintf(b, sizeof b, "timed out: still running after %.3g s wall (--case-timeout)", task_.timeoutS);
            return failure("timeout", b);
        }
    }
    return std::nullopt;
}

void WorkerProcess::kill() {
    if (pid_ > 0) reap(true);
    busy_ = false;
}

void WorkerProcess::shutdown() {
    if (pid_ <= 0) return;
    if (busy_) {
        kill();
        return;
    }
    ::close(toChild_);
    toChild_ = -1;
    reap(false);
}

}  // namespace boresight::campaign
