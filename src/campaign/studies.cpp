#include "src/campaign/studies.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "src/common/format.hpp"
#include "src/campaign/executor.hpp"
#include "src/campaign/folder.hpp"
#include "src/campaign/sweep.hpp"
#include "src/common/error.hpp"
#include "src/common/input_file.hpp"
#include "src/common/units.hpp"
#include "src/sim/run_directory.hpp"
#include "viz/plot.hpp"
#include "viz/run_plots.hpp"
#include "wind/coherent_field.hpp"
#include "wind/wind_synth.hpp"

namespace fs = std::filesystem;

namespace boresight::campaign {
namespace {

// The wind sweep's cases leave reference_height_m at the case default;
// roughness_length_m must lie in the case's range and below that height
// (docs/case-format.md, "Wind").
constexpr double kCaseReferenceHeightM = 10;
constexpr double kMinRoughnessM = 1e-5, kMaxRoughnessM = 10;

/// Shortest text that reads back as the same double (no 59.99999999999999 for 60).
std::string num(double v) { return formatShortest(v); }

/// "20, 60 and 90" for prose.
std::string prose(const std::vector<double>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i == 0 ? "" : i + 1 == v.size() ? " and " : ", ") + num(v[i]);
    return s;
}

std::string list(const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
    return s + "]";
}

/// A YAML double-quoted scalar (escapes by yaml-cpp).
std::string quoted(const std::string& s) {
    YAML::Emitter e;
    e << YAML::DoubleQuoted << s;
    return e.c_str();
}

/// Values in [lo, hi], at least `separation` apart (the report puts values
/// closer than its tolerances into one row); with `period` > 0 the distance is
/// taken modulo the period (angles: 0 and 360 are the same angle).
void checkList(const std::vector<double>& v, const std::string& option, double lo, double hi, const char* unit,
               double separation, double period = 0) {
    if (v.empty()) throw InputError("", option, "give at least one value");
    for (std::size_t i = 0; i < v.size(); ++i) {
        const double x = v[i];
        if (!std::isfinite(x) || x < lo || x > hi)
            throw InputError("", option, num(x) + " is out of range: values must lie in [" + num(lo) + ", " + num(hi) +
                                             "] " + unit);
        for (std::size_t k = 0; k < i; ++k) {
            double d = std::fabs(x - v[k]);
            if (period > 0) d = std::fmod(d, period), d = std::min(d, period - d);
            if (d < separation)
                throw InputError("", option,
                                 num(x) + " and " + num(v[k]) + " are " +
                                     (d == 0 ? std::string("the same value") + (period > 0 && x != v[k] ? " (modulo " + num(period) + ")" : "")
                                             : "closer than " + num(separation) + " " + unit) +
                                     ": the tables would put them in one row; give each value once");
        }
    }
}

void checkFinite(double v, const std::string& option, double lo, double hi, const char* unit) {
    if (!std::isfinite(v) || v < lo || v > hi)
        throw InputError("", option, num(v) + " is out of range: give a value in [" + num(lo) + ", " + num(hi) + "] " +
                                         unit);
}

std::string absolutePath(const std::string& p, const std::string& option) {
    if (p.empty()) return p;
    if (!fs::exists(p)) throw InputError(p, "", "no such file (" + option + ")");
    return fs::absolute(p).lexically_normal().string();
}

std::string baseHeader(const StudyOptions& s) {
    if (s.modelPath.empty()) throw InputError("", "MODEL", "give the model file");
    std::string t = "  model: " + quoted(absolutePath(s.modelPath, "MODEL")) + "\n";
    if (!s.controlPath.empty()) t += "  control: " + quoted(absolutePath(s.controlPath, "--control")) + "\n";
    if (!s.solver.empty()) {
        sim::Solver solver;
        if (!sim::parseSolverName(s.solver, solver))
            throw InputError("", "--solver", "must be nonlinear or modal, got '" + s.solver + "'");
        t += "  solver: " + s.solver + "\n";
    }
    return t;
}

// The last two after the pointing model (docs/pointing.md); NaN for cases
// recorded before it.
constexpr int kQuantityCount = 5;
constexpr int kRequiredQuantities = 3;
const std::string kQuantities[kQuantityCount] = {"total", "control", "residual", "total after pointing model",
                                                 "residual after pointing model"};
const std::string kFigure[kQuantityCount] = {"pe", "control", "residual", "pe_corrected", "residual_corrected"};
const std::string kAxes[2] = {"xel", "el"};
const std::string kAxisName[2] = {"XEL", "EL"};

/// Dynamic PE of the done scan cases, by (elevation, feedforward): [quantity][axis], arcsec; mean over cases sharing the key.
struct ScanCell {
    double el = 0;
    int ff = -1;  // -1 unknown, 0 off, 1 on
    double v[kQuantityCount][2] = {{0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}};
    int n = 0;
};

std::vector<ScanCell> scanCells(const std::vector<CaseRow>& rows) {
    std::map<std::pair<long long, int>, ScanCell> cells;
    for (const CaseRow& r : rows) {
        if (r.status != CaseStatus::Done || (r.caseType != "scan" && r.caseType != "both") || !r.elevationDeg) continue;
        const int ff = r.scanFeedforward ? (*r.scanFeedforward ? 1 : 0) : -1;
        ScanCell& c = cells[{std::llround(*r.elevationDeg * 1e6), ff}];
        c.el = *r.elevationDeg;
        c.ff = ff;
        bool ok = true;
        double v[kQuantityCount][2];
        for (int q = 0; q < kQuantityCount; ++q)
            for (int a = 0; a < 2; ++a) {
                const auto f = r.figure(kFigure[q] + "_" + kAxes[a] + "_dynamic");
                if (!f && q < kRequiredQuantities) ok = false;
                v[q][a] = f.value_or(NAN);
            }
        if (!ok) continue;
        for (int q = 0; q < kQuantityCount; ++q)
            for (int a = 0; a < 2; ++a) c.v[q][a] = (c.v[q][a] * c.n + v[q][a]) / (c.n + 1);
        ++c.n;
    }
    std::vector<ScanCell> out;
    for (auto& [k, c] : cells)
        if (c.n) out.push_back(c);
    return out;
}

std::vector<double> elevationsOf(const std::vector<ScanCell>& cells) {
    std::vector<double> els;
    for (const auto& c : cells)
        if (els.empty() || std::fabs(els.back() - c.el) > 1e-6) els.push_back(c.el);
    return els;
}

const ScanCell* findCell(const std::vector<ScanCell>& cells, double el, int ff) {
    for (const auto& c : cells)
        if (c.ff == ff && std::fabs(c.el - el) <= 1e-6) return &c;
    return nullptr;
}

std::string ffText(int ff) { return ff < 0 ? "-" : ff ? "on" : "off"; }

/// A study's sweep, checked, and its folders: OUT and OUT/campaign.
struct StudyCampaign {
    fs::path out, cdir;
    Sweep sweep;
};

/// Parse a study's sweep (relative paths against `caseDir`, or OUT/campaign
/// when every path in the text is absolute) and check, before anything runs,
/// OUT, every case (as `boresight run` would) and, with refuseStale, the
/// cases of an earlier sweep in OUT/campaign (they would be mixed into the
/// report's tables).
StudyCampaign prepareStudy(const std::string& sweepText, const StudyOptions& s, const std::string& caseDir = "",
                           bool refuseStale = true) {
    if (s.outDir.empty()) throw InputError("", "--out", "give the output folder");
    const fs::path out = fs::absolute(s.outDir);
    const fs::path cdir = out / "campaign";
    const std::string label = (fs::path(s.outDir) / "campaign" / "sweep.yaml").string();
    // Never write report.md and tables into a folder that holds something else.
    std::error_code ec;
    if (fs::exists(out, ec) &&
        (!fs::is_directory(out, ec) || (!fs::is_empty(out, ec) && !fs::exists(databasePath(cdir), ec))))
        throw InputError(s.outDir, "",
                         "is not a sweep folder (it holds other files and no campaign/campaign.sqlite); give a new "
                         "or empty folder, or the folder of an earlier run of this sweep");
    Sweep sw = parseSweep(sweepText, label, caseDir.empty() ? cdir.string() : caseDir);

    // Refuse what boresight run would refuse, before anything runs; a scan case
    // without duration_s gets the scan's duration (as resolveScanDurations does).
    CaseChecker checker;
    for (SweepCase& c : sw.cases) {
        double d = 0;
        const std::string err = checker.check(sw, c, &d);
        if (!err.empty()) throw InputError("", "", "case " + c.name + " cannot run: " + err);
        if (c.durationS <= 0 && d > 0) c.durationS = d;
    }

    // An earlier, different sweep in the same folder would be mixed into the tables.
    if (fs::exists(databasePath(cdir))) {
        Database db(databasePath(cdir).string(), true);
        const std::string held = db.getMeta("campaign").value_or("");
        if (held != sw.name)
            throw InputError(s.outDir, "",
                             "holds the campaign '" + held + "', not a " + sw.name + "; give another --out");
        if (!s.prune && refuseStale) {
            std::set<std::string> ids;
            for (const auto& c : sw.cases) ids.insert(c.id);
            std::size_t stale = 0;
            for (const auto& r : db.loadCases()) stale += ids.count(r.id) ? 0 : 1;
            if (stale)
                throw InputError(cdir.string(), "",
                                 std::to_string(stale) + " case(s) of an earlier sweep with other settings (or another "
                                 "model) are in this folder and would be mixed into the tables; use another --out, or "
                                 "--prune to delete them (the cases of this sweep that are already done are kept "
                                 "either way)");
        }
    }

    return {out, cdir, std::move(sw)};
}

/// Run a prepared study's cases (those not done yet) into OUT/campaign: runCampaign's exit code.
int runStudyCampaign(const StudyCampaign& sc, const StudyOptions& s) {
    RunOptions o;
    o.outDir = sc.cdir.string();
    o.workers = s.workers;
    o.quiet = s.quiet;
    o.prune = s.prune;
    return runCampaign(sc.sweep, o);
}

/// Run a study's sweep into OUT/campaign and report into OUT.
StudyResult runStudy(const std::string& sweepText, const StudyOptions& s, ReportOptions ro,
                     const std::function<void(const std::vector<CaseRow>&, ReportOptions&)>& addLead) {
    const StudyCampaign sc = prepareStudy(sweepText, s);
    const fs::path &out = sc.out, &cdir = sc.cdir;
    StudyResult res;
    res.exitCode = runStudyCampaign(sc, s);
    if (res.exitCode == 130) return res;  // interrupted: rerun to finish; no report of a partial study

    std::vector<CaseRow> rows;
    {
        Database db(databasePath(cdir).string(), true);
        rows = db.loadCases();
    }
    ro.campaignDir = cdir.string();
    ro.outDir = out.string();
    ro.margins = s.margins;
    ro.plots = s.plots;
    addLead(rows, ro);
    const ReportResult rep = writeReport(ro);
    res.files = rep.files;
    res.notes = rep.notes;
    return res;
}

/// The wind-model options of the wind sweep (docs/campaigns.md, 7a): each
/// value one of its case key's, and no combination a case would refuse.
/// Returns w with the profile and length-scale law in their canonical names
/// (the case parser takes "LOG" as "log": one case, one case id).
WindSweepOptions checkWindModel(WindSweepOptions w) {
    auto oneOf = [](const std::optional<std::string>& v, const std::string& option,
                    const std::vector<std::string>& values) {
        if (!v || std::find(values.begin(), values.end(), *v) != values.end()) return;
        std::string names;
        for (std::size_t i = 0; i < values.size(); ++i) names += (i ? " or " : "") + values[i];
        throw InputError("", option, "must be " + names + ", got " + quoteForMessage(*v, 40));
    };
    oneOf(w.field, "--field", {"series", "coherent"});
    // The names the case parser reads (wind/wind_synth.hpp).
    if (w.profile) w.profile = wind::parseProfileLaw(*w.profile, "--profile") == wind::ProfileLaw::Log ? "log" : "power";
    if (w.lengthScaleLaw)
        w.lengthScaleLaw = wind::lengthScaleLawName(wind::parseLengthScaleLaw(*w.lengthScaleLaw, "--length-scale-law"));
    const bool coherent = w.field && *w.field == "coherent";
    if (w.roughnessLengthM) {
        const double z0 = *w.roughnessLengthM;
        checkFinite(z0, "--roughness-length", kMinRoughnessM, kMaxRoughnessM, "m");
        if (z0 >= kCaseReferenceHeightM)
            throw InputError("", "--roughness-length",
                             "must be below the reference height of the sweep's wind (" + num(kCaseReferenceHeightM) +
                                 " m), got " + num(z0) + " m");
        const double bottom = wind::CoherentWindSettings{}.bottomM;
        if (coherent && z0 >= bottom)
            throw InputError("", "--roughness-length",
                             "with --field coherent it must be below the lowest row of the field's grid (" + num(bottom) +
                                 " m above ground), got " + num(z0) + " m");
    }
    if (w.shearFluctuations && coherent)
        throw InputError("", "--shear-fluctuations",
                         "applies to --field series only (the coherent field generates the fluctuations at each "
                         "height)");
    return w;
}

/// ", field coherent, profile log, ..." for the description and the report;
/// "" when no wind-model option was given.
std::string windModelProse(const WindSweepOptions& w) {
    std::string s;
    if (w.field) s += ", field " + *w.field;
    if (w.profile) s += ", " + *w.profile + " profile";
    if (w.roughnessLengthM) s += ", roughness length " + num(*w.roughnessLengthM) + " m";
    if (w.lengthScaleLaw) s += ", length scale law " + *w.lengthScaleLaw;
    if (w.shearFluctuations) s += std::string(", shear_fluctuations ") + (*w.shearFluctuations ? "true" : "false");
    return s;
}

}  // namespace

