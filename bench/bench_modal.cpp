// Benchmark of the modal fast path (src/linear/modal_plant, discrete_modal)
// on the reference model. Measures, never asserts:
//
//  1. The one-off cost: static equilibrium + finite-difference linearisation
//     + linearised optics (linearizePlant), the modal reduction
//     (reduceModal) and the per-mode discretisation (discretizeModal).
//  2. The stepper alone (no controller, no wind model, no recording): wall
//     time per simulated second at the controller rate of the model's
//     control file, with inputs precomputed (both drive torques and every
//     wind-load station of the model's bs:aero elements, 6 inputs each).
//  3. What the reduction keeps and drops: modes, truncated modes, the
//     damping coupling left out (diagonal modal damping).
//  4. The modal solver on a case file (default cases/wind-el20-9ms.yaml,
//     `boresight run --solver modal` without writing the run directory):
//     the one-off linearisation, and the real-time factor of the run
//     excluding it (controllers, wind loads, recording, statistics); and the
//     nonlinear solver on the same case for --nonlinear-s simulated seconds
//     (0 skips it), for the ratio on the same machine.
//
// Usage (from the repository root): build/bench/bench_modal [--model FILE]
//        [--control FILE] [--elevation-deg EL] [--cutoff-hz F] [--sim-s S]
//        [--repeat R] [--case FILE] [--nonlinear-s S]
// The stepping is repeated R times (default 3) and the fastest is reported.
#include <CLI/CLI.hpp>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "controllers/control_config.hpp"
#include "src/common/units.hpp"
#include "src/linear/discrete_modal.hpp"
#include "src/linear/modal_plant.hpp"
#include "src/model/builder.hpp"
#include "src/model/parser.hpp"
#include "src/sim/run_case.hpp"

#include "bench/machine.hpp"

using namespace boresight;

