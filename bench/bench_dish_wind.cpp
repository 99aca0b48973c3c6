// Benchmark of dish wind loads at a superelement's output points: the 8 m
// superelement dish of tests/support/dish_model.hpp (12 modes, 32 surface
// output points) on its elevation structure, a 20 s tracking case at EL 45
// under 12 m/s of synthetic wind (the case of
// tests/sim/test_superelement_wind.cpp), nonlinear and modal, with the dish
// loaded at one point, at 4 x 8 rigid-dish panels and at the 32 output
// points. Prints the wall time, the real-time factor, the integrator steps
// and the cost of one force-element evaluation. Measures, never asserts.
//
// Usage (from the repository root): build/bench/bench_dish_wind [--repeat N] [--duration S] [--force-only]
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "bench/machine.hpp"
#include "src/model/builder.hpp"
#include "src/model/parser.hpp"
#include "src/sim/run_case.hpp"
#include "support/dish_model.hpp"
#include "wind/aero.hpp"

using namespace boresight;

namespace {

std::string modelText(const std::string& layout) {
    testing::DishModelOptions o = testing::servoDishOptions();
    std::ostringstream ss;
    ss.precision(17);
    ss << "  <bs:aero link=\"el_structure\" model=\"dish\" area=\"" << M_PI * 16 << "\" length=\"8\" " << layout
       << "><coefficients angle_deg=\"0 30 60 90 120 150 180\" cx=\"-1.45 -1.30 -0.85 0.10 0.75 1.10 1.20\" "
          "cn=\"0 0.25 0.45 0.35 0.30 0.20 0\" cm=\"0 0.06 0.12 0.05 -0.06 -0.05 0\"/></bs:aero>\n";
    o.extraXml = ss.str();
    return testing::dishModel(o);
}

void write(const std::filesystem::path& p, const std::string& text) {
    std::ofstream out(p);
    out << text;
}

/// Mean wall time (us) of one AeroForce::calcForce on a moving, deformed state.
double forceEvaluationUs(const std::string& layout) {
    const model::ModelSpec spec = model::loadModelSpecFromString(modelText(layout), "dish.urdf", ".");
    const auto sys = model::buildSystem(spec);
    SimTK::State s = sys->defaultState();
    sys->matter.getMobilizedBody(sys->linkBodies.at("el_structure")).setOneU(s, 0, 0.01);
    const model::SuperelementInfo& se = sys->superelements.at(0);
    for (std::size_t j = 0; j < se.modeBodies.size(); ++j)
        sys->matter.getMobilizedBody(se.modeBodies[j]).setOneQ(s, 0, 1e-4 * std::sin(j + 1.0));
    sys->system.realize(s, SimTK::Stage::Velocity);
    const wind::UniformWind wind(SimTK::Vec3(-12, 4, 1));
    wind::AeroInput in;
    in.wind = &wind;
    wind::AeroForce f(*sys, [&](const SimTK::State&) { return &in; });
    SimTK::Vector_<SimTK::SpatialVec> F(sys->matter.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    SimTK::Vector_<SimTK::Vec3> particles;
    SimTK::Vector mob(s.getNU(), 0.0);
    const int n = 20000;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < n; ++k) f.calcForce(s, F, particles, mob);
    return bench::seconds(t0) / n * 1e6;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app("dish wind loads at output points vs rigid-dish panels");
    int repeat = 2;
    double duration = 20;
    app.add_option("--repeat", repeat, "runs per variant (the best is printed)");
    app.add_option("--duration", duration, "simulated seconds");
    bool forceOnly = false;
    app.add_flag("--force-only", forceOnly, "only the force-element evaluations (for a profiler)");
    CLI11_PARSE(app, argc, argv);
    std::cout << "machine: " << bench::cpuModel() << ", load average " << bench::loadAverage() << "\n";
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "boresight-bench-dish-wind";
    std::filesystem::create_directories(dir);
    write(dir / "control.yaml", testing::kDishControl);
    const struct {
        const char* name;
        const char* layout;
    } variants[] = {{"one point", ""}, {"4 x 8 rigid panels", "rings=\"4\" sectors=\"8\""},
                    {"32 output points", "superelement=\"bus\" outputs=\"m1_*\""}};
    if (!forceOnly)
        std::cout << "| loads | force element us/eval | solver | wall s (best of " << repeat
                  << ") | RTF | integrator steps | PE xel / el dynamic arcsec |\n|---|---|---|---|---|---|---|\n";
    for (const auto& v : variants) {
        write(dir / "dish.urdf", modelText(v.layout));
        const double us = forceEvaluationUs(v.layout);
        if (forceOnly) {
            std::cout << v.name << ": " << us << " us per force evaluation\n";
            continue;
        }
        for (const char* solver : {"nonlinear", "modal"}) {
            std::ostringstream c;
            c << "name: bench-dish-wind\nmodel: dish.urdf\ntype: tracking\npose: {azimuth_deg: 0, elevation_deg: 45}\n"
              << "duration_s: " << duration << "\nsettling_s: 6\nseed: 5\nsolver: " << solver
              << "\nmodal: {cutoff_hz: 1000}\noutput: {frames_hz: 0}\n"
              << "wind: {source: synthetic, speed_ms: 12, angle_of_attack_deg: 40, ramp_s: 3}\n";
            write(dir / "case.yaml", c.str());
            double best = 1e300;
            sim::RunResult last;
            for (int r = 0; r < repeat; ++r) {
                const sim::CaseSpec cs = sim::loadCase((dir / "case.yaml").string());
                const auto t0 = std::chrono::steady_clock::now();
                sim::CaseRun run = sim::runCase(cs);
                best = std::min(best, bench::seconds(t0));
                last = std::move(run.result);
            }
            std::cout << "| " << v.name << " | " << us << " | " << solver << " | " << best << " | "
                      << duration / best << " | " << last.integratorSteps << " | "
                      << last.total.xel.dynamic * 206264.806 << " / " << last.total.el.dynamic * 206264.806 << " |\n";
        }
    }
    std::filesystem::remove_all(dir);
    return 0;
}