bool parseBoolOption(const std::string& text, const std::string& option) {
    if (text == "true") return true;
    if (text == "false") return false;
    throw InputError("", option, "must be true or false, got " + quoteForMessage(text, 40));
}

std::vector<double> parseNumberList(const std::string& text, const std::string& option) {
    std::vector<double> v;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        std::size_t used = 0;
        double x = 0;
        const bool decimal = item.find_first_not_of("0123456789+-.eE \t") == std::string::npos;  // no hex, inf, nan
        char* end = nullptr;
        x = std::strtod(item.c_str(), &end);  // subnormals are numbers too (std::stod would throw)
        used = static_cast<std::size_t>(end - item.c_str());
        while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
        if (!decimal || item.empty() || used != item.size() || !std::isfinite(x))
            throw InputError("", option, "expected a comma-separated list of numbers, e.g. 20,60,90; got '" + item + "'");
        v.push_back(x);
    }
    if (v.empty()) throw InputError("", option, "give at least one value");
    if (!text.empty() && text.back() == ',') throw InputError("", option, "a value is missing after the last comma");
    return v;
}

std::string windSweepText(const StudyOptions& s, const WindSweepOptions& given) {
    const WindSweepOptions w = checkWindModel(given);
    checkList(w.elevationsDeg, "--elevations", 0, 90, "deg", 0.01);
    checkList(w.speedsMs, "--speeds", 0.1, 100, "m/s", 0.05);
    checkList(w.anglesDeg, "--angles", -360, 360, "deg", 0.01, 360);
    checkFinite(w.azimuthDeg, "--azimuth", -360, 360, "deg");
    if (w.budgetElevationDeg) {
        checkFinite(*w.budgetElevationDeg, "--budget-elevation", 0, 90, "deg");
        if (std::none_of(w.elevationsDeg.begin(), w.elevationsDeg.end(),
                         [&](double e) { return std::fabs(e - *w.budgetElevationDeg) <= 0.01; }))
            throw InputError("", "--budget-elevation",
                             num(*w.budgetElevationDeg) + " deg is not one of --elevations (" + prose(w.elevationsDeg) +
                                 "): the budget table needs cases there");
    }
    if (!(w.durationS > 0)) throw InputError("", "--duration", "must be positive (s)");
    if (!(w.settlingS >= 0) || w.settlingS >= w.durationS)
        throw InputError("", "--settling", "must be at least 0 and shorter than --duration (" + num(w.durationS) + " s)");
    std::ostringstream windModel;   // the wind-model keys given, in the order of docs/case-format.md
    if (w.field) windModel << "    field: " << *w.field << "\n";
    if (w.profile) windModel << "    profile: " << *w.profile << "\n";
    if (w.roughnessLengthM) windModel << "    roughness_length_m: " << num(*w.roughnessLengthM) << "\n";
    if (w.lengthScaleLaw) windModel << "    length_scale_law: " << *w.lengthScaleLaw << "\n";
    if (w.shearFluctuations) windModel << "    shear_fluctuations: " << (*w.shearFluctuations ? "true" : "false") << "\n";
    std::ostringstream t;
    t << "# Written by `boresight wind sweep`: wind-loaded tracking, elevation x wind speed x angle of attack.\n"
      << "campaign: wind-sweep\n"
      << "description: >-\n  Wind sweep: tracking at EL " << prose(w.elevationsDeg) << " deg in synthetic " << w.spectrum
      << " wind of RMS horizontal speed " << prose(w.speedsMs) << " m/s at angles of attack " << prose(w.anglesDeg)
      << " deg, " << num(w.durationS) << " s per case (statistics after " << num(w.settlingS) << " s), seed " << w.seed
      << windModelProse(w) << (s.solver == "modal" ? ", modal solver" : "") << ".\n"
      << "base:\n" << baseHeader(s)
      << "  type: tracking\n"
      << "  pose: {azimuth_deg: " << num(w.azimuthDeg) << ", elevation_deg: " << num(w.elevationsDeg.front()) << "}\n"
      << "  duration_s: " << num(w.durationS) << "\n"
      << "  settling_s: " << num(w.settlingS) << "\n"
      << "  seed: " << w.seed << "\n"
      << "  output: {frames_hz: 0}\n"
      << "  wind:\n    source: synthetic\n    speed_ms: " << num(w.speedsMs.front())
      << "\n    angle_of_attack_deg: " << num(w.anglesDeg.front()) << "\n    spectrum: " << w.spectrum << "\n"
      << windModel.str()
      << "axes:\n"
      << "  pose.elevation_deg: " << list(w.elevationsDeg) << "\n"
      << "  wind.speed_ms: " << list(w.speedsMs) << "\n"
      << "  wind.angle_of_attack_deg: " << list(w.anglesDeg) << "\n"
      << "case_name: \"wind-el{pose.elevation_deg}-v{wind.speed_ms}-aoa{wind.angle_of_attack_deg}\"\n";
    return t.str();
}

