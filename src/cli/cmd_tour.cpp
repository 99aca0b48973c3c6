// boresight tour: the main job. A few-minute guided tour of the whole analysis
// on a model (by default the bundled 50 m reference model): each step writes
// its outputs into the tour folder and a section of tour/README.md that says
// what was computed and how to read it.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>

#include "boresight/version.hpp"
#include "src/cli/common_options.hpp"
#include "src/cli/progress.hpp"
#include "src/cli/registry.hpp"
#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/linear/modes_io.hpp"
#include "src/campaign/studies.hpp"
#include "controllers/control_config.hpp"
#include "src/linear/loop_report.hpp"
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

namespace boresight::cli {
namespace {

struct TourArgs {
    ModelOptions model;
    std::string out = "tour";
    std::string control;       // "" = control.yaml next to the model
    double windSpeed = 9.0;
    double windDuration = 120.0;
    double sweepDuration = 30.0;
    bool noRender = false;
};

struct TourContext {
    const TourArgs& args;
    model::ModelSpec spec;
    fs::path dir;
    std::ostringstream report;  // tour/README.md
    bool interrupted = false;   // Ctrl-C in a step that catches it (the campaign): the tour stops there
};

std::string fixed(double v, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    // A value that rounds to zero is "0.00", not "-0.00".
    std::string s = buf;
    if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
    return s;
}

void stepModel(TourContext& t) {
    auto sys = model::buildSystem(t.spec);
    const SimTK::State& s = sys->defaultState();
    nlohmann::json j;
    j["model"] = t.spec.file;
    j["name"] = t.spec.name;
    j["bodies"] = sys->bodies.size();
    j["degrees_of_freedom"] = s.getNU();
    j["moving_mass_kg"] = sys->totalMass();
    j["links"] = t.spec.links.size();
    j["beams"] = t.spec.beams.size();
    j["closures"] = t.spec.closures.size();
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
             << "`" << t.spec.file << "`: " << sys->bodies.size() << " bodies (links, beam nodes, drive rotors), "
             << s.getNU() << " degrees of freedom, moving mass " << fixed(sys->totalMass() / 1e3, 0) << " t, "
             << t.spec.beams.size() << " flexible beams, " << sys->drives.size() << " drives. "
             << "Details: [model.json](model.json). The file format is documented in docs/model-format.md.\n\n";
}

void stepModes(TourContext& t) {
    auto sys = model::buildSystem(t.spec);
    t.report << "## 2. Modal analysis\n\n"
             << "Linearised about the static equilibrium under gravity, drives locked (locked-rotor modes).\n\n";
    for (double elDeg : {90.0, 20.0}) {
        linear::ModalOptions opt;
        opt.pose.elevation = units::degToRad(elDeg);
        linear::ModalResult r = linear::computeModes(*sys, opt);
        const std::string name = "modes_el" + std::to_string(static_cast<int>(elDeg));
        nlohmann::json j = linear::modesToJson(r, opt, 30);
        j["model"] = t.spec.file;
        linear::addShapesToJson(j, *sys, r);
        writeFileAtomic(t.dir / (name + ".json"), j.dump(2) + "\n");
        const std::string table = linear::modesTable(r, 12);
        writeFileAtomic(t.dir / (name + ".txt"), linear::modesTable(r, 30));
        t.report << "### EL " << elDeg << " deg\n\n```\n" << table << "```\n\n"
                 << "All modes: [" << name << ".json](" << name << ".json) (with mode shapes), [" << name << ".txt]("
                 << name << ".txt).\n\n";
        std::cout << "  modes at EL " << elDeg << " deg: first " << fixed(r.modes.front().frequencyHz, 3)
                  << " Hz, " << r.modes.size() << " modes\n";
    }
    // Calibration record of the reference model, when present.
    const fs::path cal = fs::path(t.spec.directory) / "calibration.json";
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

std::string arcsec(double rad, int digits = 3) { return fixed(units::radToArcsec(rad), digits); }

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
    return t.str();
}

std::string controlPath(const TourContext& t) {
    return t.args.control.empty() ? control::defaultControlPath(t.args.model.path) : t.args.control;
}

void stepControl(TourContext& t) {
    auto sys = model::buildSystem(t.spec);
    const control::ControlConfig control = control::loadControlConfig(controlPath(t));
    nlohmann::json all = nlohmann::json::array();
    std::ostringstream md;
    md << "| metric | AZ @EL20 | AZ @EL60 | AZ @EL90 | EL @EL20 | EL @EL60 | EL @EL90 |\n|---|---|---|---|---|---|---|\n";
    std::map<std::pair<std::string, int>, linear::LoopAnalysis> res;
    for (int el : {20, 60, 90}) {
        linear::ServoPlant plant = linear::buildServoPlant(*sys, control, {0.0, units::degToRad(el)});
        for (const char* axis : {"az", "el"}) {
            res[{axis, el}] = linear::analyzeAxisLoop(*sys, plant, control, axis);
            all.push_back(linear::marginsJson(res[{axis, el}], el));
        }
    }
    auto row = [&](const char* name, auto get) {
        md << "| " << name << " |";
        for (const char* axis : {"az", "el"})
            for (int el : {20, 60, 90}) md << " " << get(res.at({axis, el})) << " |";
        md << "\n";
    };
    row("phase margin [deg]", [](const linear::LoopAnalysis& x) { return fixed(x.margins.phaseMarginDeg, 1); });
    row("gain margin [dB]", [](const linear::LoopAnalysis& x) { return fixed(x.margins.gainMarginDb, 1); });
    row("bandwidth [Hz]", [](const linear::LoopAnalysis& x) { return fixed(x.bandwidthHz, 2); });
    writeFileAtomic(t.dir / "margins.json", all.dump(2) + "\n");
    for (const char* axis : {"az", "el"}) {
        const std::string base = std::string("bode_") + axis + "_el20";
        viz::writeBodePlot(res.at({axis, 20}), 20, (t.dir / base).string());
        writeFileAtomic(t.dir / (base + "_open.csv"), linear::csvResponse(res.at({axis, 20}).frequencyHz, res.at({axis, 20}).openLoop));
    }
    t.report << "## 3. Servo loops\n\n"
             << "Cascaded position/velocity loops sampled at " << control.sampleRateHz
             << " Hz (`" << controlPath(t) << "`), linearised with the flexible structure; loop broken at the "
             << "position feedback of one axis with the other axis closed. Published targets (BRIEF.md): AZ PM 74/73/72 "
                "deg, GM 12.4/12.5/11.5 dB, bandwidth 1.6/1.6/1.5 Hz; EL PM 62/63/63 deg, GM 25 dB, bandwidth 1.18 Hz.\n\n"
             << md.str() << "\n![Bode AZ](bode_az_el20.png)\n\n![Bode EL](bode_el_el20.png)\n\n"
             << "Data: [margins.json](margins.json), bode_*_open.csv. Reproduce: `boresight margins MODEL`, `boresight "
                "bode MODEL --axis az --elevation 20 --out DIR`.\n\n";
    std::cout << "  margins at EL 20/60/90 and Bode plots at EL 20 written\n";
}

sim::RunResult runTourCase(TourContext& t, const std::string& name, const std::string& yaml, std::string& runDir) {
    const fs::path casePath = t.dir / "cases" / (name + ".yaml");
    writeFileAtomic(casePath, yaml);
    sim::CaseSpec c = sim::loadCase(casePath.string());
    Progress progress("  " + name, false);
    sim::CaseRun r = sim::runCase(c, [&](double simT, double total, double wall) {
        char detail[96];
        std::snprintf(detail, sizeof detail, "t=%.0f/%.0f s RTF %.1f", simT, total, wall > 0 ? simT / wall : 0.0);
        const double rtf = wall > 0 ? simT / wall : 0;
        progress.update(simT / total, detail, rtf > 0 ? (total - simT) / rtf : -1);
    });
    if (progress.live()) progress.finish("");
    runDir = sim::writeRunDirectory((t.dir / "runs" / name).string(), c, r.result, r.provenance);
    if (!r.result.ok()) throw RunError(name + ": " + r.result.error);
    std::cout << "  " << name << ": " << fixed(r.result.simulatedS, 0) << " s simulated in " << fixed(r.result.wallS, 1)
              << " s, dynamic PE XEL " << arcsec(r.result.total.xel.dynamic) << "\" EL "
              << arcsec(r.result.total.el.dynamic) << "\"\n";
    return r.result;
}

std::string yamlPath(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

void stepWind(TourContext& t) {
    std::ostringstream y;
    y << "name: wind-el20\nmodel: " << yamlPath(t.args.model.path) << "\ncontrol: " << yamlPath(controlPath(t))
      << "\ntype: tracking\npose: {azimuth_deg: 0, elevation_deg: 20}\nduration_s: " << t.args.windDuration
      << "\nsettling_s: 20\nseed: 1\nwind:\n  source: synthetic\n  speed_ms: " << t.args.windSpeed
      << "\n  spectrum: kaimal\n  angle_of_attack_deg: 0\n";
    std::string runDir;
    const sim::RunResult r = runTourCase(t, "wind-el20", y.str(), runDir);
    viz::writePointingPlot(r, "Tracking at EL 20 deg in " + fixed(t.args.windSpeed, 1) + " m/s wind (RMS, Kaimal)",
                           (t.dir / "wind_el20_pe").string());
    t.report << "## 4. Tracking in wind\n\n"
             << "EL 20 deg, synthetic Kaimal wind of RMS horizontal speed " << fixed(t.args.windSpeed, 1)
             << " m/s blowing into the aperture, " << fixed(t.args.windDuration, 0)
             << " s with the first 20 s (wind ramp and settling) excluded; loads on every body with `bs:aero` "
                "coefficients, relative to the body's own motion. Decomposition as BRIEF.md defines it "
                "(control = encoder - command, residual = total - control, formed before the RMS):\n\n"
             << decompositionTable(r) << "\nThe static values are the gravity sag and the mean wind load, "
             << "removable by a pointing model. Budget allocation at EL 20 (BRIEF.md): 2.0 arcsec at 9 m/s.\n\n"
             << "![wind](wind_el20_pe.png)\n\nRun directory: [runs/wind-el20](runs/wind-el20) (summary.json, "
                "timeseries.h5, case.resolved.yaml; `boresight export-csv runs/wind-el20` for CSV). Case: "
                "[cases/wind-el20.yaml](cases/wind-el20.yaml).\n\n";
}

void stepScan(TourContext& t) {
    const char* scanSection =
        "scan:\n  pattern: lissajous_daisy\n  amplitude_xel_deg: 5\n  amplitude_el_deg: 10\n  frequency_xel: 2\n"
        "  frequency_el: 1\n  precession_deg: 15\n  repetitions: 12\n  ramp_s: auto\n"
        "  limits: {speed_deg_s: 3, acceleration_deg_s2: 1}\n";
    std::string runDirOff, runDirOn;
    std::map<std::string, sim::RunResult> res;
    for (bool ff : {false, true}) {
        std::ostringstream y;
        const std::string name = ff ? "scan-el20-ff" : "scan-el20";
        y << "name: " << name << "\nmodel: " << yamlPath(t.args.model.path) << "\ncontrol: " << yamlPath(controlPath(t))
          << "\ntype: scan\npose: {azimuth_deg: 0, elevation_deg: 20}\nsettling_s: 7\n" << scanSection
          << "  feedforward: " << (ff ? "true" : "false") << "\n";
        res[name] = runTourCase(t, name, y.str(), ff ? runDirOn : runDirOff);
    }
    scan::PreviewOptions po;
    po.limits = sim::axisLimitsFromModel(t.spec);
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
    t.report << "## 5. Fast scan\n\n"
             << "The Lissajous-daisy (docs/scans.md) at EL 20 deg, time-scaled to 3 deg/s and 1 deg/s^2 on the sky "
                "and checked against the axis limits of the model; no wind.\n\n"
             << "![pattern](scan_preview/scan_sky.png)\n\nWithout feedforward (the position loops alone follow "
                "the scan):\n\n"
             << decompositionTable(res["scan-el20"]) << "\nWith velocity and acceleration feedforward:\n\n"
             << decompositionTable(res["scan-el20-ff"])
             << "\nThe residual is the structure's response to the scan's accelerations, plus the change of gravity "
                "sag over the pattern's elevation range (quasi-static, included by the dynamic-PE definition).\n\n"
             << "![scan](scan_el20_ff_pe.png)\n\n![scan, no feedforward](scan_el20_pe.png)\n\n"
             << "Axis profiles: [scan_preview/scan_profiles.png](scan_preview/scan_profiles.png); runs in "
                "[runs/](runs/).\n\n";
}

void stepSweep(TourContext& t) {
    campaign::StudyOptions s;
    s.modelPath = t.args.model.path;
    s.controlPath = controlPath(t);
    s.outDir = (t.dir / "wind_sweep").string();
    s.quiet = true;
    s.prune = true;  // the folder is the tour's own: a rerun with other settings replaces its cases
    campaign::WindSweepOptions w;
    w.anglesDeg = {0, 90};
    w.durationS = t.args.sweepDuration;
    w.settlingS = std::min(5.0, t.args.sweepDuration / 4);
    const campaign::StudyResult r = campaign::runWindSweep(s, w);
    if (r.exitCode == 130) {
        t.interrupted = true;
        return;
    }
    t.report << "## 6. A wind sweep (campaign)\n\n"
             << "`boresight wind sweep` runs the wind cases of a design verification as a campaign: here EL 20, 60 "
                "and 90 deg x 3.5, 9 and 15 m/s (the budget speeds) x angles of attack 0 and 90 deg, "
             << fixed(w.durationS, 0) << " s each (a real study uses 1000 s blocks and five angles: the command's "
                "defaults), run in parallel worker processes, resumable, results in a SQLite database. "
                "Command: `boresight wind sweep " << t.args.model.path << " --angles 0,90 --duration "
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
    if (t.args.noRender) return;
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
        std::cout << "  rendered " << st.frames << " frames\n";
    } catch (const RunError& e) {
        t.report << "## 7. Animation\n\nNot rendered: " << e.what() << "\n\n";
        std::cout << "  animation skipped: " << e.what() << "\n";
    }
}

void run(const TourArgs& a) {
    const auto t0 = std::chrono::steady_clock::now();
    TourContext t{a, a.model.load(), fs::path(a.out), {}};
    fs::create_directories(t.dir);
    t.report << "# boresight tour\n\n"
             << "Generated by `boresight tour` (boresight " << kVersion << ", " << kGitCommit << ") on `"
             << t.spec.file << "`. Each section below is one step of the analysis; the files it names are in this "
                               "folder.\n\n";
    const std::vector<std::pair<const char*, std::function<void(TourContext&)>>> steps = {
        {"model", stepModel},
        {"modes", stepModes},
        {"control", stepControl},
        {"wind", stepWind},
        {"scan", stepScan},
        {"sweep", stepSweep},
        {"render", stepRender},
    };
    for (const auto& [name, step] : steps) {
        std::cout << "tour: " << name << "\n";
        step(t);
        if (t.interrupted) {
            t.report << "---\nTour interrupted during the " << name << " step; rerun the same command to finish "
                     << "(the campaign's done cases are kept).\n";
            writeFileAtomic(t.dir / "README.md", t.report.str());
            std::cerr << "boresight: tour interrupted during the " << name << " step; rerun the same command to finish\n";
            exitCode() = 130;
            return;
        }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t.report << "---\nTour finished in " << fixed(wall, 1) << " s.\n";
    writeFileAtomic(t.dir / "README.md", t.report.str());
    std::cout << "tour: done in " << fixed(wall, 1) << " s; open " << (t.dir / "README.md").string() << "\n";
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
