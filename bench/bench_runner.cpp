// Benchmark of the time-domain runner (`boresight run`) on the reference
// model. Measures, never asserts. Three parts:
//
//  1. Real-time factor: the reference model holding a pose (AZ 0, EL 60) for
//     --hold-s simulated seconds (default 60) with the default integrator
//     settings, one thread. Simulated s / wall s of the integration, and of
//     the whole command path (model build, equilibrium, linear plant, run
//     directory written).
//  2. Accuracy: the dynamic PE of a wind-loaded case (EL 20, 9 m/s synthetic
//     Kaimal wind, --accuracy-s long) at the default settings against the
//     same case at 10x tighter integration accuracy and at a 10x smaller
//     maximum step. A held pose has a dynamic PE at numerical noise, which
//     says nothing about accuracy; a loaded case does.
//  3. Memory: peak resident set size of a 1000 s wind-loaded run (the length
//     of a wind block) including its recording and run directory, measured in
//     a child process so that the other parts do not count (--memory-s,
//     0 skips it).
//
// Usage (from the repository root): build/bench/bench_runner [--model FILE]
//        [--hold-s S] [--accuracy-s S] [--memory-s S] [--repeat R]
// The RTF measurement is repeated R times (default 2) and the fastest run is
// reported with all values: the machine may be shared (the load average is
// printed).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/sim/case_spec.hpp"
#include "src/sim/run_case.hpp"
#include "src/sim/run_output.hpp"

#include "bench/machine.hpp"

namespace fs = std::filesystem;
using namespace boresight;

namespace {

using bench::cpuModel;
using bench::loadAverage;
using bench::seconds;

struct Timed {
    sim::CaseRun run;
    double commandWallS = 0;  // load + run + run directory
};

Timed runTimed(const fs::path& casePath, const fs::path& runDir) {
    const auto t0 = std::chrono::steady_clock::now();
    const sim::CaseSpec c = sim::loadCase(casePath.string());
    Timed t{sim::runCase(c), 0};
    sim::writeRunDirectory(runDir.string(), c, t.run.result, t.run.provenance);
    t.commandWallS = seconds(t0);
    if (!t.run.result.ok())
        throw std::runtime_error(casePath.string() + ": run " + sim::runStatusName(t.run.result.status) + ": " +
                                 t.run.result.error);
    return t;
}

std::string windCase(const std::string& model, double durationS, const std::string& integrator) {
    char text[1024];
    std::snprintf(text, sizeof text,
                  "name: bench-wind\nmodel: %s\ntype: tracking\npose: {azimuth_deg: 0, elevation_deg: 20}\n"
                  "duration_s: %.6g\nsettling_s: %.6g\nseed: 1\n%s"
                  "wind: {source: synthetic, speed_ms: 9, spectrum: kaimal, angle_of_attack_deg: 0}\n",
                  model.c_str(), durationS, std::min(20.0, 0.2 * durationS), integrator.c_str());
    return text;
}

double relDiff(double a, double ref) { return ref != 0 ? std::abs(a - ref) / std::abs(ref) : std::abs(a); }

}  // namespace