std::string scanSweepText(const StudyOptions& s, const ScanSweepOptions& o) {
    if (s.solver == "modal")
        throw InputError("", "--solver",
                         "the modal solver is linear about one pose, and a scan moves the axes through large angles: "
                         "scan sweeps run with the nonlinear solver (docs/modal.md, \"Validity\")");
    checkList(o.elevationsDeg, "--elevations", 0, 90, "deg", 0.01);
    checkFinite(o.azimuthDeg, "--azimuth", -360, 360, "deg");
    checkFinite(o.plotElevationDeg, "--plot-elevation", 0, 90, "deg");
    if (o.durationS && !(*o.durationS > 0)) throw InputError("", "--duration", "must be positive (s)");
    if (!(o.settlingS >= 0) || (o.durationS && o.settlingS >= *o.durationS))
        throw InputError("", "--settling", "must be at least 0 and shorter than --duration (" +
                                                 num(o.durationS.value_or(0)) + " s)");
    std::ostringstream t;
    t << "# Written by `boresight scan sweep`: the Lissajous-daisy over elevation, feedforward off and on.\n"
      << "campaign: scan-sweep\n"
      << "description: >-\n  Scan sweep: the Lissajous-daisy (5 x 10 deg, 12 repetitions precessing by 15 deg, "
         "3 deg/s and 1 deg/s^2 on the sky) at EL "
      << prose(o.elevationsDeg) << " deg without and with feedforward, "
      << (o.durationS ? "the first " + num(*o.durationS) + " s" : std::string("the whole pattern"))
      << " (statistics after " << num(o.settlingS) << " s).\n"
      << "base:\n" << baseHeader(s)
      << "  type: scan\n"
      << "  pose: {azimuth_deg: " << num(o.azimuthDeg) << ", elevation_deg: " << num(o.elevationsDeg.front()) << "}\n";
    if (o.durationS) t << "  duration_s: " << num(*o.durationS) << "\n";
    t << "  settling_s: " << num(o.settlingS) << "\n"
      << "  scan:\n"
         "    pattern: lissajous_daisy\n"
         "    amplitude_xel_deg: 5\n"
         "    amplitude_el_deg: 10\n"
         "    frequency_xel: 2\n"
         "    frequency_el: 1\n"
         "    phase_deg: 0\n"
         "    precession_deg: 15\n"
         "    repetitions: 12\n"
         "    ramp_s: auto\n"
         "    limits: {speed_deg_s: 3, acceleration_deg_s2: 1}\n"
         "    feedforward: false\n"
      << "axes:\n"
      << "  pose.elevation_deg: " << list(o.elevationsDeg) << "\n"
      << "  scan.feedforward: [false, true]\n"
      << "case_name: \"scan-daisy-el{pose.elevation_deg}-ff{scan.feedforward}\"\n";
    return t.str();
}

