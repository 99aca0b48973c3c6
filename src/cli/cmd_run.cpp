// boresight run: one case file -> one run directory.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "controllers/control_config.hpp"
#include "src/cli/progress.hpp"
#include "src/cli/registry.hpp"
#include "src/cli/common_options.hpp"
#include "src/cli/output_checks.hpp"
#include "src/sim/run_case.hpp"
#include "src/common/error.hpp"
#include "src/common/format.hpp"
#include "src/common/units.hpp"
#include "src/sim/run_output.hpp"
#include "viz/run_plots.hpp"

namespace fs = std::filesystem;

namespace boresight::cli {
namespace {

struct RunArgs {
    std::string casePath, out;
    DurationOption duration;
    std::string solver;
    bool quiet = false;
};

void run(const RunArgs& a) {
    const sim::CaseSpec c = sim::loadCase(a.casePath);
    sim::PrepareOptions po;
    if (!a.solver.empty()) {
        sim::Solver sv;
        if (!sim::parseSolverName(a.solver, sv))
            throw InputError("", "--solver", "must be nonlinear or modal, got '" + a.solver + "'");
        po.solver = sv;
    }
    const std::string out = a.out.empty() ? (fs::path("runs") / c.name).string() : a.out;
    sim::checkRunDirectory(out, a.out.empty() ? "run directory" : "--out");
    po.durationS = a.duration.get();
    prepareRunOutput(out, a.out.empty() ? "run directory" : "--out");  // writable, room, leftovers of killed runs
    Progress progress(c.name, a.quiet);
    const sim::CaseRun r = sim::runCase(c, [&](double t, double total, double wall) {
        char detail[128];
        std::snprintf(detail, sizeof detail, "t=%.1f/%.1f s RTF %.1f", t, total, wall > 0 ? t / wall : 0.0);
        const double rtf = wall > 0 ? t / wall : 0;
        progress.update(t / total, detail, rtf > 0 ? (total - t) / rtf : -1);
    }, po);
    const std::string dir = sim::writeRunDirectory(out, r.prepared.spec, r.result, r.provenance);
    const auto& res = r.result;
    // The spectra plot beside the data (psd.csv, /psd): a failure to draw it
    // (no gnuplot) does not fail the run.
    if (!res.spectra.empty()) {
        try {
            viz::writeSpectraPlot(res, c.name + ": pointing error spectra over " + formatShortest(res.statsStart) +
                                           "-" + formatShortest(res.statsEnd) + " s",
                                  (fs::path(dir) / "psd").string());
        } catch (const std::exception& e) {
            std::cerr << "boresight: warning: psd.png not written: " << e.what() << "\n";
        }
    }
    char line[512];
    std::snprintf(line, sizeof line,
                  "%s: %s, %.1f s simulated in %.1f s (RTF %.1f); dynamic PE XEL %.4f EL %.4f arcsec "
                  "(control %.4f / %.4f, residual %.4f / %.4f) -> %s",
                  c.name.c_str(), sim::runStatusName(res.status), res.simulatedS, res.wallS,
                  res.wallS > 0 ? res.simulatedS / res.wallS : 0.0, units::radToArcsec(res.total.xel.dynamic),
                  units::radToArcsec(res.total.el.dynamic), units::radToArcsec(res.control.xel.dynamic),
                  units::radToArcsec(res.control.el.dynamic), units::radToArcsec(res.residual.xel.dynamic),
                  units::radToArcsec(res.residual.el.dynamic), dir.c_str());
    progress.finish(line);
    for (const auto& w : res.warnings) std::cerr << "boresight: warning: " << w << "\n";
    if (!res.ok()) {
        std::cerr << "boresight: " << res.error << " (partial time series kept in " << dir << ")\n";
        exitCode() = kExitRunFailure;
    }
}

struct ExportArgs {
    std::string runDir, out = "-";
};

CommandRegistrar reg(40, [](CLI::App& app) {
    auto args = std::make_shared<RunArgs>();
    CLI::App* cmd = app.add_subcommand(
        "run",
        "Run one case: static equilibrium at the commanded pose, then the structure integrated with the servo loops "
        "in the loop (and wind/scan excitation), writing summary.json, timeseries.h5, case.resolved.yaml and the "
        "pointing-error spectra (psd.csv, psd.png: Welch PSD and cumulative RMS, modes marked) to the run directory. "
        "Case format and outputs: docs/case-format.md.");
    cmd->add_option("CASE", args->casePath, "Case file (YAML)")->required();
    cmd->add_option("--out", args->out, "Run directory (default: runs/<case name>); replaced when the run completes");
    args->duration.addTo(*cmd);
    cmd->add_option("--solver", args->solver,
                    "Override the case's solver: nonlinear (the multibody model in time) or modal (the linear modal "
                    "model at the case's pose, tracking cases only; docs/modal.md)");
    cmd->add_flag("--quiet", args->quiet, "No progress bar; only the final line");
    cmd->callback([args]() { run(*args); });

    auto ex = std::make_shared<ExportArgs>();
    CLI::App* exp = app.add_subcommand("export-csv", "Export the recorded signals of a run (timeseries.h5) as CSV, "
                                                     "one column per signal, SI units (rad, rad/s, N m, s).");
    exp->add_option("RUN_DIR", ex->runDir, "Run directory (or a timeseries.h5 file)")->required();
    exp->add_option("--out", ex->out, "CSV file to write ('-' = stdout, the default)");
    exp->callback([ex]() {
        fs::path p(ex->runDir);
        if (fs::is_directory(p)) p /= "timeseries.h5";
        if (!fs::exists(p)) throw InputError(p.string(), "", "no such file");
        const std::string csv = sim::timeseriesToCsv(p.string());
        if (ex->out == "-") std::cout << csv;
        else writeOutput(ex->out, csv);
    });
});

}  // namespace
}  // namespace boresight::cli
