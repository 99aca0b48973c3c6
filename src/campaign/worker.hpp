#pragma once
// Running campaign cases: one case in this process (executeCase), the worker
// loop behind the hidden `boresight campaign worker` command, and
// WorkerProcess, the coordinator's handle on one worker child process.
//
// Protocol between a coordinator and a worker: one JSON object per line,
// tasks (CaseTask::toJson) on the worker's input descriptor and results
// (resultToJson) on its output descriptor. A worker runs tasks one after the
// other until its input is closed.
#include <sys/types.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "src/campaign/case_result.hpp"

namespace boresight::sim {
class ModelCache;
}

namespace boresight::campaign {

/// One case to run.
struct CaseTask {
    std::string id, name;
    std::string caseYaml;           ///< the complete case file text
    std::string label;              ///< name the case is parsed under (`<sweep file>#<id>`)
    std::string baseDir;            ///< folder relative paths of the case resolve against (absolute)
    std::string runDir;             ///< run directory to write (absolute)
    std::string runDirRelative;     ///< the same relative to the campaign folder (stored in the database)
    double timeoutS = 0;            ///< wall-clock limit of the case, 0 = none

    nlohmann::json toJson() const;
    static CaseTask fromJson(const nlohmann::json& j);
};

nlohmann::json resultToJson(const CaseResult& r);
CaseResult resultFromJson(const nlohmann::json& j);

/// Run one case in this process exactly like `boresight run`: parse the case
/// text, sim::runCase, write the run directory (also for a diverged run, with
/// its partial time series). Never throws: input errors, run errors and other
/// exceptions come back as runStatus input-error / failed / error with the
/// message. `cache` (optional): models and controller files read by earlier
/// cases of this process (a worker keeps one for all its cases).
CaseResult executeCase(const CaseTask& task, const std::string& workerLabel, sim::ModelCache* cache = nullptr);

/// The worker loop: tasks from `inFd`, results to `outFd`, until `inFd` is
/// closed. Returns the process exit code.
int workerLoop(int inFd, int outFd, const std::string& workerLabel);

/// This machine's host name.
std::string hostName();

/// Path of the running executable (/proc/self/exe).
std::string selfExecutable();

/// One worker child process: fork + exec of `executable campaign worker`,
/// tasks and results over two pipes, stderr appended to `logPath`. The child
/// is killed if this process dies (PR_SET_PDEATHSIG). A crash or a timeout of
/// the child is reported as the result of its current case, and the next
/// start() spawns a fresh child.
class WorkerProcess {
public:
    WorkerProcess(std::string executable, std::string logPath, std::string label);
    ~WorkerProcess();
    WorkerProcess(const WorkerProcess&) = delete;
    WorkerProcess& operator=(const WorkerProcess&) = delete;

    const std::string& label() const { return label_; }
    bool busy() const { return busy_; }
    const std::string& currentId() const { return task_.id; }
    /// Descriptor to wait on (readable when a result or EOF arrives), -1 if no child.
    int resultFd() const { return fromChild_; }

    /// Send a task (spawning the child if needed). Throws RunError if no
    /// child can be started.
    void start(const CaseTask& task);
    /// If the current task has finished, crashed or timed out: its result.
    /// Never blocks.
    std::optional<CaseResult> poll();
    /// Kill the child (current task abandoned).
    void kill();
    /// Close the child's input and wait for it to exit.
    void shutdown();

private:
    void spawn();
    void reap(bool force);
    CaseResult failure(const std::string& runStatus, const std::string& error) const;

    std::string exe_, log_, label_;
    pid_t pid_ = -1;
    int toChild_ = -1, fromChild_ = -1;
    bool busy_ = false;
    CaseTask task_;
    std::string buffer_;
    std::chrono::steady_clock::time_point started_;
    int lastStatus_ = 0;
};

}  // namespace boresight::campaign