Table scanLayoutTable(const std::vector<CaseRow>& rows) {
    const std::vector<ScanCell> cells = scanCells(rows);
    const std::vector<double> els = elevationsOf(cells);
    std::set<int> ffs;
    for (const auto& c : cells) ffs.insert(c.ff);
    Table t;
    t.id = "scan_layout";
    t.title = "Scan-induced pointing error: quantity x axis x elevation";
    t.caption = "Dynamic PE (RMS about the mean over the statistics window) of the Lissajous-daisy scan, arcsec: the "
                "total line-of-sight error, the position-control contribution (encoder minus command) and the residual "
                "(total minus control, formed in the time domain before the RMS), for each centre elevation, "
                "without and with velocity and acceleration feedforward; then the total and the residual after the "
                "pointing model (the gravity sag at each sample's commanded elevation removed, docs/pointing.md; "
                "n/a for cases run before it).";
    for (const char* h : {"quantity", "axis", "feedforward"}) t.header.push_back(h);
    for (double el : els) t.header.push_back("EL " + num(el) + " deg [arcsec]");
    for (int q = 0; q < kQuantityCount; ++q)
        for (int a = 0; a < 2; ++a)
            for (int ff : ffs) {
                std::vector<Cell> row = {textCell(kQuantities[q]), textCell(kAxisName[a]), textCell(ffText(ff))};
                for (double el : els) {
                    const ScanCell* c = findCell(cells, el, ff);
                    row.push_back(c ? numberCell(c->v[q][a], 3) : textCell("n/a"));
                }
                t.rows.push_back(row);
            }
    return t;
}

