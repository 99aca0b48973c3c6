// boresight tour: the main job. A few-minute guided tour of the whole analysis
// on a model (by default the bundled 50 m reference model); the steps are
// campaign::runTour (src/campaign/tour.hpp).
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "src/campaign/tour.hpp"
#include "src/cli/common_options.hpp"
#include "src/cli/progress.hpp"
#include "src/cli/registry.hpp"

namespace boresight::cli {
namespace {

struct TourArgs {
    ModelOptions model;
    std::string out = "tour";
    std::string control;       // "" = control.yaml next to the model
    std::string asBuiltControl;  // "" = control-asbuilt.yaml beside it if present; "none" = no as-built scan
    double windSpeed = 9.0;
    double windDuration = 120.0;
    double sweepDuration = 30.0;
    bool noRender = false;
};

/// A progress bar per simulated case on a terminal.
class ProgressMonitor : public campaign::TourMonitor {
public:
    void caseStarted(const std::string& name) override { progress_.emplace("  " + name, false); }
    void caseProgress(double simT, double total, double wall) override {
        char detail[96];
        std::snprintf(detail, sizeof detail, "t=%.0f/%.0f s RTF %.1f", simT, total, wall > 0 ? simT / wall : 0.0);
        const double rtf = wall > 0 ? simT / wall : 0;
        progress_->update(simT / total, detail, rtf > 0 ? (total - simT) / rtf : -1);
    }
    void caseFinished() override {
        if (progress_ && progress_->live()) progress_->finish("");
        progress_.reset();
    }

private:
    std::optional<Progress> progress_;
};

void run(const TourArgs& a) {
    campaign::TourOptions o;
    o.spec = a.model.load();
    o.modelPath = a.model.path;
    o.controlPath = a.control;
    o.asBuiltControlPath = a.asBuiltControl;
    o.outDir = a.out;
    o.windSpeedMs = a.windSpeed;
    o.windDurationS = a.windDuration;
    o.sweepDurationS = a.sweepDuration;
    o.render = !a.noRender;
    ProgressMonitor monitor;
    o.monitor = &monitor;
    const campaign::TourResult r = campaign::runTour(o);
    if (r.exitCode == 130) {
        std::cerr << "boresight: tour interrupted during the " << r.interruptedStep
                  << " step; rerun the same command to finish\n";
        exitCode() = 130;
    }
}

CommandRegistrar reg(10, [](CLI::App& app) {
    auto args = std::make_shared<TourArgs>();
    CLI::App* cmd = app.add_subcommand(
        "tour",
        "The main job: a guided tour of the analysis on a model (the README's first command runs it on the bundled "
        "50 m reference model). Writes every output and a README.md explaining them into --out.");
    args->model.addTo(*cmd);
    cmd->add_option("--out", args->out, "Output folder (default: tour)");
    cmd->add_option("--control", args->control, "Controller file (default: control.yaml next to the model)");
    cmd->add_option("--asbuilt-control", args->asBuiltControl,
                    "Controller file of a third scan run, the mount as built, feedforward on (default: "
                    "control-asbuilt.yaml beside the controller file, when it exists; 'none' for no such run)");
    cmd->add_option("--wind-speed", args->windSpeed, "RMS wind speed of the tracking case, m/s (default 9)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--wind-duration", args->windDuration, "Simulated length of the wind case, s (default 120)")
        ->check(CLI::Range(30.0, 1e5));
    cmd->add_option("--sweep-duration", args->sweepDuration,
                    "Simulated length of each case of the wind sweep, s (default 30)")
        ->check(CLI::PositiveNumber);
    cmd->add_flag("--no-render", args->noRender, "Skip the animation (machines without EGL/OpenGL)");
    cmd->callback([args]() { run(*args); });
});

}  // namespace
}  // namespace boresight::cli
