// Benchmark of the coherent wind field (wind/coherent_field.hpp): Veers
// generation of u, v, w at P points (a lateral x height grid in the plane
// normal to the wind, 5 m apart) for --duration s at --rate Hz (default 200
// points, 1000 s at 20 Hz, the issue-14 figure), and the cost of sampling
// the convected grid field (CoherentWind) at load points. Measures, never asserts.
//
// Usage (from the repository root): build/bench/bench_wind_field [--points N,...] [--duration S] [--rate HZ]
#include <CLI/CLI.hpp>

#include <chrono>
#include <ctime>
#include <cmath>
#include <iostream>
#include <vector>

#include "wind/coherent_field.hpp"

#include "bench/machine.hpp"

using namespace boresight;

int main(int argc, char** argv) {
    CLI::App app{"Coherent wind field generation time"};
    std::vector<int> counts{50, 100, 200};
    double duration = 1000, rate = 20, spacing = 5;
    app.add_option("--points", counts, "point counts (each a grid of about sqrt(N) x sqrt(N))")->delimiter(',');
    app.add_option("--duration", duration, "series length, s");
    app.add_option("--rate", rate, "sampling rate, Hz");
    app.add_option("--spacing", spacing, "point spacing, m");
    CLI11_PARSE(app, argc, argv);

    std::cout << "machine: " << bench::cpuModel() << ", load " << bench::loadAverage() << "\n";
    wind::CoherentOptions o;
    o.synth.speedMs = 12;
    o.synth.durationS = duration;
    o.synth.rateHz = rate;
    o.synth.heightM = 10;
    o.synth.lengthLaw = wind::LengthScaleLaw::En1991;
    for (int n : counts) {
        const int cols = static_cast<int>(std::ceil(std::sqrt(double(n))));
        std::vector<std::array<double, 2>> pts;
        for (int i = 0; static_cast<int>(pts.size()) < n; ++i) pts.push_back({(i % cols) * spacing, 2 + (i / cols) * spacing});
        const auto t0 = std::chrono::steady_clock::now();
        const std::clock_t c0 = std::clock();
        const wind::CoherentSeries s = wind::synthesizeCoherent(o, pts);
        const double t = bench::seconds(t0), cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
        std::cout << n << " points (" << cols << " columns, " << spacing << " m apart), " << duration << " s at " << rate
                  << " Hz (" << s.samples << " samples, FFT " << s.fftLength << "): generation " << t
                  << " s wall, " << cpu << " s CPU; no factorisation above " << s.independentAboveHz[0] << " Hz\n";
    }
    // The grid field of a case (defaults: 9 x 8 nodes every 10 m) and its sampling at 100 load points.
    wind::CoherentWindSettings ws;
    const auto t1 = std::chrono::steady_clock::now();
    wind::CoherentWind field(o, ws);
    const double tBuild = bench::seconds(t1);
    std::vector<SimTK::Vec3> loads;
    for (int i = 0; i < 100; ++i) loads.push_back(SimTK::Vec3(0.3 * i - 15, 0.5 * i - 25, 5 + 0.5 * i));
    auto sampler = field.makeSampler(loads);
    std::vector<SimTK::Vec3> out(loads.size());
    const int steps = 200000;
    const auto t2 = std::chrono::steady_clock::now();
    double sink = 0;
    for (int k = 0; k < steps; ++k) {
        sampler->sample(10.0 + k * 1e-3, out.data());
        sink += out[k % 100][0];
    }
    const double tSample = bench::seconds(t2);
    std::cout << "CoherentWind default grid " << field.gridColumns() << " x " << field.gridRows() << ": build "
              << tBuild << " s; sampling 100 points: " << 1e9 * tSample / steps / 100 << " ns per point (checksum "
              << sink << ")\n";
    return 0;
}