Table feedforwardGainTable(const std::vector<CaseRow>& rows) {
    const std::vector<ScanCell> cells = scanCells(rows);
    Table t;
    t.id = "scan_feedforward";
    t.title = "What feedforward gains on the scan";
    t.caption = "Dynamic PE (arcsec) without and with feedforward and the factor off / on (> 1: feedforward reduces "
                "the error), per axis and centre elevation.";
    for (const char* h : {"axis", "EL [deg]", "control off", "control on", "control off/on", "total off", "total on",
                          "total off/on", "residual off", "residual on"})
        t.header.push_back(h);
    for (int a = 0; a < 2; ++a)
        for (double el : elevationsOf(cells)) {
            const ScanCell* off = findCell(cells, el, 0);
            const ScanCell* on = findCell(cells, el, 1);
            if (!off || !on) continue;
            t.rows.push_back({textCell(kAxisName[a]), numberCell(el, 1), numberCell(off->v[1][a], 3),
                              numberCell(on->v[1][a], 3), numberCell(off->v[1][a] / on->v[1][a], 1),
                              numberCell(off->v[0][a], 3), numberCell(on->v[0][a], 3),
                              numberCell(off->v[0][a] / on->v[0][a], 1), numberCell(off->v[2][a], 3),
                              numberCell(on->v[2][a], 3)});
        }
    return t;
}

