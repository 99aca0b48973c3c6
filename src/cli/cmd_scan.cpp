// boresight scan preview: the commanded scan trajectory of a case, without
// simulating (pattern on the sky, axis profiles against the limits, CSV,
// summary). Definitions in docs/scans.md.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "src/cli/registry.hpp"
#include "src/cli/study_options.hpp"
#include "src/cli/output_checks.hpp"
#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/common/yaml_util.hpp"
#include "src/model/parser.hpp"
#include "src/scan/preview.hpp"
#include "src/scan/trajectory.hpp"
#include "src/sim/scan_case.hpp"
#include "viz/plot.hpp"
#include "viz/scan_plots.hpp"

namespace boresight::cli {
namespace {

namespace fs = std::filesystem;
using units::degToRad;
using units::radToDeg;

struct PreviewArgs {
    std::string casePath, outDir;
    double dt = 0.05;
    scan::AxisLimits limitsDeg = [] {
        scan::AxisLimits l = scan::makePlaceholderAxisLimits();
        for (double* v : {&l.azRate, &l.azAcc, &l.azJerk, &l.elRate, &l.elAcc, &l.elJerk, &l.elMin, &l.elMax})
            *v = radToDeg(*v);
        return l;
    }();
    bool allowInfeasible = false;
};

scan::AxisLimits toRadians(scan::AxisLimits l) {
    for (double* v : {&l.azRate, &l.azAcc, &l.azJerk, &l.elRate, &l.elAcc, &l.elJerk, &l.elMin, &l.elMax})
        *v = degToRad(*v);
    return l;
}

void run(const PreviewArgs& a, const std::map<std::string, bool>& given) {
    // Axis limits: the case's model if it names one, else placeholders; any
    // limit given on the command line wins.
    const YamlNode root = YamlNode::loadFile(a.casePath);
    scan::PreviewOptions o;
    o.dt = a.dt;
    o.allowInfeasible = a.allowInfeasible;
    scan::AxisLimits lim = toRadians(a.limitsDeg);
    if (auto m = root.find("model")) {
        fs::path p(m->asString());
        if (p.is_relative()) p = fs::path(a.casePath).parent_path() / p;
        const scan::AxisLimits fromModel = sim::axisLimitsFromModel(model::loadModel(p.lexically_normal().string()));
        auto pick = [&](const char* flag, double& dst, double value) {
            if (!given.at(flag)) dst = value;
        };
        pick("--az-rate", lim.azRate, fromModel.azRate);
        pick("--az-acc", lim.azAcc, fromModel.azAcc);
        pick("--az-jerk", lim.azJerk, fromModel.azJerk);
        pick("--el-rate", lim.elRate, fromModel.elRate);
        pick("--el-acc", lim.elAcc, fromModel.elAcc);
        pick("--el-jerk", lim.elJerk, fromModel.elJerk);
        pick("--el-min", lim.elMin, fromModel.elMin);
        pick("--el-max", lim.elMax, fromModel.elMax);
        o.limitsSource = "from the model " + p.lexically_normal().string() + " (command-line values win)";
    } else {
        o.limitsSource = "placeholders unless given on the command line (the case names no model)";
    }
    o.limits = lim;
    // The data in scan, the plots in viz, from one computed preview.
    const scan::ScanPreview preview = scan::calcScanPreview(a.casePath, o);
    scan::writeScanPreviewData(preview, a.outDir);
    viz::writeScanPreviewPlots(preview, a.outDir);
    std::cout << scan::describeScanPreview(preview, a.outDir);
}

CommandRegistrar reg(60, [](CLI::App& app) {
    CLI::App* scanCmd = app.add_subcommand("scan", "Scan trajectories (fast-scan patterns for the boresight).");
    scanCmd->require_subcommand(1);
    auto a = std::make_shared<PreviewArgs>();
    CLI::App* cmd = scanCmd->add_subcommand(
        "preview",
        "Preview the commanded scan of a case without simulating: reads `pose: {azimuth_deg, elevation_deg}` and "
        "the `scan:` section (other keys are ignored), builds the trajectory (time-scaled to the on-sky limits, "
        "ramped from rest), checks the axis limits and writes to --out: scan_sky.svg/png (pattern on the sky), "
        "scan_profiles.svg/png (axis and on-sky rate, acceleration and jerk with the limits), scan_trajectory.csv "
        "and scan_summary.md/json (peaks, time scale, duration, coverage, feasible elevations). A scan that "
        "exceeds an axis limit is refused (exit 2) unless --allow-infeasible. See docs/scans.md.");
    cmd->add_option("CASE", a->casePath, "Case file (YAML) with pose: and scan: sections")->required();
    cmd->add_option("--out", a->outDir, "Output folder (created if missing)")->required();
    cmd->add_option("--dt", a->dt, "Sample interval of the CSV and the plots, s (default 0.05)")
        ->check(CLI::PositiveNumber);
    // Axis limits: from the case's model when it names one; placeholders otherwise.
    cmd->add_option("--az-rate", a->limitsDeg.azRate, "Azimuth rate limit, deg/s (default: the case model's, else 4.5)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--az-acc", a->limitsDeg.azAcc, "Azimuth acceleration limit, deg/s^2 (default: the model's, else 2.0)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--az-jerk", a->limitsDeg.azJerk, "Azimuth jerk limit, deg/s^3 (default 0 = none)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--el-rate", a->limitsDeg.elRate, "Elevation rate limit, deg/s (default: the model's, else 3.0)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--el-acc", a->limitsDeg.elAcc, "Elevation acceleration limit, deg/s^2 (default: the model's, else 1.5)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--el-jerk", a->limitsDeg.elJerk, "Elevation jerk limit, deg/s^3 (default 0 = none)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--el-min", a->limitsDeg.elMin, "Lowest elevation the axis may reach, deg (default 0)")
        ->check(CLI::Range(-90.0, 90.0));
    cmd->add_option("--el-max", a->limitsDeg.elMax, "Highest elevation the axis may reach, deg (default 90)")
        ->check(CLI::Range(-90.0, 90.0));
    cmd->add_flag("--allow-infeasible", a->allowInfeasible,
                  "Write the preview even if an axis limit is exceeded (the summary lists the violations)");
    cmd->callback([a, cmd]() {
        std::map<std::string, bool> given;
        for (const char* f : {"--az-rate", "--az-acc", "--az-jerk", "--el-rate", "--el-acc", "--el-jerk", "--el-min",
                              "--el-max"})
            given[f] = cmd->count(f) > 0;
        run(*a, given);
    });

    struct SweepArgs {
        StudyArgs study;
        campaign::ScanSweepOptions scan;
        double duration = 0;
    };
    auto w = std::make_shared<SweepArgs>();
    CLI::App* sweep = scanCmd->add_subcommand(
        "sweep",
        "The Lissajous-daisy scan (the default pattern of docs/scans.md: 5 x 10 deg, 12 precessing repetitions, "
        "3 deg/s and 1 deg/s^2 on the sky) at each elevation, without and with feedforward, run as a campaign "
        "(local worker processes, resumable; docs/campaigns.md, 'Wind and scan sweeps'). Writes to --out: "
        "report.md with the decomposition table (total, control, residual x XEL, EL x elevation), the gain from "
        "feedforward, time plots at EL 20 (total, control and residual, XEL and EL); tables/*.md/.csv/.tex, "
        "results.csv and the campaign folder campaign/. An elevation at which the scan exceeds an axis limit is "
        "refused before anything runs, naming the highest feasible elevation.");
    addStudyOptions(*sweep, w->study, "20,30,45");
    sweep->add_option("--duration", w->duration, "Simulated seconds per case (default: the whole pattern, 362 s)")
        ->check(CLI::PositiveNumber);
    sweep->add_option("--settling", w->scan.settlingS,
                      "Seconds at the start left out of the statistics (default 7: the ramp-in lasts 6.6 s)")
        ->check(CLI::NonNegativeNumber);
    sweep->add_option("--azimuth", w->scan.azimuthDeg, "Azimuth of the scan centre, deg (default 0)");
    sweep->add_option("--plot-elevation", w->scan.plotElevationDeg,
                      "Time plots at the simulated elevation nearest this, deg (default 20)");
    sweep->callback([w, sweep]() {
        resolveStudyArgs(w->study);
        w->scan.elevationsDeg = campaign::parseNumberList(w->study.elevations, "--elevations");
        if (sweep->count("--duration")) {
            checkDurationOption(w->duration);
            w->scan.durationS = w->duration;
        }
        finishStudy(campaign::runScanSweep(w->study.options, w->scan), w->study.options.outDir);
    });
});

}  // namespace
}  // namespace boresight::cli
