#include "src/campaign/tour.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "boresight/version.hpp"
#include "controllers/control_config.hpp"
#include "src/campaign/studies.hpp"
#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/format.hpp"
#include "src/common/units.hpp"
#include "src/linear/loop_report.hpp"
#include "src/linear/modes_io.hpp"
#include "src/model/builder.hpp"
#include "src/scan/preview.hpp"
#include "src/sim/run_case.hpp"
#include "src/sim/run_output.hpp"
#include "src/sim/scan_case.hpp"
#include "viz/bode_plot.hpp"
#include "viz/render_run.hpp"
#include "viz/run_plots.hpp"
#include "viz/scan_plots.hpp"

namespace fs = std::filesystem;

namespace boresight::campaign {
namespace {

struct TourContext {
    const TourOptions& opt;
    std::ostream& log;
    fs::path dir;
    std::ostringstream report;  // tour/README.md
    bool interrupted = false;   // Ctrl-C in a step that catches it (the campaign): the tour stops there
};

std::string fixed(double v, int decimals) { return formatFixed(v, decimals, true); }

std::string arcsec(double rad, int decimals = 3) { return fixed(units::radToArcsec(rad), decimals); }

std::string yamlPath(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

/// A number as the tour's case files spell it: the shortest text that reads back the same.
std::string yamlNumber(double v) { return formatShortest(v); }

/// name, model, control, type and pose (EL 20 deg) of a tour case; the
/// controller is the tour's unless `control` names another.
void emitCaseHead(YAML::Emitter& e, const TourOptions& o, const std::string& name, const char* type,
                  const std::string& control = "") {
    e << YAML::Key << "name" << YAML::Value << name;
    e << YAML::Key << "model" << YAML::Value << yamlPath(o.modelPath);
    e << YAML::Key << "control" << YAML::Value << yamlPath(control.empty() ? tourControlPath(o) : control);
    e << YAML::Key << "type" << YAML::Value << type;
    e << YAML::Key << "pose" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "azimuth_deg"
      << YAML::Value << 0 << YAML::Key << "elevation_deg" << YAML::Value << 20 << YAML::EndMap;
}

std::string emitted(const YAML::Emitter& e) {
    if (!e.good()) throw RunError("tour: cannot emit a case file: " + e.GetLastError());
    return std::string(e.c_str()) + "\n";
}

void stepModel(TourContext& t) {
    const model::ModelSpec& spec = t.opt.spec;
    auto sys = model::buildSystem(spec);
    const SimTK::State& s = sys->defaultState();
    nlohmann::json j;
    j["model"] = spec.file;
    j["name"] = spec.name;
    j["bodies"] = sys->bodies.size();
    j["degrees_of_freedom"] = s.getNU();
    j["moving_mass_kg"] = sys->totalMass();
    j["links"] = spec.links.size();
    j["beams"] = spec.beams.size();
    j["closures"] = spec.closures.size();
    nlohmann::json drives = nlohmann::json::array();
    for (const auto& d : sys->drives)
        drives.push_back({{"axis", d.axis},
                          {"joint", d.joint},
                          {"motor_inertia_kgm2", d.spec.motorInertia},
                          {"stiffness_nm_per_rad", d.spec.stiffness},
                          {"torque_limit_nm", d.spec.torqueLimit},
                          {"encoder", d.spec.encoderSide == model::EncoderSide::Load ? "load" : "motor"}});
    j["drives"] = drives;
    writeFileAtomic(t.dir / "model.json", j.dump(2) + "\n");

    t.report << "## 1. The model\n\n"
             << "`" << spec.file << "`: " << sys->bodies.size() << " bodies (links, beam nodes, drive rotors), "
             << s.getNU() << " degrees of freedom, moving mass " << fixed(sys->totalMass() / 1e3, 0) << " t, "
             << spec.beams.size() << " flexible beams, " << sys->drives.size() << " drives. "
             << "Details: [model.json](model.json). The file format is documented in docs/model-format.md.\n\n";
}

void stepModes(TourContext& t) {
    const model::ModelSpec& spec = t.opt.spec;
    auto sys = model::buildSystem(spec);
    t.report << "## 2. Modal analysis\n\n"
             << "Linearised about the static equilibrium under gravity, drives locked (locked-rotor modes). "
                "XEL/EL \"/mm: the static line-of-sight change for the mode shape scaled to 1 mm largest "
                "displacement (which modes steer the beam).\n\n";
    for (double elDeg : {90.0, 20.0}) {
        linear::ModalOptions opt;
        opt.pose.elevation = units::degToRad(elDeg);
        linear::ModalResult r = linear::computeModes(*sys, opt);
        linear::addPointingGains(*sys, r, opt.pose);
        const std::string name = "modes_el" + std::to_string(static_cast<int>(elDeg));
        nlohmann::json j = linear::modesToJson(r, opt, 30);
        j["model"] = spec.file;
        linear::addShapesToJson(j, *sys, r);
        writeFileAtomic(t.dir / (name + ".json"), j.dump(2) + "\n");
        const std::string table = linear::modesTable(r, 12);
        writeFileAtomic(t.dir / (name + ".txt"), linear::modesTable(r, 30));
        t.report << "### EL " << elDeg << " deg\n\n```\n" << table << "```\n\n"
                 << "All modes: [" << name << ".json](" << name << ".json) (with mode shapes), [" << name << ".txt]("
                 << name << ".txt).\n\n";
        t.log << "  modes at EL " << elDeg << " deg: first " << fixed(r.modes.front().frequencyHz, 3) << " Hz, "
              << r.modes.size() << " modes\n";
    }
    // Calibration record of the reference model, when present.
    const fs::path cal = fs::path(spec.directory) / "calibration.json";
    if (fs::exists(cal)) {
        nlohmann::json c = nlohmann::json::parse(readFile(cal));
        t.report << "The reference model is calibrated (scripts/calibrate_atlast50.py) to the published "
                    "eigenfrequencies at EL 90 deg, locked rotor:\n\n| mode | published [Hz] | model [Hz] |\n|---|---|---|\n";
        for (const auto& m : c["modes"])
            t.report << "| " << m["description"].get<std::string>() << " | " << fixed(m["target_hz"].get<double>(), 2)
                     << " | " << fixed(m["frequency_hz"].get<double>(), 3) << " |\n";
        t.report << "\n";
    }
}

std::string decompositionTable(const sim::RunResult& r) {
    std::ostringstream t;
    t << "| arcsec | XEL static | XEL dynamic | EL static | EL dynamic |\n|---|---|---|---|---|\n";
    auto row = [&](const char* name, const sim::PointingStats& p) {
        t << "| " << name << " | " << arcsec(p.xel.staticValue, 2) << " | " << arcsec(p.xel.dynamic) << " | "
          << arcsec(p.el.staticValue, 2) << " | " << arcsec(p.el.dynamic) << " |\n";
    };
    row("total", r.total);
    row("control contribution", r.control);
    row("residual", r.residual);
    row("total after the pointing model", r.totalCorrected);
    row("residual after the pointing model", r.residualCorrected);
    return t.str();
}

void stepControl(TourContext& t) {
    auto sys = model::buildSystem(t.opt.spec);
    const std::string controlPath = tourControlPath(t.opt);
    const control::ControlConfig control = control::loadControlConfig(controlPath);
    const linear::MarginsTable margins = linear::calcMarginsTable(*sys, control, {20, 60, 90});
    nlohmann::json all = nlohmann::json::array();
    for (std::size_t i = 0; i < margins.elevationsDeg.size(); ++i)
        for (const char* axis : {"az", "el"})
            all.push_back(linear::marginsJson(margins.at(axis, i), static_cast<int>(margins.elevationsDeg[i])));
    writeFileAtomic(t.dir / "margins.json", all.dump(2) + "\n");
    for (const char* axis : {"az", "el"}) {
        const std::string base = std::string("bode_") + axis + "_el20";
        const linear::LoopAnalysis& at20 = margins.at(axis, 0);
        viz::writeBodePlot(at20, 20, (t.dir / base).string());
        writeFileAtomic(t.dir / (base + "_open.csv"), linear::csvResponse(at20.frequencyHz, at20.openLoop));
    }
    t.report << "## 3. Servo loops\n\n"
             << "Cascaded position/velocity loops sampled at " << control.sampleRateHz << " Hz (`" << controlPath
             << "`), linearised with the flexible structure; loop broken at the "
             << "position feedback of one axis with the other axis closed. Published targets (BRIEF.md): AZ PM 74/73/72 "
                "deg, GM 12.4/12.5/11.5 dB, bandwidth 1.6/1.6/1.5 Hz; EL PM 62/63/63 deg, GM 25 dB, bandwidth 1.18 Hz.\n\n"
             << linear::marginsMarkdown(margins, linear::MarginsLayout::UnitsInNames)
             << "\n![Bode AZ](bode_az_el20.png)\n\n![Bode EL](bode_el_el20.png)\n\n"
             << "Data: [margins.json](margins.json), bode_*_open.csv. Reproduce: `boresight margins MODEL`, `boresight "
                "bode MODEL --axis az --elevation 20 --out DIR`.\n\n";
    t.log << "  margins at EL 20/60/90 and Bode plots at EL 20 written\n";
}

sim::RunResult runTourCase(TourContext& t, const std::string& name, const std::string& yaml) {
    const fs::path casePath = t.dir / "cases" / (name + ".yaml");
    writeFileAtomic(casePath, yaml);
    sim::CaseSpec c = sim::loadCase(casePath.string());
    TourMonitor* monitor = t.opt.monitor;
    if (monitor) monitor->caseStarted(name);
    sim::CaseRun r = sim::runCase(c, [&](double simT, double total, double wall) {
        if (monitor) monitor->caseProgress(simT, total, wall);
    });
    if (monitor) monitor->caseFinished();
    sim::writeRunDirectory((t.dir / "runs" / name).string(), c, r.result, r.provenance);
    if (!r.result.ok()) throw RunError(name + ": " + r.result.error);
    t.log << "  " << name << ": " << fixed(r.result.simulatedS, 0) << " s simulated in " << fixed(r.result.wallS, 1)
          << " s, dynamic PE XEL " << arcsec(r.result.total.xel.dynamic) << "\" EL "
          << arcsec(r.result.total.el.dynamic) << "\"\n";
    return r.result;
}

void stepWind(TourContext& t) {
    const sim::RunResult r = runTourCase(t, "wind-el20", tourWindCaseYaml(t.opt));
    const double speed = t.opt.windSpeedMs;
    viz::writePointingPlot(r, "Tracking at EL 20 deg in " + fixed(speed, 1) + " m/s wind (RMS, Kaimal)",
                           (t.dir / "wind_el20_pe").string());
    t.report << "## 4. Tracking in wind\n\n"
             << "EL 20 deg, synthetic Kaimal wind of RMS horizontal speed " << fixed(speed, 1)
             << " m/s blowing into the aperture, " << fixed(t.opt.windDurationS, 0)
             << " s with the first 20 s (wind ramp and settling) excluded; loads on every body with `bs:aero` "
                "coefficients, relative to the body's own motion. Decomposition as BRIEF.md defines it "
                "(control = encoder - command, residual = total - control, formed before the RMS):\n\n"
             << decompositionTable(r) << "\nThe static values are the gravity sag and the mean wind load. The pointing "
                "model (docs/pointing.md) removes the sag: after it the static value is the mean wind deflection, "
                "and at a fixed pose the dynamic values do not change. Budget allocation at EL 20 (BRIEF.md): 2.0 "
                "arcsec at 9 m/s.\n\n"
             << "![wind](wind_el20_pe.png)\n\nRun directory: [runs/wind-el20](runs/wind-el20) (summary.json, "
                "timeseries.h5, case.resolved.yaml; `boresight export-csv runs/wind-el20` for CSV). Case: "
                "[cases/wind-el20.yaml](cases/wind-el20.yaml).\n\n";
}

void stepScan(TourContext& t) {
    std::map<std::string, sim::RunResult> res;
    for (bool ff : {false, true}) {
        const std::string name = ff ? "scan-el20-ff" : "scan-el20";
        res[name] = runTourCase(t, name, tourScanCaseYaml(t.opt, ff));
    }
    const std::string asBuilt = tourAsBuiltControlPath(t.opt);
    if (!asBuilt.empty())
        res["scan-el20-asbuilt"] = runTourCase(t, "scan-el20-asbuilt", tourAsBuiltScanCaseYaml(t.opt, asBuilt));
    scan::PreviewOptions po;
    po.limits = sim::axisLimitsFromModel(t.opt.spec);
    po.limitsSource = "from the model";
    {
        const std::string previewDir = (t.dir / "scan_preview").string();
        const scan::ScanPreview preview = scan::calcScanPreview((t.dir / "cases" / "scan-el20.yaml").string(), po);
        scan::writeScanPreviewData(preview, previewDir);
        viz::writeScanPreviewPlots(preview, previewDir);
        std::cout << scan::describeScanPreview(preview, previewDir);
    }
    viz::writePointingPlot(res["scan-el20-ff"], "Lissajous-daisy scan at EL 20 deg, feedforward on",
                           (t.dir / "scan_el20_ff_pe").string());
    viz::writePointingPlot(res["scan-el20"], "Lissajous-daisy scan at EL 20 deg, feedforward off",
                           (t.dir / "scan_el20_pe").string());
    if (!asBuilt.empty())
        viz::writePointingPlot(res["scan-el20-asbuilt"], "Lissajous-daisy scan at EL 20 deg, the mount as built",
                               (t.dir / "scan_el20_asbuilt_pe").string());
    t.report << "## 5. Fast scan\n\n"
             << "The Lissajous-daisy (docs/scans.md) at EL 20 deg, time-scaled to 3 deg/s and 1 deg/s^2 on the sky "
                "and checked against the axis limits of the model; no wind.\n\n"
             << "![pattern](scan_preview/scan_sky.png)\n\nWithout feedforward (the position loops alone follow "
                "the scan):\n\n"
             << decompositionTable(res["scan-el20"]) << "\nWith velocity and acceleration feedforward:\n\n"
             << decompositionTable(res["scan-el20-ff"])
             << "\nThe residual is the structure's response to the scan's accelerations, plus the change of gravity "
                "sag over the pattern's elevation range (quasi-static, included by the dynamic-PE definition). The "
                "rows after the pointing model have that sag removed at each sample's commanded elevation "
                "(docs/pointing.md, \"Pointing model\"): what the servo and the structure's dynamics leave.\n\n"
             << "![scan](scan_el20_ff_pe.png)\n\n![scan, no feedforward](scan_el20_pe.png)\n\n";
    if (!asBuilt.empty())
        t.report << "**The mount as built**: the same scan with feedforward on, run with `" << asBuilt
                 << "`: the same loops with the feedforward's inertia error and latency, bearing friction, torque "
                    "ripple and noise and finite encoders (each value and its reasoning in the file; what each "
                    "costs: docs/scans.md, \"What the servo non-idealities do\"). The shipped scan cases run "
                    "this way:\n\n"
                 << decompositionTable(res["scan-el20-asbuilt"])
                 << "\n![scan, as built](scan_el20_asbuilt_pe.png)\n\n";
    t.report
             << "Axis profiles: [scan_preview/scan_profiles.png](scan_preview/scan_profiles.png); runs in "
                "[runs/](runs/).\n\n";
}

void stepSweep(TourContext& t) {
    StudyOptions s;
    s.modelPath = t.opt.modelPath;
    s.controlPath = tourControlPath(t.opt);
    s.outDir = (t.dir / "wind_sweep").string();
    s.quiet = true;
    s.prune = true;  // the folder is the tour's own: a rerun with other settings replaces its cases
    WindSweepOptions w;
    w.anglesDeg = {0, 90};
    w.durationS = t.opt.sweepDurationS;
    w.settlingS = std::min(5.0, t.opt.sweepDurationS / 4);
    const StudyResult r = runWindSweep(s, w);
    if (r.exitCode == 130) {
        t.interrupted = true;
        return;
    }
    t.report << "## 6. A wind sweep (campaign)\n\n"
             << "`boresight wind sweep` runs the wind cases of a design verification as a campaign: here EL 20, 60 "
                "and 90 deg x 3.5, 9 and 15 m/s (the budget speeds) x angles of attack 0 and 90 deg, "
             << fixed(w.durationS, 0) << " s each (a real study uses 1000 s blocks and five angles: the command's "
                "defaults), run in parallel worker processes, resumable, results in a SQLite database. "
                "Command: `boresight wind sweep " << t.opt.modelPath << " --angles 0,90 --duration "
             << fixed(w.durationS, 0) << " --settling " << fixed(w.settlingS, 1) << " --out wind_sweep`.\n\n";
    if (r.exitCode != 0) t.report << "**Some cases failed** (exit " << r.exitCode << "); see the report.\n\n";
    // The budget table of the sweep's report, one heading level down.
    const fs::path budgetPath = t.dir / "wind_sweep" / "tables" / "budget.md";
    std::string budget = fs::exists(budgetPath) ? readFile(budgetPath) : "";
    if (budget.rfind("## ", 0) == 0) budget = "#" + budget;
    t.report << budget << "\n"
             << "![PE against wind speed](wind_sweep/plots/wind_pe_vs_speed.png)\n\n"
             << "Every table (per elevation and speed, mean and spread over the angles of attack), as markdown, CSV "
                "and LaTeX: [wind_sweep/report.md](wind_sweep/report.md).\n\n";
}

void stepRender(TourContext& t) {
    if (!t.opt.render) return;
    try {
        viz::RunRecord rec = viz::loadRunRecord((t.dir / "runs" / "scan-el20-ff").string());
        viz::RunModel rm = viz::loadRunModel(rec, false);
        viz::RunRenderOptions o;
        o.sequence.render.width = 960;
        o.sequence.render.height = 540;
        o.sequence.fps = 25;
        o.sequence.exaggeration = 300;
        o.sequence.showTime = true;
        o.sequence.progressLabel = "tour render";
        o.start = 10;
        o.end = 130;
        o.speed = 8;
        const viz::RenderStats st = viz::renderRun(*rm.system, rec, o, (t.dir / "scan_el20_ff.mp4").string());
        o.still = true;
        o.start = 60;
        o.end.reset();
        viz::renderRun(*rm.system, rec, o, (t.dir / "scan_el20_ff.png").string());
        t.report << "## 7. Animation\n\n"
                 << "The scan with feedforward, deformation drawn 300 times larger than it is (rigid motion true to "
                    "scale), 8x real time: [scan_el20_ff.mp4](scan_el20_ff.mp4) (" << st.frames << " frames). "
                    "`boresight render RUN_DIR --out FILE.mp4` renders any run; `boresight render-mode` animates a "
                    "mode shape.\n\n![frame](scan_el20_ff.png)\n\n";
        t.log << "  rendered " << st.frames << " frames\n";
    } catch (const RunError& e) {
        t.report << "## 7. Animation\n\nNot rendered: " << e.what() << "\n\n";
        t.log << "  animation skipped: " << e.what() << "\n";
    }
}

}  // namespace

std::string tourControlPath(const TourOptions& o) {
    return o.controlPath.empty() ? control::defaultControlPath(o.modelPath) : o.controlPath;
}

std::string tourAsBuiltControlPath(const TourOptions& o) {
    if (o.asBuiltControlPath == "none") return "";
    if (!o.asBuiltControlPath.empty()) {
        if (!fs::is_regular_file(o.asBuiltControlPath))
            throw InputError("", "--asbuilt-control", "no such file: " + o.asBuiltControlPath);
        return o.asBuiltControlPath;
    }
    const fs::path beside = fs::path(tourControlPath(o)).parent_path() / "control-asbuilt.yaml";
    return fs::is_regular_file(beside) ? beside.string() : "";
}

std::string tourWindCaseYaml(const TourOptions& o) {
    YAML::Emitter e;
    e.SetIndent(2);
    e << YAML::BeginMap;
    emitCaseHead(e, o, "wind-el20", "tracking");
    e << YAML::Key << "duration_s" << YAML::Value << yamlNumber(o.windDurationS);
    e << YAML::Key << "settling_s" << YAML::Value << 20;
    e << YAML::Key << "seed" << YAML::Value << 1;
    e << YAML::Key << "wind" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "source" << YAML::Value << "synthetic";
    e << YAML::Key << "speed_ms" << YAML::Value << yamlNumber(o.windSpeedMs);
    e << YAML::Key << "spectrum" << YAML::Value << "kaimal";
    e << YAML::Key << "angle_of_attack_deg" << YAML::Value << 0;
    e << YAML::EndMap << YAML::EndMap;
    return emitted(e);
}

namespace {

std::string scanCaseYaml(const TourOptions& o, const std::string& name, bool feedforward, const std::string& control) {
    YAML::Emitter e;
    e.SetIndent(2);
    e << YAML::BeginMap;
    emitCaseHead(e, o, name, "scan", control);
    e << YAML::Key << "settling_s" << YAML::Value << 7;
    e << YAML::Key << "scan" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "pattern" << YAML::Value << "lissajous_daisy";
    e << YAML::Key << "amplitude_xel_deg" << YAML::Value << 5;
    e << YAML::Key << "amplitude_el_deg" << YAML::Value << 10;
    e << YAML::Key << "frequency_xel" << YAML::Value << 2;
    e << YAML::Key << "frequency_el" << YAML::Value << 1;
    e << YAML::Key << "precession_deg" << YAML::Value << 15;
    e << YAML::Key << "repetitions" << YAML::Value << 12;
    e << YAML::Key << "ramp_s" << YAML::Value << "auto";
    e << YAML::Key << "limits" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "speed_deg_s"
      << YAML::Value << 3 << YAML::Key << "acceleration_deg_s2" << YAML::Value << 1 << YAML::EndMap;
    e << YAML::Key << "feedforward" << YAML::Value << feedforward;
    e << YAML::EndMap << YAML::EndMap;
    return emitted(e);
}

}  // namespace

std::string tourScanCaseYaml(const TourOptions& o, bool feedforward) {
    return scanCaseYaml(o, feedforward ? "scan-el20-ff" : "scan-el20", feedforward, "");
}

std::string tourAsBuiltScanCaseYaml(const TourOptions& o, const std::string& asBuiltControl) {
    return scanCaseYaml(o, "scan-el20-asbuilt", true, asBuiltControl);
}

TourResult runTour(const TourOptions& o) {
    const auto t0 = std::chrono::steady_clock::now();
    tourAsBuiltControlPath(o);  // a named file that does not exist stops the tour before it starts
    TourContext t{o, o.log ? *o.log : std::cout, fs::path(o.outDir), {}};
    fs::create_directories(t.dir);
    TourResult result;
    result.readmePath = (t.dir / "README.md").string();
    t.report << "# boresight tour\n\n"
             << "Generated by `boresight tour` (boresight " << kVersion << ", " << kGitCommit << ") on `"
             << o.spec.file << "`. Each section below is one step of the analysis; the files it names are in this "
                               "folder.\n\n";
    const std::vector<std::pair<const char*, std::function<void(TourContext&)>>> steps = {
        {"model", stepModel}, {"modes", stepModes}, {"control", stepControl}, {"wind", stepWind},
        {"scan", stepScan},   {"sweep", stepSweep}, {"render", stepRender},
    };
    for (const auto& [name, step] : steps) {
        t.log << "tour: " << name << "\n";
        step(t);
        if (t.interrupted) {
            t.report << "---\nTour interrupted during the " << name << " step; rerun the same command to finish "
                     << "(the campaign's done cases are kept).\n";
            writeFileAtomic(result.readmePath, t.report.str());
            result.exitCode = 130;
            result.interruptedStep = name;
            return result;
        }
    }
    result.wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t.report << "---\nTour finished in " << fixed(result.wallS, 1) << " s.\n";
    writeFileAtomic(result.readmePath, t.report.str());
    t.log << "tour: done in " << fixed(result.wallS, 1) << " s; open " << result.readmePath << "\n";
    return result;
}

}  // namespace boresight::campaign