StudyResult runWindSweep(const StudyOptions& s, const WindSweepOptions& w) {
    const std::string text = windSweepText(s, w);
    ReportOptions ro;
    ro.budget = w.budget;
    ro.budgetElevationDeg = w.budgetElevationDeg.value_or(20.0);
    return runStudy(text, s, ro, [&](const std::vector<CaseRow>& rows, ReportOptions& r) {
        std::ostringstream md;
        md << "## Wind sweep\n\nTracking at EL " << prose(w.elevationsDeg) << " deg, azimuth " << num(w.azimuthDeg)
           << " deg, in synthetic " << w.spectrum << " wind (seed " << w.seed << windModelProse(checkWindModel(w))
           << ") of RMS horizontal speed "
           << prose(w.speedsMs) << " m/s at angles of attack " << prose(w.anglesDeg) << " deg: " << rows.size()
           << " cases of " << num(w.durationS) << " s, statistics after " << num(w.settlingS)
           << " s. The sweep file is [campaign/sweep.yaml](campaign/sweep.yaml); every run is in campaign/runs/. "
              "Rerunning the same command resumes; the figures below come from the results database.";
        if (s.solver == "modal")
            md << " Every case ran with the **modal solver** (the linear modal model at the case's pose, "
                  "docs/modal.md); `boresight verify` compares a case with the nonlinear run.";
        md << "\n";
        r.leadMarkdown = md.str();
    });
}