namespace {

using bench::cpuModel;
using bench::loadAverage;
using bench::seconds;

/// Wind-load stations: the reference point of every link aero element, and
/// every node of every member (beam) element.
std::vector<linear::StationLoad> windStations(const model::BuiltSystem& sys) {
    std::vector<linear::StationLoad> loads;
    for (const model::AeroSpec& a : sys.spec().aero) {
        if (!a.beam.empty()) {
            for (const auto& layout : sys.beams)
                if (layout.beam == a.beam)
                    for (std::size_t k = 0; k < layout.nodes.size(); ++k)
                        loads.push_back({a.beam + "/node" + std::to_string(k), layout.nodes[k].body,
                                         layout.nodes[k].station});
        } else if (!a.link.empty()) {
            loads.push_back({a.link + "/aero", sys.linkBodies.at(a.link), a.X_LA.p()});
        }
    }
    return loads;
}

/// CPU seconds of this process (less sensitive than wall time to a shared machine).
double cpuSeconds() {
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Benchmark of the modal fast path"};
    std::string modelPath = std::string(BORESIGHT_SOURCE_DIR) + "/models/atlast50/atlast50.urdf";
    std::string controlPath = std::string(BORESIGHT_SOURCE_DIR) + "/models/atlast50/control.yaml";
    double elevationDeg = 20, cutoffHz = 40, simS = 1000;
    int repeat = 3;
    std::string casePath = std::string(BORESIGHT_SOURCE_DIR) + "/cases/wind-el20-9ms.yaml";
    double nonlinearS = 30;
    app.add_option("--model", modelPath, "model file");
    app.add_option("--control", controlPath, "control file (sample rate)");
    app.add_option("--elevation-deg", elevationDeg, "pose elevation");
    app.add_option("--cutoff-hz", cutoffHz, "modal cut-off");
    app.add_option("--sim-s", simS, "simulated seconds per stepping run");
    app.add_option("--repeat", repeat, "stepping runs (fastest reported)");
    app.add_option("--case", casePath, "case file for the modal solver (part 4)");
    app.add_option("--nonlinear-s", nonlinearS, "simulated seconds of the nonlinear run of the case (0: skip)");
    CLI11_PARSE(app, argc, argv);

    std::printf("machine: %s, load average %s\n", cpuModel().c_str(), loadAverage().c_str());
    std::printf("model: %s, EL %.1f deg, cut-off %.1f Hz\n", modelPath.c_str(), elevationDeg, cutoffHz);
    const control::ControlConfig control = control::loadControlConfig(controlPath);
    const double T = control.samplePeriod();

    auto t0 = std::chrono::steady_clock::now();
    const model::ModelSpec spec = model::loadModelSpec(modelPath);
    auto sys = model::buildSystem(spec);
    const double buildS = seconds(t0);

    linear::PlantRequest request;
    request.pose = {0.0, units::degToRad(elevationDeg)};
    request.loads = windStations(*sys);
    t0 = std::chrono::steady_clock::now();
    const linear::LinearPlant lp = linear::linearizePlant(*sys, request);
    const double linearizeS = seconds(t0);
    linear::ModalReductionOptions opt;
    opt.cutoffHz = cutoffHz;
    t0 = std::chrono::steady_clock::now();
    const linear::ModalPlant modal = linear::reduceModal(lp.plant, opt);
    const double reduceS = seconds(t0);
    t0 = std::chrono::steady_clock::now();
    const linear::DiscreteModalModel discrete = linear::discretizeModal(modal, T);
    const double discretizeS = seconds(t0);

    int rigid = 0;
    for (bool r : modal.rigidBody) rigid += r;
    std::printf("plant: %d dofs, %d inputs (%zu wind stations), %d outputs\n", lp.plant.dofs(),
                lp.plant.numInputs(), request.loads.size(), lp.plant.numOutputs());
    std::printf("modes: %d kept (%d rigid-body), %d truncated; highest mode %.1f Hz\n", modal.numModes(), rigid,
                modal.truncatedModes, modal.allFrequenciesHz(modal.allFrequenciesHz.size() - 1));
    std::printf("kept frequencies (Hz):");
    for (int i = 0; i < modal.numModes(); ++i) std::printf(" %.3g", modal.allFrequenciesHz(i));
    std::printf("\n");
    std::printf("dropped damping coupling: max |d_ij|/sqrt(d_ii d_jj) = %.3g, max eigenvalue shift %.3g; "
                "stiffness asymmetry %.2g\n",
                modal.maxDampingCoupling, modal.maxEigenvalueShift, modal.stiffnessAsymmetry);
    std::printf("one-off: build %.3f s, linearise %.3f s, reduce %.3f s, discretise %.4f s\n", buildS, linearizeS,
                reduceS, discretizeS);

    // Inputs precomputed for one simulated second, cycled.
    const int perSecond = static_cast<int>(std::lround(1.0 / T));
    std::vector<Eigen::VectorXd> inputs;
    for (int k = 0; k < perSecond; ++k) {
        Eigen::VectorXd u(discrete.numInputs());
        for (int j = 0; j < u.size(); ++j) u(j) = std::sin(0.013 * k * (j + 1)) * (j < 2 ? 1e3 : 1e2);
        inputs.push_back(u);
    }
    const long steps = static_cast<long>(std::lround(simS / T));
    double best = std::numeric_limits<double>::infinity(), bestCpu = best, checksum = 0;
    for (int r = 0; r < repeat; ++r) {
        linear::ModalStepper stepper(discrete);
        t0 = std::chrono::steady_clock::now();
        const double c0 = cpuSeconds();
        for (long k = 0; k < steps; ++k) checksum += stepper.step(inputs[k % perSecond])(0);
        bestCpu = std::min(bestCpu, cpuSeconds() - c0);
        best = std::min(best, seconds(t0));
    }
    const double perSimS = best / simS;
    std::printf("stepper: %.0f Hz, %ld steps in %.4f s: %.3g s wall per simulated s (%.3g us per step), "
                "real-time factor %.0f (checksum %.6g)\n",
                1.0 / T, steps, best, perSimS, 1e6 * best / steps, 1.0 / perSimS, checksum);
    std::printf("stepper CPU time: %.4f s (%.3g us per step), real-time factor on CPU time %.0f\n", bestCpu,
                1e6 * bestCpu / steps, simS / bestCpu);

    // 4. The modal solver on a case.
    const sim::CaseSpec c = sim::loadCase(casePath);
    double bestRtf = 0, bestCpuRtf = 0, linS = 0, simulated = 0;
    for (int r = 0; r < repeat; ++r) {
        sim::PrepareOptions po;
        po.solver = sim::Solver::Modal;
        const sim::PreparedCase pc = sim::prepareCase(c, po);
        const double c0 = cpuSeconds();
        const sim::RunResult res = sim::simulate(pc);
        const double cpu = cpuSeconds() - c0;
        if (!res.ok()) {
            std::printf("modal run failed: %s\n", res.error.c_str());
            return 1;
        }
        simulated = res.simulatedS;
        const double rtf = res.simulatedS / (res.wallS - res.modal.linearizeS);
        if (rtf > bestRtf) {
            bestRtf = rtf;
            linS = res.modal.linearizeS;
        }
        bestCpuRtf = std::max(bestCpuRtf, res.simulatedS / (cpu - res.modal.linearizeS));
    }
    std::printf("modal solver on %s: %.0f s simulated; linearisation (equilibrium, M/D/K, aero damping, reduction, "
                "discretisation) %.3f s; real-time factor excluding it %.0f (on CPU time %.0f)\n",
                casePath.c_str(), simulated, linS, bestRtf, bestCpuRtf);
    if (nonlinearS > 0) {
        sim::PrepareOptions po;
        po.solver = sim::Solver::Nonlinear;
        po.durationS = nonlinearS;
        const sim::PreparedCase pc = sim::prepareCase(c, po);
        const sim::RunResult res = sim::simulate(pc);
        std::printf("nonlinear solver on the same case: %.0f s simulated in %.2f s, real-time factor %.1f; modal / "
                    "nonlinear %.0fx\n",
                    res.simulatedS, res.wallS, res.simulatedS / res.wallS, bestRtf / (res.simulatedS / res.wallS));
    }
    std::printf("command: build/bench/bench_modal --model %s --control %s --elevation-deg %g --cutoff-hz %g "
                "--sim-s %g --repeat %d --case %s --nonlinear-s %g\n",
                modelPath.c_str(), controlPath.c_str(), elevationDeg, cutoffHz, simS, repeat, casePath.c_str(),
                nonlinearS);
    return 0;
}
