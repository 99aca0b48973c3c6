// Control analysis commands: bode, margins, linearize, tune.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "controllers/control_config.hpp"
#include "src/cli/common_options.hpp"
#include "src/cli/registry.hpp"
#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/linear/loop_analysis.hpp"
#include "src/linear/tune.hpp"
#include "src/linear/loop_report.hpp"
#include "viz/bode_plot.hpp"

namespace fs = std::filesystem;

namespace boresight::cli {
namespace {

struct ControlArgs {
    ModelOptions model;
    std::string control;  // "" = control.yaml next to the model
    control::ControlConfig load() const {
        return control::loadControlConfig(control.empty() ? control::defaultControlPath(model.path) : control);
    }
    void addTo(CLI::App& app) {
        model.addTo(app);
        app.add_option("--control", control, "Controller file (default: control.yaml next to the model)");
    }
};

// --- bode ---------------------------------------------------------------------
struct BodeArgs {
    ControlArgs ctl;
    std::string axis = "az", out;
    double elevation = 60, azimuth = 0;
};

void runBode(const BodeArgs& a) {
    model::ModelSpec spec = a.ctl.model.load();
    control::ControlConfig control = a.ctl.load();
    auto sys = model::buildSystem(spec);
    linear::LoopAnalysis an = linear::analyzeAxisLoop(
        *sys, control, {units::degToRad(a.azimuth), units::degToRad(a.elevation)}, a.axis);
    fs::path dir(a.out);
    fs::create_directories(dir);
    nlohmann::json m = linear::marginsJson(an, a.elevation);
    m["model"] = spec.file;
    m["control"] = control.file;
    m["sample_rate_hz"] = control.sampleRateHz;
    writeFileAtomic(dir / "margins.json", m.dump(2) + "\n");
    writeFileAtomic(dir / "open_loop.csv", linear::csvResponse(an.frequencyHz, an.openLoop));
    writeFileAtomic(dir / "closed_loop.csv", linear::csvResponse(an.frequencyHz, an.closedLoop));
    viz::writeBodePlot(an, a.elevation, (dir / "bode").string());
    std::printf("%s EL %.0f deg: phase margin %.2f deg at %.3f Hz, gain margin %.2f dB at %.3f Hz, bandwidth %.3f Hz\n"
                "wrote %s/{margins.json, open_loop.csv, closed_loop.csv, bode.svg, bode.png, bode.gp, bode.dat}\n",
                a.axis.c_str(), a.elevation, an.margins.phaseMarginDeg, an.margins.gainCrossoverHz,
                an.margins.gainMarginDb, an.margins.phaseCrossoverHz, an.bandwidthHz, dir.string().c_str());
}

// --- margins ------------------------------------------------------------------
struct MarginsArgs {
    ControlArgs ctl;
    std::string json;
    std::vector<double> elevations = {20, 60, 90};
};

void runMargins(const MarginsArgs& a) {
    model::ModelSpec spec = a.ctl.model.load();
    control::ControlConfig control = a.ctl.load();
    auto sys = model::buildSystem(spec);
    linear::LoopAnalysisOptions lo;
    lo.points = 10;
    const linear::MarginsTable t = linear::calcMarginsTable(*sys, control, a.elevations, 0.0, lo);
    std::cout << linear::marginsMarkdown(t, linear::MarginsLayout::UnitsInCells);
    nlohmann::json all = nlohmann::json::array();
    for (const char* axis : {"az", "el"})
        for (std::size_t i = 0; i < a.elevations.size(); ++i)
            all.push_back(linear::marginsJson(t.at(axis, i), a.elevations[i]));
    if (!a.json.empty()) writeOutput(a.json, all.dump(2) + "\n");
}

// --- linearize ------------------------------------------------------------------
struct LinearizeArgs {
    ControlArgs ctl;
    std::string axis = "az", loop = "open", json;
    double elevation = 60, azimuth = 0;
};

nlohmann::json matrixJson(const Eigen::MatrixXd& m) {
    nlohmann::json j = nlohmann::json::array();
    for (int i = 0; i < m.rows(); ++i) {
        nlohmann::json r = nlohmann::json::array();
        for (int k = 0; k < m.cols(); ++k) r.push_back(m(i, k));
        j.push_back(r);
    }
    return j;
}

void runLinearize(const LinearizeArgs& a) {
    model::ModelSpec spec = a.ctl.model.load();
    control::ControlConfig control = a.ctl.load();
    auto sys = model::buildSystem(spec);
    const linear::AxisLoopModel lm = linear::calcAxisLoopModel(
        *sys, control, {units::degToRad(a.azimuth), units::degToRad(a.elevation)}, a.axis, a.loop == "open");
    const lti::StateSpace& s = lm.system;
    const std::string& in = lm.input;
    const std::string& out = lm.output;
    nlohmann::json j = {{"A", matrixJson(s.A)}, {"B", matrixJson(s.B)}, {"C", matrixJson(s.C)}, {"D", matrixJson(s.D)},
                        {"dt", s.dt},       {"input", in},          {"output", out},       {"loop", a.loop},
                        {"axis", a.axis},   {"elevation_deg", a.elevation},
                        {"units", "input and output in rad; see docs/control.md"}};
    writeOutput(a.json, j.dump() + "\n");
}

// --- tune -------------------------------------------------------------------------
struct TuneArgs {
    ControlArgs ctl;
    std::string axis = "az";
    double bandwidth = 0, phaseMargin = 0, gainMargin = std::nan("");
    std::vector<double> elevations = {60};
    std::string out;
};

void runTune(const TuneArgs& a) {
    model::ModelSpec spec = a.ctl.model.load();
    control::ControlConfig control = a.ctl.load();
    auto sys = model::buildSystem(spec);
    linear::TuneTargets t;
    t.bandwidthHz = a.bandwidth;
    t.phaseMarginDeg = a.phaseMargin;
    if (std::isfinite(a.gainMargin)) t.gainMarginDb = a.gainMargin;
    t.elevationsDeg = a.elevations;
    linear::TuneResult r = linear::tuneAxis(*sys, control, a.axis, t);
    std::ostringstream note;
    note << "# boresight tune " << a.axis << ": targets bandwidth " << a.bandwidth << " Hz, phase margin "
         << a.phaseMargin << " deg";
    if (t.gainMarginDb) note << ", gain margin " << *t.gainMarginDb << " dB";
    note << " (" << r.evaluations << " evaluations)\n";
    for (std::size_t i = 0; i < r.analyses.size(); ++i) {
        const auto& an = r.analyses[i];
        char b[200];
        std::snprintf(b, sizeof b, "#   at EL %.0f deg: bandwidth %.3f Hz, phase margin %.2f deg, gain margin %.2f dB\n",
                      a.elevations[i], an.bandwidthHz, an.margins.phaseMarginDeg, an.margins.gainMarginDb);
        note << b;
    }
    note << (r.met ? "#   all targets met within tolerance (10 %, 5 deg, 2 dB)\n"
                   : "#   NOT all targets met within tolerance (10 %, 5 deg, 2 dB): see the values above\n");
    const std::string text = note.str() + control::toYaml(r.control);
    if (a.out.empty()) std::cout << text;
    else writeOutput(a.out, text);
    if (!r.met) exitCode() = kExitRunFailure;
}

CommandRegistrar reg(30, [](CLI::App& app) {
    {
        auto args = std::make_shared<BodeArgs>();
        CLI::App* cmd = app.add_subcommand(
            "bode", "Frequency response of one axis's position loop on the flexible model (linearised about the "
                    "equilibrium, sampled-data controllers): margins.json, open_loop.csv, closed_loop.csv, bode.svg/png.");
        args->ctl.addTo(*cmd);
        cmd->add_option("--axis", args->axis, "az or el")->check(CLI::IsMember({"az", "el"}))->required();
        cmd->add_option("--elevation", args->elevation, "Elevation of the pose, deg")->required();
        cmd->add_option("--azimuth", args->azimuth, "Azimuth of the pose, deg (default 0)");
        cmd->add_option("--out", args->out, "Output folder")->required();
        cmd->callback([args]() { runBode(*args); });
    }
    {
        auto args = std::make_shared<MarginsArgs>();
        CLI::App* cmd = app.add_subcommand(
            "margins", "Phase margin, gain margin and bandwidth of both axes at several elevations, as a markdown table "
                       "(the layout of BRIEF.md) and optionally JSON.");
        args->ctl.addTo(*cmd);
        cmd->add_option("--json", args->json, "Write the table as JSON to this file ('-' for stdout)");
        cmd->add_option("--elevations", args->elevations, "Elevations, deg (default 20 60 90)")->delimiter(',');
        cmd->callback([args]() { runMargins(*args); });
    }
    {
        auto args = std::make_shared<LinearizeArgs>();
        CLI::App* cmd = app.add_subcommand(
            "linearize", "Export one axis's SISO discrete state-space model (open position loop or closed loop) as JSON "
                         "for other tools (GNU Octave, python-control, MATLAB). Signals: docs/control.md.");
        args->ctl.addTo(*cmd);
        cmd->add_option("--axis", args->axis, "az or el")->check(CLI::IsMember({"az", "el"}))->required();
        cmd->add_option("--elevation", args->elevation, "Elevation of the pose, deg")->required();
        cmd->add_option("--azimuth", args->azimuth, "Azimuth of the pose, deg (default 0)");
        cmd->add_option("--loop", args->loop,
                        "open: L(z), the return ratio with the position loop broken (its frequency response gives the "
                        "margins); closed: T(z) from "
                        "command to encoder")
            ->check(CLI::IsMember({"open", "closed"}))
            ->required();
        cmd->add_option("--json", args->json, "Output file ('-' for stdout)")->required();
        cmd->callback([args]() { runLinearize(*args); });
    }
    {
        auto args = std::make_shared<TuneArgs>();
        CLI::App* cmd = app.add_subcommand(
            "tune", "Search position-loop kp/ki and velocity-loop kp of one axis that meet a bandwidth, phase margin "
                    "(and optional gain margin) on the flexible model; prints the result as control.yaml content. "
                    "Exit code 1 if the targets cannot be met within tolerance.");
        args->ctl.addTo(*cmd);
        cmd->add_option("--axis", args->axis, "az or el")->check(CLI::IsMember({"az", "el"}))->required();
        cmd->add_option("--bandwidth", args->bandwidth, "Target -3 dB closed-loop bandwidth, Hz")->required();
        cmd->add_option("--phase-margin", args->phaseMargin, "Target phase margin, deg")->required();
        cmd->add_option("--gain-margin", args->gainMargin, "Target gain margin, dB (optional)");
        cmd->add_option("--elevations", args->elevations, "Elevations to tune at, deg (default 60)")->delimiter(',');
        cmd->add_option("--out", args->out, "Write the YAML to this file instead of stdout");
        cmd->callback([args]() { runTune(*args); });
    }
});

}  // namespace
}  // namespace boresight::cli
