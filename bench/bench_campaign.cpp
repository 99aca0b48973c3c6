// Parallel efficiency of local campaigns: the same small campaign (tracking
// cases on the reference model) run with 1 and 2 worker processes.
// efficiency(W) = T(1) / (W * T(W)); busy = sum of the cases' times in the
// workers / (W * T(W)), the share of worker time spent inside cases (what the
// scheduler controls). Measures, never asserts. Other load on the machine
// shows in the per-case times and the load average printed.
//
// Usage: build/bench/bench_campaign [--cases N] [--duration S] [--workers 1,2]
//   N cases (default 8) of S simulated seconds each (default 20).
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "src/campaign/database.hpp"
#include "src/campaign/executor.hpp"
#include "src/campaign/sweep.hpp"
#include "src/campaign/worker.hpp"

namespace fs = std::filesystem;
using namespace boresight::campaign;

int main(int argc, char** argv) {
    int cases = 8;
    double duration = 20;
    std::vector<int> workers = {1, 2};
    CLI::App app("Parallel efficiency of `boresight campaign` at several worker counts (docs/performance.md)");
    app.add_option("--cases", cases, "Tracking cases in the campaign (default 8)");
    app.add_option("--duration", duration, "Simulated seconds per case (default 20)");
    app.add_option("--workers", workers, "Worker counts to measure, comma-separated (default 1,2)")->delimiter(',');
    CLI11_PARSE(app, argc, argv);
    const fs::path exe = fs::path(selfExecutable()).parent_path().parent_path() / "boresight";
    if (!fs::exists(exe)) {
        std::fprintf(stderr, "boresight binary not found at %s\n", exe.c_str());
        return 1;
    }
    const fs::path tmp = fs::temp_directory_path() / ("boresight-bench-campaign-" + std::to_string(::getpid()));
    fs::create_directories(tmp);
    std::ostringstream sweep;
    sweep << "campaign: bench\nbase:\n  model: " << BORESIGHT_SOURCE_DIR << "/models/atlast50/atlast50.urdf\n"
          << "  pose: {azimuth_deg: 0, elevation_deg: 45}\n  duration_s: " << duration << "\n  settling_s: 1\n"
          << "  output: {frames_hz: 0}\n  excitation:\n"
          << "    - {type: torque_step, link: m2_unit, axis: [0, 0, 1], torque_nm: 2e5, time_s: 1}\n"
          << "axes:\n  excitation.0.torque_nm: {start: 1e5, stop: " << cases * 1e5 << ", count: " << cases << "}\n";
    const Sweep sw = parseSweep(sweep.str(), (tmp / "bench.yaml").string(), tmp.string());
    std::printf("campaign benchmark: %d tracking cases x %.0f s simulated on the reference model, %d CPUs available\n",
                cases, duration, defaultWorkerCount());
    std::printf("%8s %10s %10s %10s %8s %13s %14s\n", "workers", "wall [s]", "speedup", "efficiency", "busy",
                "case mean [s]", "sim RTF/worker");
    double t1 = 0;
    for (int w : workers) {
        RunOptions o;
        o.outDir = (tmp / ("w" + std::to_string(w))).string();
        o.workers = w;
        o.quiet = true;
        o.workerExecutable = exe.string();
        std::fflush(stdout);
        const auto t0 = std::chrono::steady_clock::now();
        std::string load;
        std::getline(std::ifstream("/proc/loadavg"), load);
        const int rc = runCampaign(sw, o);
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (rc != 0) {
            std::fprintf(stderr, "campaign with %d workers failed (exit %d)\n", w, rc);
            return 1;
        }
        Database db((fs::path(o.outDir) / "campaign.sqlite").string(), true);
        double elapsed = 0, sim = 0, wall = 0;
        for (const CaseRow& r : db.loadCases()) {
            elapsed += r.elapsedS.value_or(0);
            sim += r.simS.value_or(0);
            wall += r.wallS.value_or(0);
        }
        if (w == workers.front()) t1 = t * w;  // normalised to one worker
        // busy: the share of the workers' time spent inside cases (scheduling overhead, idle tails).
        std::printf("%8d %10.2f %10.2f %8.1f %% %6.1f %% %13.3f %14.1f   (load average before: %s)\n", w, t, t1 / t,
                    100.0 * t1 / (w * t), 100.0 * elapsed / (w * t), elapsed / cases, wall > 0 ? sim / wall : 0.0,
                    load.c_str());
    }
    fs::remove_all(tmp);
    return 0;
}