StudyResult runScanSweep(const StudyOptions& s, const ScanSweepOptions& o) {
    const std::string text = scanSweepText(s, o);
    return runStudy(text, s, ReportOptions{}, [&](const std::vector<CaseRow>& rows, ReportOptions& r) {
        std::ostringstream md;
        md << "## Scan sweep\n\nThe Lissajous-daisy scan (docs/scans.md) at EL " << prose(o.elevationsDeg)
           << " deg without and with feedforward: " << rows.size()
           << " cases. The sweep file is [campaign/sweep.yaml](campaign/sweep.yaml); every run is in campaign/runs/.\n\n";
        // Time plots at the elevation nearest the plot elevation.
        const CaseRow* best[2] = {nullptr, nullptr};
        for (const CaseRow& row : rows) {
            if (row.status != CaseStatus::Done || !row.elevationDeg || !row.scanFeedforward || row.runDir.empty()) continue;
            const CaseRow*& b = best[*row.scanFeedforward ? 1 : 0];
            if (!b || std::fabs(*row.elevationDeg - o.plotElevationDeg) < std::fabs(*b->elevationDeg - o.plotElevationDeg))
                b = &row;
        }
        for (int ff = 0; ff < 2 && s.plots; ++ff) {
            if (!best[ff]) continue;
            const std::string el = num(*best[ff]->elevationDeg);
            const std::string stem = "scan_el" + el + "_ff-" + ffText(ff) + "_pe";
            const std::string title = "Lissajous-daisy scan at EL " + el + " deg, feedforward " + ffText(ff);
            try {
                fs::create_directories(fs::path(r.outDir) / "plots");
                viz::writePointingPlot(sim::readRunDirectory((fs::path(r.campaignDir) / best[ff]->runDir).string()),
                                       title, (fs::path(r.outDir) / "plots" / stem).string());
                md << "![" << title << "](plots/" << stem << ".png)\n\n";
            } catch (const std::exception& e) {
                md << "> Time plot left out: " << e.what() << "\n\n";
            }
        }
        r.leadMarkdown = md.str();
        r.leadTables = {scanLayoutTable(rows)};
        Table gain = feedforwardGainTable(rows);
        if (!gain.empty()) r.leadTables.push_back(gain);
    });
}

// --- sensitivity -------------------------------------------------------------------

