// Benchmark of the inline Craig-Bampton reduction of <bs:superelement>:
// a flat steel beam grid (grillage) of NX x NY nodes (default 40 x 50 = 2000
// nodes, 12000 DOF, 3910 elements) held at one interface node (the grid
// centre), reduced to --modes internal modes (default 20 and 40). Measures the
// mesh assembly + reduction time (sparse LDLT for the constraint modes,
// Spectra shift-invert Lanczos for the fixed-interface modes) and the
// realisation as mode bodies. Measures, never asserts.
//
// Usage (from the repository root): build/bench/bench_superelement [--nx N] [--ny N] [--modes M,...]
#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <string>
#include <vector>

#include "src/model/craig_bampton.hpp"

#include "bench/machine.hpp"

using namespace boresight;

namespace {

model::SuperelementSpec grid(int nx, int ny, int modes) {
    model::SuperelementSpec se;
    se.name = "grid";
    se.modeCount = modes;
    const double pitch = 1.0;  // m between nodes
    auto name = [&](int i, int j) { return "n" + std::to_string(i) + "_" + std::to_string(j); };
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) se.nodes.push_back({name(i, j), SimTK::Vec3(i * pitch, j * pitch, 0), 0});
    se.interfaceNode = name(nx / 2, ny / 2);
    auto beam = [&](const std::string& a, const std::string& b) {
        model::SeBeamSpec e;
        e.name = a + "-" + b;
        e.from = a;
        e.to = b;
        e.section.area = 4e-3;
        e.section.iy = 2e-5;
        e.section.iz = 1e-5;
        e.section.j = 1e-5;
        e.material.young = 2.1e11;
        e.material.shear = 8.1e10;
        e.material.density = 7850;
        se.beams.push_back(e);
    };
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) {
            if (i + 1 < nx) beam(name(i, j), name(i + 1, j));
            if (j + 1 < ny) beam(name(i, j), name(i, j + 1));
        }
    return se;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Craig-Bampton reduction time of an inline beam grid"};
    int nx = 40, ny = 50;
    std::vector<int> modes{20, 40};
    app.add_option("--nx", nx, "nodes along x");
    app.add_option("--ny", ny, "nodes along y");
    app.add_option("--modes", modes, "internal mode counts")->delimiter(',');
    CLI11_PARSE(app, argc, argv);

    std::cout << "machine: " << bench::cpuModel() << ", load " << bench::loadAverage() << "\n";
    for (int m : modes) {
        const model::SuperelementSpec se = grid(nx, ny, m);
        const auto t0 = std::chrono::steady_clock::now();
        const model::ReducedSuperelement r = model::reduceInline(se, "bench");
        const double tReduce = bench::seconds(t0);
        const auto t1 = std::chrono::steady_clock::now();
        const model::SuperelementRealisation real =
            model::realiseSuperelement(r, 0.01, "bench", "grid");
        const double tRealise = bench::seconds(t1);
        std::cout << "grid " << nx << " x " << ny << " = " << r.feNodes << " nodes, " << r.feDofs << " DOF, "
                  << se.beams.size() << " elements, " << m << " modes (" << real.frequenciesHz(0) << " .. "
                  << real.frequenciesHz(m - 1) << " Hz): reduction " << tReduce << " s, realisation " << tRealise
                  << " s\n";
    }
    return 0;
}