int main(int argc, char** argv) {
    std::string modelPath = "models/atlast50/atlast50.urdf";
    double holdS = 60, accuracyS = 120, memoryS = 1000;
    int repeat = 2;
    CLI::App app("Real-time factor, accuracy and memory of `boresight run` (docs/performance.md)");
    app.add_option("--model", modelPath, "Model file (default models/atlast50/atlast50.urdf)");
    app.add_option("--hold-s", holdS, "Simulated seconds of the hold case (default 60)");
    app.add_option("--accuracy-s", accuracyS, "Simulated seconds of the wind accuracy cases (default 120)");
    app.add_option("--memory-s", memoryS, "Simulated seconds of the memory case (default 1000)");
    app.add_option("--repeat", repeat, "Measurements of the hold case, the fastest reported (default 2)");
    CLI11_PARSE(app, argc, argv);
    repeat = std::max(1, repeat);
    try {
        if (!fs::exists(modelPath)) throw InputError(modelPath, "", "no such model file (run from the repository root "
                                                                    "or pass --model)");
        const std::string model = fs::absolute(modelPath).string();
        const fs::path dir = fs::temp_directory_path() / ("bench-runner-" + std::to_string(::getpid()));
        fs::create_directories(dir);
        std::printf("bench_runner: machine: %u cores (nproc %ld), CPU %s, load average %s\n",
                    std::thread::hardware_concurrency(), ::sysconf(_SC_NPROCESSORS_ONLN), cpuModel().c_str(),
                    loadAverage().c_str());

        // 1. Real-time factor of a held pose.
        if (holdS > 0) {
            char text[512];
            std::snprintf(text, sizeof text,
                          "name: bench-hold\nmodel: %s\ntype: tracking\npose: {azimuth_deg: 0, elevation_deg: 60}\n"
                          "duration_s: %.6g\nsettling_s: %.6g\n",
                          model.c_str(), holdS, std::min(10.0, 0.5 * holdS));
            writeFileAtomic(dir / "hold.yaml", text);
            double best = 0, bestCommand = 0;
            std::string all;
            long steps = 0, rejected = 0;
            std::string integrator;
            double dynX = 0, dynE = 0;
            for (int r = 0; r < repeat; ++r) {
                const Timed t = runTimed(dir / "hold.yaml", dir / "hold-run");
                const auto& res = t.run.result;
                const double rtf = res.simulatedS / res.wallS;
                char b[32];
                std::snprintf(b, sizeof b, "%s%.1f", r ? " " : "", rtf);
                all += b;
                if (rtf > best) {
                    best = rtf;
                    bestCommand = res.simulatedS / t.commandWallS;
                    steps = res.integratorSteps;
                    rejected = res.integratorRejected;
                }
                integrator = res.integratorDescription;
                dynX = units::radToArcsec(res.total.xel.dynamic);
                dynE = units::radToArcsec(res.total.el.dynamic);
            }
            std::printf("bench_runner: hold EL 60, %.0f s simulated, %s: real-time factor %.1f (integration; runs: "
                        "%s), %.1f for the whole command; %ld steps (%.0f per simulated s), %ld rejected; dynamic PE "
                        "XEL %.2e EL %.2e arcsec (numerical noise)\n",
                        holdS, integrator.c_str(), best, all.c_str(), bestCommand, steps, steps / holdS, rejected,
                        dynX, dynE);
            std::printf("bench_runner:   command: boresight run HOLD.yaml (pose {azimuth_deg: 0, elevation_deg: 60}, "
                        "duration_s: %.0f)\n",
                        holdS);
        }

        // 2. Accuracy against tighter integration.
        if (accuracyS > 0) {
            struct Variant {
                const char* name;
                const char* yaml;
            };
            const Variant variants[] = {{"default (rk3, accuracy 1e-4, max step = control period)", ""},
                                        {"accuracy 1e-5", "integrator: {method: rk3, accuracy: 1.0e-5}\n"},
                                        {"max step 0.5 ms (1/10 of the control period)",
                                         "integrator: {method: rk3, accuracy: 1.0e-4, max_step_s: 0.0005}\n"}};
            double refX = 0, refE = 0;
            for (const Variant& v : variants) {
                const fs::path cp = dir / "wind.yaml";
                writeFileAtomic(cp, windCase(model, accuracyS, v.yaml));
                const Timed t = runTimed(cp, dir / "wind-run");
                const auto& res = t.run.result;
                const double x = units::radToArcsec(res.total.xel.dynamic), e = units::radToArcsec(res.total.el.dynamic);
                const double cx = units::radToArcsec(res.control.xel.dynamic),
                             ce = units::radToArcsec(res.control.el.dynamic);
                if (&v == &variants[0]) refX = x, refE = e;
                std::printf("bench_runner: wind EL 20 9 m/s %.0f s, %-52s dynamic PE XEL %.5f EL %.5f arcsec "
                            "(control %.5f / %.5f); vs default %.3f %% / %.3f %%; RTF %.1f, %ld steps\n",
                            accuracyS, v.name, x, e, cx, ce, 100 * relDiff(refX, x), 100 * relDiff(refE, e),
                            res.simulatedS / res.wallS, res.integratorSteps);
            }
            std::printf("bench_runner:   command: boresight run WIND.yaml (cases/wind-el20-9ms.yaml with duration_s: "
                        "%.0f and the integrator: section above)\n",
                        accuracyS);
        }

        // 3. Peak memory of a 1000 s run, in a child process.
        if (memoryS > 0) {
            writeFileAtomic(dir / "memory.yaml", windCase(model, memoryS, ""));
            std::fflush(stdout);
            const pid_t pid = ::fork();
            if (pid < 0) throw std::runtime_error("fork failed");
            if (pid == 0) {
                try {
                    const Timed t = runTimed(dir / "memory.yaml", dir / "memory-run");
                    std::printf("bench_runner: wind EL 20 9 m/s %.0f s: RTF %.1f (integration), %.1f s wall for the "
                                "command; %ld samples recorded\n",
                                memoryS, t.run.result.simulatedS / t.run.result.wallS, t.commandWallS,
                                t.run.result.samples);
                    std::fflush(stdout);
                    std::_Exit(0);
                } catch (const std::exception& e) {
                    std::fprintf(stderr, "bench_runner: memory run failed: %s\n", e.what());
                    std::_Exit(1);
                }
            }
            int status = 0;
            struct rusage ru {};
            ::wait4(pid, &status, 0, &ru);
            if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("memory run failed");
            std::uintmax_t h5 = fs::file_size(dir / "memory-run" / "timeseries.h5");
            std::printf("bench_runner: wind EL 20 9 m/s %.0f s: peak resident memory %.1f MB; timeseries.h5 %.1f MB\n",
                        memoryS, ru.ru_maxrss / 1024.0, h5 / 1048576.0);
        }
        fs::remove_all(dir);
    } catch (const InputError& e) {
        std::cerr << "bench_runner: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "bench_runner: failed: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
