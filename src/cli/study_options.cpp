#include "src/cli/study_options.hpp"

#include <cstdio>
#include <filesystem>

#include "src/cli/registry.hpp"
#include "src/cli/output_checks.hpp"

namespace boresight::cli {

void addStudyOptions(CLI::App& cmd, StudyArgs& a, const std::string& defaultElevations) {
    a.elevations = defaultElevations;
    cmd.add_option("MODEL", a.options.modelPath, "Telescope model (URDF with bs: extensions)")->required();
    cmd.add_option("--control", a.options.controlPath,
                   "Controller file (default: control.yaml next to the model)");
    cmd.add_option("--out", a.options.outDir,
                   "Output folder: report.md, results.csv, tables/, plots/ and the campaign folder campaign/ "
                   "(database, sweep.yaml, one run directory per case). Rerunning the same command resumes.")
        ->required();
    cmd.add_option("--elevations", a.elevations,
                   "Centre elevations, deg, comma-separated (default " + defaultElevations + ")");
    cmd.add_option("--workers", a.options.workers, "Worker processes (default: the cores this process may use)")
        ->check(CLI::PositiveNumber);
    cmd.add_flag("--quiet", a.options.quiet, "No line per finished case");
    cmd.add_flag("--prune", a.options.prune,
                 "If --out holds cases of an earlier sweep with other settings, delete them (default: refuse, "
                 "since they would be mixed into the tables)");
    cmd.add_flag("--margins", a.options.margins,
                 "Add the control-characteristics table (phase/gain margin and bandwidth per axis and elevation, "
                 "from the linearised model)");
    cmd.add_flag("--no-plots", a.noPlots, "Tables only, no plots (gnuplot not needed)");
    cmd.add_option("--solver", a.options.solver,
                   "Solver of every case: nonlinear (default) or modal (the linear modal model at each case's pose, "
                   "100-1000x faster; tracking cases only; docs/modal.md)");
}

void resolveStudyArgs(StudyArgs& a) {
    a.options.plots = !a.noPlots;
    checkOutputLocation(a.options.outDir, "--out", OutputKind::Folder);  // before any case runs
}

void finishStudy(const campaign::StudyResult& r, const std::string& outDir) {
    namespace fs = std::filesystem;
    if (r.exitCode == 130) {
        std::fprintf(stderr, "boresight: interrupted; rerun the same command to finish (done cases are kept)\n");
    } else {
        std::printf("report: %s\n", (fs::path(outDir) / "report.md").string().c_str());
        if (r.exitCode != 0)
            std::fprintf(stderr, "boresight: some cases failed (see the report's 'Failed cases' and `boresight campaign "
                                 "status %s --failed`); the tables cover the others\n",
                         (fs::path(outDir) / "campaign").string().c_str());
    }
    exitCode() = r.exitCode;
}

}  // namespace boresight::cli
