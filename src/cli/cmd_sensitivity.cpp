// boresight sensitivity: elasticities of a case's pointing error to model
// parameters, ranked, with a tornado chart.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>

#include "src/campaign/studies.hpp"
#include "src/campaign/wind_sensitivity.hpp"
#include "src/common/format.hpp"
#include "src/cli/common_options.hpp"
#include "src/cli/output_checks.hpp"
#include "src/cli/registry.hpp"
#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/number.hpp"
#include "src/sim/sensitivity.hpp"
#include "viz/sensitivity_plot.hpp"

namespace fs = std::filesystem;

namespace boresight::cli {
namespace {

struct SensitivityArgs {
    std::string casePath, out, step = "10%", solver = "modal";
    std::vector<std::string> params;
    DurationOption duration;
    int workers = 0;
    bool quiet = false, serial = false, prune = false;
    bool windSweep = false;
    std::string speeds, angles;
    std::optional<double> budgetElevation;
};

double parseStep(const std::string& text) {
    std::string t = text;
    const bool percent = !t.empty() && t.back() == '%';
    if (percent) t.pop_back();
    double v = 0;
    if (parseDecimal(t, v) != NumberText::Finite)
        throw InputError("", "--step", "expected a relative step such as 10% or 0.1, got '" + text + "'");
    return percent ? v / 100 : v;
}

void run(const SensitivityArgs& a) {
    const sim::CaseSpec c = sim::loadCase(a.casePath);
    sim::SensitivityOptions o;
    o.params = a.params;
    o.step = parseStep(a.step);
    if (!sim::parseSolverName(a.solver, o.solver))
        throw InputError("", "--solver", "must be nonlinear or modal, got '" + a.solver + "'");
    o.durationS = a.duration.get();
    checkOutputLocation(a.out, "--out", OutputKind::Folder);
    if (!a.windSweep && (!a.speeds.empty() || !a.angles.empty() || a.budgetElevation))
        throw InputError("", a.speeds.empty() ? (a.angles.empty() ? "--budget-elevation" : "--angles") : "--speeds",
                         "applies to --wind-sweep only");
    if (a.windSweep) {
        if (a.serial) throw InputError("", "--serial", "--wind-sweep runs as a campaign (no --serial)");
        campaign::WindSensitivityOptions w;
        if (!a.speeds.empty()) w.speedsMs = campaign::parseNumberList(a.speeds, "--speeds");
        if (!a.angles.empty()) w.anglesDeg = campaign::parseNumberList(a.angles, "--angles");
        if (a.budgetElevation) w.elevationDeg = *a.budgetElevation;
        campaign::StudyOptions so;
        so.outDir = a.out;
        so.workers = a.workers;
        so.quiet = a.quiet;
        so.prune = a.prune;
        const campaign::WindSensitivityStudyResult sr = campaign::runWindSensitivityStudy(c, o, w, so);
        if (!sr.result) {
            std::cerr << "boresight: interrupted; rerun the same command to finish (done runs are kept in "
                      << sr.campaignDir << ")\n";
            exitCode() = sr.exitCode;
            return;
        }
        fs::create_directories(a.out);
        const std::string md = campaign::windSensitivityMarkdown(*sr.result);
        writeFileAtomic(fs::path(a.out) / "sensitivity.json", campaign::windSensitivityJson(*sr.result).dump(2) + "\n");
        writeFileAtomic(fs::path(a.out) / "sensitivity.md", md);
        for (const campaign::WindSensitivitySpeed& sp : sr.result->speeds)
            viz::writeTornadoPlot(sp.channels,
                                  (fs::path(a.out) / ("sensitivity_" + formatShortest(sp.speedMs) + "ms")).string());
        std::cout << md << std::flush;
        return;
    }
    sim::SensitivityResult r;
    if (a.serial) {
        if (a.workers > 0 || a.prune) throw InputError("", "--serial", "runs in this process: no --workers, --prune");
        r = sim::calcSensitivity(c, o, [&](int k, int n, const std::string& what) {
            if (!a.quiet) std::cerr << "boresight: run " << k << "/" << n << ": " << what << "\n";
        });
    } else {
        campaign::StudyOptions so;
        so.outDir = a.out;
        so.workers = a.workers;
        so.quiet = a.quiet;
        so.prune = a.prune;
        const campaign::SensitivityStudyResult sr = campaign::runSensitivityStudy(c, o, so);
        if (!sr.result) {
            std::cerr << "boresight: interrupted; rerun the same command to finish (done runs are kept in "
                      << sr.campaignDir << ")\n";
            exitCode() = sr.exitCode;
            return;
        }
        r = *sr.result;
    }
    fs::create_directories(a.out);
    const std::string md = sim::sensitivityMarkdown(r);
    writeFileAtomic(fs::path(a.out) / "sensitivity.json", sim::sensitivityJson(r).dump(2) + "\n");
    writeFileAtomic(fs::path(a.out) / "sensitivity.md", md);
    viz::writeTornadoPlot(r, (fs::path(a.out) / "sensitivity").string());
    std::cout << md << std::flush;
}

CommandRegistrar reg(46, [](CLI::App& app) {
    auto args = std::make_shared<SensitivityArgs>();
    CLI::App* cmd = app.add_subcommand(
        "sensitivity",
        "Which parameter buys the most pointing: the case run as it is and with each --param scaled by 1 -+ --step "
        "(through the model's overrides, PATH*=FACTOR, or the case's control_overrides, KEYPATH*=FACTOR), the elasticity d ln(PE) / d ln(p) of the dynamic PE, "
        "control and residual (XEL, EL) by central difference, ranked. The 2N+1 runs are a campaign in OUT/campaign "
        "(worker processes in parallel; rerunning the same command resumes, skipping the done runs; --serial: in "
        "this process). Writes sensitivity.json, sensitivity.md and the tornado chart sensitivity.png to --out. "
        "docs/case-format.md, \"Sensitivities\".");
    cmd->add_option("CASE", args->casePath, "Case file (YAML)")->required();
    cmd->add_option("--param", args->params,
                    "Model parameter as an override path of a numeric attribute, e.g. 'bs:beam[leg_*]/section@iz' "
                    "(every element the path matches is scaled), or a number of the controller file as "
                    "control:KEYPATH, e.g. 'control:axes.el.position.kp' ('*' matches every key: "
                    "control:axes.*.velocity.kp); repeatable")
        ->required();
    cmd->add_option("--step", args->step, "Relative step, e.g. 10% (default) or 0.05");
    cmd->add_option("--solver", args->solver, "modal (default; tracking cases) or nonlinear");
    args->duration.addTo(*cmd);
    cmd->add_option("--out", args->out,
                    "Output folder (created): sensitivity.json, .md, .png and the campaign folder campaign/ "
                    "(database, sweep.yaml, one run directory per run)")
        ->required();
    cmd->add_option("--workers,--jobs", args->workers,
                    "Worker processes of the campaign (default: the cores this process may use)")
        ->check(CLI::PositiveNumber);
    cmd->add_flag("--serial", args->serial,
                  "Run the 2N+1 cases one after the other in this process, without a campaign folder (not "
                  "resumable)");
    cmd->add_flag("--prune", args->prune,
                  "Delete the runs in OUT/campaign of an earlier sensitivity of this case with other parameters or "
                  "settings (default: kept, unused; the runs this one shares with it are reused either way)");
    cmd->add_flag("--wind-sweep", args->windSweep,
                  "Sensitivity of the tracking-stability budget value instead of the case: CASE (tracking, with "
                  "wind) run at --budget-elevation over --speeds x --angles, as it is and with each parameter "
                  "scaled; per speed the elasticity of the mean (and worst) dynamic PE XEL+EL over the angles of "
                  "attack, as the budget table aggregates them");
    cmd->add_option("--speeds", args->speeds, "--wind-sweep: wind speeds, m/s (default 3.5,9,15: the budget speeds)");
    cmd->add_option("--angles", args->angles,
                    "--wind-sweep: angles of attack, deg (default 0,45,90,135,180, as boresight wind sweep)");
    cmd->add_option("--budget-elevation", args->budgetElevation, "--wind-sweep: elevation, deg (default 20)");
    cmd->add_flag("--quiet", args->quiet, "No progress lines");
    cmd->callback([args]() { run(*args); });
});

}  // namespace
}  // namespace boresight::cli