std::string sensitivitySweepText(const sim::CaseSpec& c, const sim::SensitivityOptions& o) {
    const std::vector<sim::SensitivityVariant> variants = sim::sensitivityVariants(o);   // checks step and params
    if (c.file.empty()) throw InputError("", "CASE", "a sensitivity campaign needs the case as a file");
    YAML::Emitter e;
    e << YAML::BeginMap;
    e << YAML::Key << "campaign" << YAML::Value << YAML::DoubleQuoted << "sensitivity-" + c.name;
    e << YAML::Key << "description" << YAML::Value << YAML::DoubleQuoted
      << "boresight sensitivity of " + c.name + ": the case as it is and each parameter scaled by 1 -+ " +
             formatShortest(o.step) + " (" + sim::solverName(o.solver) + " solver)";
    e << YAML::Key << "base" << YAML::Value << YAML::DoubleQuoted << fs::absolute(c.file).lexically_normal().string();
    e << YAML::Key << "cases" << YAML::Value << YAML::BeginSeq;
    for (const sim::SensitivityVariant& v : variants) {
        e << YAML::BeginMap;
        e << YAML::Key << "label" << YAML::Value
          << (v.param < 0 ? std::string("base")
                          : "p" + std::to_string(v.param + 1) + (v.factor < 1 ? "-down" : "-up"));
        if (!v.override.empty()) e << YAML::Key << "overrides" << YAML::Value << YAML::DoubleQuoted << v.override;
        if (!v.controlOverride.empty()) {
            // A case key (not appended like overrides): the case's own list plus the scaling.
            e << YAML::Key << "control_overrides" << YAML::Value << YAML::BeginSeq;
            for (const std::string& o1 : c.controlOverrides) e << YAML::DoubleQuoted << o1;
            e << YAML::DoubleQuoted << v.controlOverride << YAML::EndSeq;
        }
        e << YAML::Key << "solver" << YAML::Value << sim::solverName(o.solver);
        // The shortest text that reads back as the same double.
        if (o.durationS) e << YAML::Key << "duration_s" << YAML::Value << formatShortest(*o.durationS);
        e << YAML::EndMap;
    }
    e << YAML::EndSeq << YAML::EndMap;
    return std::string(e.c_str()) + "\n";
}

StudyValues runStudyValues(const std::string& sweepText, const std::string& caseDir, const StudyOptions& s,
                           const std::function<std::string(std::size_t)>& what) {
    // Runs of an earlier study of the case (other parameters) stay in the database unused
    // (--prune deletes them): the results are looked up by the ids of this sweep's cases.
    const StudyCampaign sc = prepareStudy(sweepText, s, caseDir, false);
    StudyValues res;
    res.exitCode = runStudyCampaign(sc, s);
    res.campaignDir = sc.cdir.string();
    if (res.exitCode == 130) return res;   // interrupted: rerun the same command to finish
    std::map<std::string, CaseRow> byId;
    {
        Database db(databasePath(sc.cdir).string(), true);
        for (CaseRow& r : db.loadCases()) byId[r.id] = std::move(r);
    }
    static const char* kColumns[sim::kSpectrumChannels] = {"pe_xel_dynamic",      "pe_el_dynamic",
                                                           "control_xel_dynamic", "control_el_dynamic",
                                                           "residual_xel_dynamic", "residual_el_dynamic"};
    std::vector<std::array<double, sim::kSpectrumChannels>> values;
    for (std::size_t k = 0; k < sc.sweep.cases.size(); ++k) {
        const SweepCase& sc1 = sc.sweep.cases[k];
        auto it = byId.find(sc1.id);
        if (it == byId.end() || it->second.status != CaseStatus::Done)
            throw RunError(what(k) + ": " +
                           (it == byId.end() ? std::string("not in the results database")
                                             : it->second.runStatus + ": " + it->second.error) +
                           " (campaign folder " + sc.cdir.string() + "; the same command retries it)");
        std::array<double, sim::kSpectrumChannels> v{};
        for (int ch = 0; ch < sim::kSpectrumChannels; ++ch) {
            const std::optional<double> f = it->second.figure(kColumns[ch]);
            v[static_cast<std::size_t>(ch)] = f ? units::arcsecToRad(*f) : std::nan("");
        }
        values.push_back(v);
    }
    res.values = std::move(values);
    res.cases = sc.sweep.cases;
    return res;
}

SensitivityStudyResult runSensitivityStudy(const sim::CaseSpec& c, const sim::SensitivityOptions& o,
                                           const StudyOptions& s) {
    const std::string text = sensitivitySweepText(c, o);
    const std::vector<sim::SensitivityVariant> variants = sim::sensitivityVariants(o);
    const StudyValues v = runStudyValues(text, fs::absolute(c.file).parent_path().string(), s,
                                         [&](std::size_t k) { return c.name + " with " + variants.at(k).what; });
    SensitivityStudyResult res;
    res.exitCode = v.exitCode;
    res.campaignDir = v.campaignDir;
    if (!v.values) return res;
    if (v.values->size() != variants.size())
        throw std::logic_error("sensitivity sweep: " + std::to_string(v.values->size()) + " cases for " +
                               std::to_string(variants.size()) + " runs");
    res.result = sim::assembleSensitivity(c.name, o, *v.values);
    return res;
}

}  // namespace boresight::campaign
