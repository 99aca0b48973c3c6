#include "src/campaign/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "src/common/format.hpp"
#include "controllers/control_config.hpp"
#include "controllers/control_overrides.hpp"
#include "src/campaign/database.hpp"
#include "src/campaign/folder.hpp"
#include "src/campaign/sweep.hpp"
#include "src/campaign/table.hpp"
#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/utc_time.hpp"
#include "src/common/units.hpp"
#include "src/linear/loop_analysis.hpp"
#include "src/linear/loop_report.hpp"
#include "src/model/builder.hpp"
#include "src/model/parser.hpp"
#include "src/sim/contributions.hpp"
#include "src/sim/modal_run.hpp"
#include "src/sim/prepare.hpp"
#include "src/sim/run_directory.hpp"
#include "viz/plot.hpp"
#include "viz/run_plots.hpp"

namespace fs = std::filesystem;

namespace boresight::campaign {
namespace {

constexpr double kElevationTolDeg = 0.01;   // cases at "the same" elevation
constexpr double kSpeedTolMs = 0.05;        // cases at "the same" wind speed

/// A done case with its figures (arcsec) and parsed parameters.
struct Rec {
    const CaseRow* row = nullptr;
    nlohmann::json params;
    double el = 0, az = 0;
    std::optional<double> speed, aoa;
    double pe[2]{}, ctrl[2]{}, resid[2]{};   // dynamic XEL, EL
    double pePeak[2]{};
    double peStatic[2]{};
    double peCorrected[2]{}, peCorrectedStatic[2]{};   // after the pointing model: dynamic, static
    double combined() const { return std::hypot(pe[0], pe[1]); }
};

double fig(const CaseRow& r, const std::string& col) { return r.figure(col).value_or(std::nan("")); }

Rec makeRec(const CaseRow& r) {
    Rec x;
    x.row = &r;
    x.params = nlohmann::json::parse(r.parameters, nullptr, false);
    if (x.params.is_discarded() || !x.params.is_object()) x.params = nlohmann::json::object();
    x.el = r.elevationDeg.value_or(std::nan(""));
    x.az = r.azimuthDeg.value_or(0.0);
    x.speed = r.windSpeedMs;
    x.aoa = r.windAoaDeg;
    const char* coords[2] = {"xel", "el"};
    for (int k = 0; k < 2; ++k) {
        const std::string c = coords[k];
        x.pe[k] = fig(r, "pe_" + c + "_dynamic");
        x.ctrl[k] = fig(r, "control_" + c + "_dynamic");
        x.resid[k] = fig(r, "residual_" + c + "_dynamic");
        x.pePeak[k] = fig(r, "pe_" + c + "_peak");
        x.peStatic[k] = fig(r, "pe_" + c + "_static");
        x.peCorrected[k] = fig(r, "pe_corrected_" + c + "_dynamic");
        x.peCorrectedStatic[k] = fig(r, "pe_corrected_" + c + "_static");
    }
    return x;
}

std::string valueText(const nlohmann::json& v) {
    if (v.is_string()) return v.get<std::string>();
    return v.dump();
}

/// Variant of a case: its sweep and the parameters other than `dims`.
std::pair<std::string, nlohmann::json> variantOf(const Rec& r, const std::set<std::string>& dims) {
    nlohmann::json rest = nlohmann::json::object();
    for (auto it = r.params.begin(); it != r.params.end(); ++it)
        if (!dims.count(it.key())) rest[it.key()] = it.value();
    return {r.row->group + "|" + rest.dump(), rest};
}

struct Variant {
    std::string key, group, label;
    nlohmann::json rest;
    std::vector<const Rec*> recs;
};

/// Group records into variants; labels name the sweep only when several appear.
std::vector<Variant> variants(const std::vector<const Rec*>& recs, const std::set<std::string>& dims) {
    std::vector<Variant> out;
    std::map<std::string, std::size_t> index;
    for (const Rec* r : recs) {
        auto [key, rest] = variantOf(*r, dims);
        auto it = index.find(key);
        if (it == index.end()) {
            index[key] = out.size();
            out.push_back({key, r->row->group, "", rest, {}});
            it = index.find(key);
        }
        out[it->second].recs.push_back(r);
    }
    std::set<std::string> groups;
    for (const auto& v : out) groups.insert(v.group);
    for (auto& v : out) {
        std::string l = groups.size() > 1 ? v.group : "";
        for (auto it = v.rest.begin(); it != v.rest.end(); ++it)
            l += (l.empty() ? "" : ", ") + it.key() + "=" + valueText(it.value());
        v.label = l;
    }
    return out;
}

bool anyLabel(const std::vector<Variant>& vs) {
    return std::any_of(vs.begin(), vs.end(), [](const Variant& v) { return !v.label.empty(); });
}

std::vector<double> distinctSorted(std::vector<double> v, double tol) {
    std::sort(v.begin(), v.end());
    std::vector<double> out;
    for (double x : v)
        if (std::isfinite(x) && (out.empty() || x - out.back() > tol)) out.push_back(x);
    return out;
}

struct Stat {
    double mean = std::nan(""), min = std::nan(""), max = std::nan("");
    int n = 0;
};

template <class F>
Stat stat(const std::vector<const Rec*>& rs, F get) {
    Stat s;
    double sum = 0;
    for (const Rec* r : rs) {
        const double v = get(*r);
        if (!std::isfinite(v)) continue;
        sum += v;
        s.min = s.n ? std::min(s.min, v) : v;
        s.max = s.n ? std::max(s.max, v) : v;
        ++s.n;
    }
    if (s.n) s.mean = sum / s.n;
    return s;
}

std::string fmt(const char* f, double v) { return formatPrintf(f, v); }

// --- output --------------------------------------------------------------------------

class Writer {
public:
    Writer(const fs::path& out, ReportResult& res) : out_(out), res_(res) {}

    /// Write a table in three formats and add it to report.md.
    void table(const Table& t, std::ostringstream& md) {
        const fs::path dir = out_ / "tables";
        fs::create_directories(dir);
        writeFileAtomic(dir / (t.id + ".md"), "## " + t.title + "\n\n" + toMarkdown(t) + "\n" + t.caption + "\n");
        writeFileAtomic(dir / (t.id + ".csv"), toCsv(t));
        writeFileAtomic(dir / (t.id + ".tex"), toLatex(t));
        for (const char* ext : {".md", ".csv", ".tex"}) res_.files.push_back("tables/" + t.id + ext);
        md << "## " << t.title << "\n\n" << toMarkdown(t) << "\n" << t.caption << "\n\n"
           << "Files: [tables/" << t.id << ".csv](tables/" << t.id << ".csv), [tables/" << t.id << ".tex](tables/"
           << t.id << ".tex) (booktabs).\n\n";
    }
    void file(const std::string& rel, const std::string& content) {
        writeFileAtomic(out_ / rel, content);
        res_.files.push_back(rel);
    }
    const fs::path& dir() const { return out_; }
    ReportResult& result() { return res_; }

private:
    fs::path out_;
    ReportResult& res_;
};

void note(ReportResult& res, std::ostringstream& md, const std::string& text) {
    res.notes.push_back(text);
    md << "> " << text << "\n\n";
}

// --- control characteristics -----------------------------------------------------

void controlTable(const std::vector<CaseRow>& rows, const std::string& sweepFile, const std::string& sweepDir,
                  Writer& w, std::ostringstream& md) {
    struct Structure {
        std::string label, modelPath, controlPath;
        std::vector<std::string> overrides, controlOverrides;
        std::vector<double> elevations;
        double azimuthDeg = 0;
        std::string error;
    };
    std::map<std::string, Structure> structs;
    std::vector<std::string> order;
    const std::string base = sweepFile.empty() ? "sweep" : fs::path(sweepFile).filename().string();
    for (const CaseRow& r : rows) {
        if (!r.elevationDeg) continue;
        try {
            sim::CaseSpec c = parseCaseText(r.caseYaml, (fs::path(sweepDir) / (base + "#" + r.id)).string(), sweepDir);
            nlohmann::json key = {c.modelPath, c.controlPath, c.overrides, c.controlOverrides};
            const std::string k = key.dump();
            if (!structs.count(k)) {
                Structure s;
                s.modelPath = c.modelPath;
                s.controlPath = c.controlPath;
                s.overrides = c.overrides;
                s.controlOverrides = c.controlOverrides;
                s.azimuthDeg = r.azimuthDeg.value_or(0.0);
                s.label = fs::path(c.modelPath).filename().string();
                for (const auto& o : c.overrides) s.label += " " + o;
                for (const auto& o : c.controlOverrides) s.label += " control:" + o;
                structs[k] = s;
                order.push_back(k);
            }
            structs[k].elevations.push_back(*r.elevationDeg);
        } catch (const InputError&) {
            // an invalid case has no structure to analyse
        }
    }
    if (structs.empty()) {
        note(w.result(), md, "Control characteristics: no valid case with a pose, nothing to analyse.");
        return;
    }
    Table t;
    t.id = "control";
    t.title = "Control characteristics";
    t.caption =
        "Position loop of each axis opened at the position-control level on the linearised flexible model at the "
        "static equilibrium of each elevation (other axis closed; src/linear/loop_analysis.hpp analyzeAxisLoop, the "
        "same analysis as `boresight margins`): phase margin and gain margin of the open loop, -3 dB bandwidth of the "
        "closed-loop reference-to-encoder response. Computed by the report from each distinct model, controller and "
        "override set of the campaign's cases.";
    const bool several = structs.size() > 1;
    if (several) t.header.push_back("structure");
    for (const char* h : {"axis", "EL [deg]"}) t.header.push_back(h);
    for (const linear::MarginMetric& m : linear::marginMetrics()) t.header.push_back(m.name + " [" + m.unit + "]");
    for (const std::string& k : order) {
        Structure& s = structs[k];
        try {
            const model::ModelSpec spec = model::loadModel(s.modelPath, s.overrides, "case overrides");
            const control::ControlConfig control =
                control::loadControlConfig(s.controlPath, s.controlOverrides, "case control_overrides");
            auto sys = model::buildSystem(spec);
            linear::LoopAnalysisOptions lo;
            lo.points = 10;
            const linear::MarginsTable margins = linear::calcMarginsTable(
                *sys, control, distinctSorted(s.elevations, kElevationTolDeg), s.azimuthDeg, lo);
            for (std::size_t i = 0; i < margins.elevationsDeg.size(); ++i) {
                for (const char* axis : {"az", "el"}) {
                    std::vector<Cell> row;
                    if (several) row.push_back(textCell(s.label));
                    row.push_back(textCell(std::string(axis) == "az" ? "AZ" : "EL"));
                    row.push_back(numberCell(margins.elevationsDeg[i], 1));
                    for (const linear::MarginMetric& m : linear::marginMetrics())
                        row.push_back(numberCell(m.get(margins.at(axis, i)), m.decimals));
                    t.rows.push_back(row);
                }
            }
        } catch (const std::exception& e) {
            note(w.result(), md, "Control characteristics of " + s.label + " not computed: " + e.what());
        }
    }
    if (!t.empty()) w.table(t, md);
}

// --- wind ----------------------------------------------------------------------------

const std::set<std::string> kWindDims = {"pose.elevation_deg", "pose.azimuth_deg", "wind.speed_ms",
                                         "wind.angle_of_attack_deg", "seed", "wind.seed"};

/// Records of one variant at (elevation, speed).
std::vector<const Rec*> at(const Variant& v, double el, double speed) {
    std::vector<const Rec*> out;
    for (const Rec* r : v.recs)
        if (std::fabs(r->el - el) <= kElevationTolDeg && std::fabs(*r->speed - speed) <= kSpeedTolMs) out.push_back(r);
    return out;
}

void windTables(const std::vector<Rec>& recs, const ReportOptions& o, Writer& w, std::ostringstream& md) {
    std::vector<const Rec*> wind;
    for (const Rec& r : recs)
        if (r.speed && r.row->caseType == "tracking" && std::isfinite(r.el)) wind.push_back(&r);
    if (wind.empty()) {
        note(w.result(), md,
             "Wind tables and plots: the campaign has no completed tracking case with wind (wind.speed_ms), so they are "
             "left out.");
        return;
    }
    const std::vector<Variant> vs = variants(wind, kWindDims);
    const bool labelled = anyLabel(vs);
    std::vector<double> allSpeeds;
    for (const Rec* r : wind) allSpeeds.push_back(*r->speed);
    allSpeeds = distinctSorted(allSpeeds, kSpeedTolMs);
    const double want = o.speedMs.value_or(9.0);
    const double chosen = *std::min_element(allSpeeds.begin(), allSpeeds.end(), [&](double a, double b) {
        return std::fabs(a - want) < std::fabs(b - want);
    });
    std::string speedNote = fmt("%.3g", chosen) + " m/s";
    if (std::fabs(chosen - want) > kSpeedTolMs)
        speedNote += " (the simulated speed nearest to the " + std::string(o.speedMs ? "requested " : "default ") +
                     fmt("%.3g", want) + " m/s)";

    // Per elevation at the chosen speed.
    Table t;
    t.id = "wind_pe";
    t.title = "Wind-induced pointing error per elevation at " + fmt("%.3g", chosen) + " m/s";
    t.caption = "Dynamic PE (RMS about the mean over the statistics window) of tracking cases with wind at " + speedNote +
                ", averaged (arithmetic mean) over the angles of attack simulated; XEL+EL is sqrt(XEL^2 + EL^2) per "
                "case, then averaged; 'worst' is the largest XEL+EL over the angles of attack. Control = encoder minus "
                "command, residual = PE minus control, formed in the time domain before the RMS (docs/campaigns.md).";
    if (labelled) t.header.push_back("variant");
    for (const char* h : {"EL [deg]", "angles", "PE XEL [arcsec]", "PE EL [arcsec]", "PE XEL+EL [arcsec]",
                          "worst XEL+EL [arcsec]", "control XEL [arcsec]", "control EL [arcsec]", "residual XEL [arcsec]",
                          "residual EL [arcsec]"})
        t.header.push_back(h);
    // All speeds (CSV for further work).
    Table all;
    all.id = "wind_pe_all";
    all.title = "Wind-induced dynamic pointing error, every elevation and wind speed";
    all.caption = "Mean, minimum and maximum over the angles of attack of the dynamic PE (arcsec) of the tracking cases "
                  "with wind.";
    if (labelled) all.header.push_back("variant");
    for (const char* h : {"EL [deg]", "wind [m/s]", "angles", "PE XEL mean", "PE XEL min", "PE XEL max", "PE EL mean",
                          "PE EL min", "PE EL max", "XEL+EL mean", "XEL+EL min", "XEL+EL max", "control XEL mean",
                          "control EL mean", "residual XEL mean", "residual EL mean"})
        all.header.push_back(h);

    auto pe0 = [](const Rec& r) { return r.pe[0]; };
    auto pe1 = [](const Rec& r) { return r.pe[1]; };
    auto comb = [](const Rec& r) { return r.combined(); };
    auto c0 = [](const Rec& r) { return r.ctrl[0]; };
    auto c1 = [](const Rec& r) { return r.ctrl[1]; };
    auto r0 = [](const Rec& r) { return r.resid[0]; };
    auto r1 = [](const Rec& r) { return r.resid[1]; };
    for (const Variant& v : vs) {
        std::vector<double> els, speeds;
        for (const Rec* r : v.recs) {
            els.push_back(r->el);
            speeds.push_back(*r->speed);
        }
        els = distinctSorted(els, kElevationTolDeg);
        speeds = distinctSorted(speeds, kSpeedTolMs);
        for (double el : els) {
            const auto rs = at(v, el, chosen);
            if (!rs.empty()) {
                std::vector<Cell> row;
                if (labelled) row.push_back(textCell(v.label));
                row.push_back(numberCell(el, 1));
                row.push_back(numberCell(static_cast<double>(rs.size()), 0));
                for (auto f : {stat(rs, pe0).mean, stat(rs, pe1).mean, stat(rs, comb).mean, stat(rs, comb).max,
                               stat(rs, c0).mean, stat(rs, c1).mean, stat(rs, r0).mean, stat(rs, r1).mean})
                    row.push_back(numberCell(f, 4));
                t.rows.push_back(row);
            }
            for (double sp : speeds) {
                const auto ss = at(v, el, sp);
                if (ss.empty()) continue;
                std::vector<Cell> row;
                if (labelled) row.push_back(textCell(v.label));
                row.push_back(numberCell(el, 1));
                row.push_back(numberCell(sp, 2));
                row.push_back(numberCell(static_cast<double>(ss.size()), 0));
                const Stat a = stat(ss, pe0), b = stat(ss, pe1), c = stat(ss, comb);
                for (double f : {a.mean, a.min, a.max, b.mean, b.min, b.max, c.mean, c.min, c.max, stat(ss, c0).mean,
                                 stat(ss, c1).mean, stat(ss, r0).mean, stat(ss, r1).mean})
                    row.push_back(numberCell(f, 4));
                all.rows.push_back(row);
            }
        }
    }
    if (!t.empty()) w.table(t, md);
    w.table(all, md);

    // Budget at the budget elevation.
    Table b;
    b.id = "budget";
    b.title = "Tracking-stability budget at EL " + fmt("%.3g", o.budgetElevationDeg) + " deg";
    b.caption = "Achieved = dynamic PE XEL+EL (sqrt(XEL^2 + EL^2)) of the tracking cases with wind at EL " +
                fmt("%.3g", o.budgetElevationDeg) +
                " deg, mean and worst over the angles of attack; margin = allocation / achieved (>= 1 meets the "
                "allocation). At a budget speed that was not simulated the achieved value is interpolated linearly in "
                "log(PE) against log(speed) between the nearest simulated speeds below and above (marked); outside the "
                "simulated speeds it is n/a.";
    if (labelled) b.header.push_back("variant");
    for (const char* h : {"wind [m/s]", "allocation [arcsec]", "achieved mean [arcsec]", "achieved worst [arcsec]",
                          "margin (mean)", "margin (worst)", "verdict", "source"})
        b.header.push_back(h);
    bool anyAtBudgetEl = false;
    for (const Variant& v : vs) {
        std::map<double, std::pair<double, double>> bySpeed;  // speed -> (mean, worst) of XEL+EL
        std::vector<double> speeds;
        for (const Rec* r : v.recs)
            if (std::fabs(r->el - o.budgetElevationDeg) <= kElevationTolDeg) speeds.push_back(*r->speed);
        speeds = distinctSorted(speeds, kSpeedTolMs);
        for (double sp : speeds) {
            const auto rs = at(v, o.budgetElevationDeg, sp);
            const Stat s = stat(rs, comb);
            if (s.n) bySpeed[sp] = {s.mean, s.max};
        }
        if (bySpeed.empty()) continue;
        anyAtBudgetEl = true;
        for (const BudgetPoint& bp : o.budget) {
            std::vector<Cell> row;
            if (labelled) row.push_back(textCell(v.label));
            row.push_back(numberCell(bp.speedMs, 1));
            row.push_back(numberCell(bp.allocationArcsec, 2));
            double mean = std::nan(""), worst = std::nan("");
            std::string source;
            auto exact = std::find_if(bySpeed.begin(), bySpeed.end(),
                                      [&](const auto& kv) { return std::fabs(kv.first - bp.speedMs) <= kSpeedTolMs; });
            if (exact != bySpeed.end()) {
                mean = exact->second.first;
                worst = exact->second.second;
                source = "simulated";
            } else {
                auto hi = bySpeed.upper_bound(bp.speedMs);
                if (hi != bySpeed.end() && hi != bySpeed.begin()) {
                    auto lo = std::prev(hi);
                    auto logInterp = [&](double a, double c) {
                        if (!(a > 0) || !(c > 0)) return std::nan("");
                        const double f = (std::log(bp.speedMs) - std::log(lo->first)) / (std::log(hi->first) - std::log(lo->first));
                        return std::exp(std::log(a) + f * (std::log(c) - std::log(a)));
                    };
                    mean = logInterp(lo->second.first, hi->second.first);
                    worst = logInterp(lo->second.second, hi->second.second);
                    source = "interpolated " + fmt("%.3g", lo->first) + "-" + fmt("%.3g", hi->first) + " m/s";
                } else {
                    source = "outside the simulated speeds";
                }
            }
            row.push_back(numberCell(mean, 4));
            row.push_back(numberCell(worst, 4));
            const double mm = bp.allocationArcsec / mean, mw = bp.allocationArcsec / worst;
            row.push_back(numberCell(mm, 2));
            row.push_back(numberCell(mw, 2));
            std::string verdict = "n/a";
            if (std::isfinite(mw) && mw >= 1) verdict = "meets";
            else if (std::isfinite(mm) && mm >= 1) verdict = "meets on average";
            else if (std::isfinite(mm)) verdict = "exceeds";
            row.push_back(textCell(verdict));
            row.push_back(textCell(source));
            b.rows.push_back(row);
        }
    }
    if (anyAtBudgetEl) w.table(b, md);
    else
        note(w.result(), md,
             "Budget comparison: no completed tracking case with wind at EL " + fmt("%.3g", o.budgetElevationDeg) +
                 " deg, so it is left out.");

    // Plots: PE against wind speed per elevation, mean and spread over the angles of attack.
    if (!o.plots) return;
    if (!viz::gnuplotAvailable()) {
        note(w.result(), md, "Plots left out: gnuplot is not installed (gnuplot-nox).");
        return;
    }
    fs::create_directories(w.dir() / "plots");
    int k = 0;
    md << "## Dynamic pointing error against wind speed\n\n";
    for (const Variant& v : vs) {
        ++k;
        std::vector<double> els;
        for (const Rec* r : v.recs) els.push_back(r->el);
        els = distinctSorted(els, kElevationTolDeg);
        viz::Figure fig;
        fig.title = "Wind-induced dynamic PE" + (v.label.empty() ? std::string() : " (" + v.label + ")") +
                    ": mean over angles of attack, band = min to max";
        const char* names[3] = {"XEL", "EL", "XEL+EL = sqrt(XEL^2+EL^2)"};
        for (int p = 0; p < 3; ++p) {
            bool positive = true;  // log scale when every value of the panel is positive
            for (const Rec* r : v.recs) positive = positive && (p == 2 ? r->combined() : r->pe[p]) > 0;
            viz::Panel pn;
            pn.title = std::string("dynamic PE ") + names[p];
            pn.xLabel = "wind speed [m/s]";
            pn.yLabel = "dynamic PE [arcsec]";
            pn.logY = positive;
            pn.legendPosition = "bottom right";
            for (double el : els) {
                viz::Series s;
                s.label = "EL " + fmt("%.3g", el) + " deg";
                s.style = viz::SeriesStyle::Band;
                std::vector<double> speeds;
                for (const Rec* r : v.recs)
                    if (std::fabs(r->el - el) <= kElevationTolDeg) speeds.push_back(*r->speed);
                for (double sp : distinctSorted(speeds, kSpeedTolMs)) {
                    const auto rs = at(v, el, sp);
                    const Stat st = p == 0 ? stat(rs, pe0) : p == 1 ? stat(rs, pe1) : stat(rs, comb);
                    if (!st.n) continue;
                    s.x.push_back(sp);
                    s.y.push_back(st.mean);
                    s.yLow.push_back(st.min);
                    s.yHigh.push_back(st.max);
                }
                if (s.x.size() == 1) s.style = viz::SeriesStyle::ErrorBars;  // a band of one point draws nothing
                if (!s.x.empty()) pn.series.push_back(s);
            }
            if (p == 2 && !o.budget.empty()) {
                viz::Series a;
                a.label = "allocation (EL " + fmt("%.3g", o.budgetElevationDeg) + ")";
                a.style = viz::SeriesStyle::Points;
                a.color = "#000000";
                for (const BudgetPoint& bp : o.budget) {
                    a.x.push_back(bp.speedMs);
                    a.y.push_back(bp.allocationArcsec);
                }
                pn.series.push_back(a);
            }
            // One speed only (or one x value in the panel): an x range around it, not an empty one.
            double xMin = INFINITY, xMax = -INFINITY;
            for (const viz::Series& ser : pn.series)
                for (double x : ser.x) xMin = std::min(xMin, x), xMax = std::max(xMax, x);
            if (std::isfinite(xMin) && xMax - xMin < 1e-9) pn.xRange = {{0.8 * xMin, 1.2 * xMax + 1e-9}};
            fig.panels.push_back(pn);
        }
        const std::string stem = vs.size() > 1 ? "wind_pe_vs_speed_" + std::to_string(k) : "wind_pe_vs_speed";
        try {
            viz::writeFigure(fig, (w.dir() / "plots" / stem).string());
            for (const char* ext : {".svg", ".png"}) w.result().files.push_back("plots/" + stem + ext);
            md << "![" << fig.title << "](plots/" << stem << ".svg)\n\n";
        } catch (const RunError& e) {
            note(w.result(), md, std::string("Plot left out: ") + e.what());
        }
    }
}

// --- scans ---------------------------------------------------------------------------

void scanTable(const std::vector<Rec>& recs, Writer& w, std::ostringstream& md) {
    std::vector<const Rec*> scans;
    for (const Rec& r : recs)
        if ((r.row->caseType == "scan" || r.row->caseType == "both") && std::isfinite(r.el)) scans.push_back(&r);
    if (scans.empty()) {
        note(w.result(), md, "Scan decomposition: the campaign has no completed scan case, so it is left out.");
        return;
    }
    const std::set<std::string> dims = {"pose.elevation_deg", "pose.azimuth_deg", "scan.feedforward", "scan.pattern",
                                        "wind.speed_ms", "wind.angle_of_attack_deg", "seed", "wind.seed"};
    const std::vector<Variant> vs = variants(scans, dims);
    const bool labelled = anyLabel(vs);
    const bool withWind = std::any_of(scans.begin(), scans.end(), [](const Rec* r) { return r->speed.has_value(); });
    Table t;
    t.id = "scan";
    t.title = "Scan decomposition";
    t.caption = "Dynamic PE (RMS about the mean) of the scan cases: total line-of-sight error, position-control "
                "contribution (encoder minus command) and residual (total minus control, formed in the time domain "
                "before the RMS, so it can exceed the total), per pattern, feedforward setting and centre elevation; "
                "means over cases sharing these (e.g. seeds). Peak = largest |PE| in the statistics window. 'After "
                "PM': the total after the pointing model (the repeatable gravity sag at the commanded elevation "
                "removed, docs/pointing.md).";
    if (labelled) t.header.push_back("variant");
    for (const char* h : {"pattern", "feedforward", "EL [deg]"}) t.header.push_back(h);
    if (withWind) t.header.push_back("wind [m/s]");
    for (const char* h : {"total XEL [arcsec]", "total EL [arcsec]", "after PM XEL [arcsec]", "after PM EL [arcsec]",
                          "control XEL [arcsec]", "control EL [arcsec]", "residual XEL [arcsec]",
                          "residual EL [arcsec]", "peak XEL [arcsec]", "peak EL [arcsec]"})
        t.header.push_back(h);
    for (const Variant& v : vs) {
        std::map<std::tuple<std::string, long long, int, long long>, std::vector<const Rec*>> groups;
        for (const Rec* r : v.recs) {
            const int ff = r->row->scanFeedforward ? (*r->row->scanFeedforward ? 1 : 0) : -1;
            const long long elKey = std::llround(r->el / kElevationTolDeg);
            const long long wKey = r->speed ? std::llround(*r->speed / kSpeedTolMs) : -1;
            groups[{r->row->scanPattern, elKey, ff, wKey}].push_back(r);
        }
        for (const auto& [key, rs] : groups) {
            std::vector<Cell> row;
            if (labelled) row.push_back(textCell(v.label));
            row.push_back(textCell(std::get<0>(key).empty() ? "-" : std::get<0>(key)));
            row.push_back(textCell(std::get<2>(key) < 0 ? "-" : std::get<2>(key) ? "on" : "off"));
            row.push_back(numberCell(rs.front()->el, 1));
            if (withWind) row.push_back(rs.front()->speed ? numberCell(*rs.front()->speed, 2) : textCell("-"));
            for (auto get : std::vector<std::function<double(const Rec&)>>{
                     [](const Rec& r) { return r.pe[0]; }, [](const Rec& r) { return r.pe[1]; },
                     [](const Rec& r) { return r.peCorrected[0]; }, [](const Rec& r) { return r.peCorrected[1]; },
                     [](const Rec& r) { return r.ctrl[0]; }, [](const Rec& r) { return r.ctrl[1]; },
                     [](const Rec& r) { return r.resid[0]; }, [](const Rec& r) { return r.resid[1]; },
                     [](const Rec& r) { return r.pePeak[0]; }, [](const Rec& r) { return r.pePeak[1]; }})
                row.push_back(numberCell(stat(rs, get).mean, 4));
            t.rows.push_back(row);
        }
    }
    w.table(t, md);
}

// --- tracking without wind ---------------------------------------------------------

void trackingTable(const std::vector<Rec>& recs, Writer& w, std::ostringstream& md) {
    Table t;
    t.id = "tracking";
    t.title = "Tracking cases without wind";
    t.caption = "Static PE (mean) and dynamic PE (RMS about the mean) with the control and residual contributions, per "
                "case (excitations, overrides and other parameters as listed). 'After PM': the static PE after the "
                "pointing model (the repeatable gravity sag removed, docs/pointing.md).";
    for (const char* h : {"case", "parameters", "EL [deg]", "static XEL [arcsec]", "static EL [arcsec]",
                          "static after PM XEL [arcsec]", "static after PM EL [arcsec]", "PE XEL [arcsec]", "PE EL [arcsec]", "control XEL [arcsec]", "control EL [arcsec]",
                          "residual XEL [arcsec]", "residual EL [arcsec]"})
        t.header.push_back(h);
    for (const Rec& r : recs) {
        if (r.row->caseType != "tracking" || r.speed) continue;
        std::string params;
        for (auto it = r.params.begin(); it != r.params.end(); ++it)
            params += (params.empty() ? "" : ", ") + it.key() + "=" + valueText(it.value());
        std::vector<Cell> row = {textCell(r.row->name), textCell(params.empty() ? "-" : params), numberCell(r.el, 1),
                                 numberCell(r.peStatic[0], 4), numberCell(r.peStatic[1], 4),
                                 numberCell(r.peCorrectedStatic[0], 4), numberCell(r.peCorrectedStatic[1], 4)};
        for (double f : {r.pe[0], r.pe[1], r.ctrl[0], r.ctrl[1], r.resid[0], r.resid[1]}) row.push_back(numberCell(f, 4));
        t.rows.push_back(row);
    }
    if (!t.empty()) w.table(t, md);
}

// --- one case: spectra and per-mode contributions -------------------------------

/// The row of the case named (or with the id) `which`; InputError naming the option if none or several.
const CaseRow& findReportCase(const std::vector<CaseRow>& rows, const ReportOptions& o) {
    std::vector<const CaseRow*> hits;
    for (const CaseRow& r : rows)
        if (r.id == o.spectraCase) return r;   // ids are unique
    for (const CaseRow& r : rows)
        if (r.name == o.spectraCase) hits.push_back(&r);
    if (hits.size() == 1) return *hits.front();
    if (hits.size() > 1)
        throw InputError("", o.caseOption,
                         "'" + o.spectraCase + "' names " + std::to_string(hits.size()) + " cases of campaign folder " +
                             o.campaignDir + "; give one's id (" + hits[0]->id + ", " + hits[1]->id + ", ...)");
    std::string some;
    for (std::size_t i = 0; i < rows.size() && i < 5; ++i) some += (i ? ", " : "") + rows[i].name;
    if (rows.size() > 5) some += ", ...";
    throw InputError("", o.caseOption,
                     "no case named '" + o.spectraCase + "' (or with that id) in campaign folder " + o.campaignDir +
                         (rows.empty() ? std::string(", which has no cases")
                                       : " (" + std::to_string(rows.size()) + " cases: " + some + ")"));
}

void caseSection(const CaseRow& row, const ReportOptions& o, const std::string& sweepFile, const std::string& sweepDir,
                 Writer& w, std::ostringstream& md) {
    md << "## Case " << row.name << ": spectra and per-mode contributions\n\n";
    if (row.status != CaseStatus::Done) {
        note(w.result(), md, "Case " + row.name + " (" + row.id + ") is " + caseStatusName(row.status) +
                                 ": its spectra and contributions are left out.");
        return;
    }
    const fs::path runDir = fs::path(o.campaignDir) / row.runDir;
    const std::string stem = "case_psd";
    md << "Run directory `" << row.runDir << "` (id " << row.id << "): dynamic PE XEL "
       << fmt("%.4g", fig(row, "pe_xel_dynamic")) << "\", EL " << fmt("%.4g", fig(row, "pe_el_dynamic"))
       << "\" (total), control " << fmt("%.4g", fig(row, "control_xel_dynamic")) << "\" / "
       << fmt("%.4g", fig(row, "control_el_dynamic")) << "\", residual " << fmt("%.4g", fig(row, "residual_xel_dynamic"))
       << "\" / " << fmt("%.4g", fig(row, "residual_el_dynamic")) << "\".\n\n";
    // Spectra: the run directory's data (/psd of timeseries.h5, the modes of summary.json) drawn here;
    // campaign workers do not draw psd.png.
    try {
        const sim::RunDirectory rd = sim::readRunDirectory(runDir.string());
        const sim::RunSpectra sp = rd.readSpectra();
        fs::create_directories(w.dir() / "plots");
        w.file("plots/" + stem + ".csv", readFile((runDir / "psd.csv").string()));
        if (sp.empty()) {
            note(w.result(), md, "Spectra of " + row.name + ": the statistics window holds too few samples, no plot.");
        } else if (!o.plots) {
            note(w.result(), md, "Spectra plot of " + row.name + " left out (--no-plots); the data: plots/" + stem +
                                     ".csv.");
        } else if (!viz::gnuplotAvailable()) {
            note(w.result(), md, "Spectra plot left out: gnuplot is not installed (gnuplot-nox).");
        } else {
            const std::string title = row.name + ": pointing error spectra over " + fmt("%.4g", rd.summary.statsStart) +
                                      "-" + fmt("%.4g", rd.summary.statsEnd) + " s";
            viz::writeSpectraPlot(sp, rd.summary.modes, title, (w.dir() / "plots" / stem).string());
            for (const char* ext : {".svg", ".png"}) w.result().files.push_back("plots/" + stem + ext);
            md << "![" << title << "](plots/" << stem << ".svg)\n\n"
               << "One-sided Welch PSD (solid) and cumulative RMS (dashed) of the total pointing error, its control "
                  "and its residual part, XEL and EL, over the statistics window; grey lines: the structure's "
                  "locked-rotor modes at the case pose (docs/case-format.md, \"Spectra\"). Data: [plots/"
               << stem << ".csv](plots/" << stem << ".csv) (arcsec).\n\n";
        }
    } catch (const std::exception& e) {
        note(w.result(), md, "Spectra of " + row.name + " left out: " + e.what());
    }
    // Contributions: the case run again with the modal solver.
    const std::string base = sweepFile.empty() ? "sweep" : fs::path(sweepFile).filename().string();
    try {
        const sim::CaseSpec c =
            parseCaseText(row.caseYaml, (fs::path(sweepDir) / (base + "#" + row.id)).string(), sweepDir);
        sim::PrepareOptions po;
        po.solver = sim::Solver::Modal;
        const sim::PreparedCase p = sim::prepareCase(c, po);
        sim::Contributions k;
        const sim::RunResult r = sim::simulateModal(p, {}, &k);
        if (!r.ok()) throw RunError("the modal run diverged: " + r.error);
        Table t;
        t.id = "contributions";
        t.title = "Per-mode contributions to the dynamic PE of " + row.name;
        t.caption =
            "The case run again with the modal solver (" + std::to_string(r.modal.modes) + " modes below " +
            fmt("%.4g", r.modal.cutoffHz) + " Hz, drives free; docs/modal.md, \"Per-mode contributions\"): dynamic PE "
            "XEL " + fmt("%.4g", units::radToArcsec(r.total.xel.dynamic)) + "\", EL " +
            fmt("%.4g", units::radToArcsec(r.total.el.dynamic)) +
            "\". share = cov(part, PE) / var(PE) over the statistics window: the shares of all parts add up to 100 % "
            "(each part's own variance plus half of its cross terms with every other part). own = var(part) / var(PE); "
            "100 % minus the sum of own is the cross terms (positive: parts that add up, negative: parts that cancel). "
            "Modes below " + fmt("%.3g", 100 * o.contributionMinShare) +
            " % in every column are summed in one row; every part in tables/contributions.json.";
        for (const char* h : {"part", "f [Hz]", "damping [%]", "dominant part and motion", "share XEL [%]",
                              "share EL [%]", "own XEL [%]", "own EL [%]"})
            t.header.push_back(h);
        for (const sim::ContributionRow& cr : sim::contributionRows(k, o.contributionMinShare)) {
            std::vector<Cell> cells = {textCell(cr.name), cr.mode ? numberCell(cr.frequencyHz, 3) : textCell(""),
                                       cr.mode ? numberCell(100 * cr.dampingRatio, 2) : textCell(""),
                                       textCell(cr.mode ? cr.motion : "")};
            for (double v : cr.value) cells.push_back(numberCell(100 * v, 1));
            t.rows.push_back(cells);
        }
        w.table(t, md);
        w.file("tables/contributions.json", sim::contributionsJson(row.name, r, k).dump(2) + "\n");
    } catch (const std::exception& e) {
        note(w.result(), md, "Per-mode contributions of " + row.name + " not computed: " + e.what());
    }
}

std::string resultsCsv(const std::vector<CaseRow>& rows) {
    std::vector<std::string> header = {"id", "name", "sweep", "status", "run_status", "attempts", "case_type",
                                       "elevation_deg", "azimuth_deg", "wind_speed_ms", "wind_aoa_deg", "scan_pattern",
                                       "scan_feedforward", "duration_s"};
    for (const auto& c : figureColumns()) header.push_back(c);
    for (const char* h : {"sim_s", "wall_s", "elapsed_s", "real_time_factor", "parameters", "run_dir", "error"})
        header.push_back(h);
    Table t;
    t.header = header;
    auto opt = [](const std::optional<double>& v) { return v ? Cell{"", *v} : textCell(""); };
    for (const CaseRow& r : rows) {
        std::vector<Cell> row = {textCell(r.id),         textCell(r.name),      textCell(r.group),
                                 textCell(caseStatusName(r.status)),     textCell(r.runStatus), numberCell(static_cast<double>(r.attempts), 0),
                                 textCell(r.caseType),   opt(r.elevationDeg),   opt(r.azimuthDeg),
                                 opt(r.windSpeedMs),     opt(r.windAoaDeg),     textCell(r.scanPattern),
                                 textCell(r.scanFeedforward ? (*r.scanFeedforward ? "true" : "false") : ""),
                                 opt(r.durationS)};
        for (std::size_t i = 0; i < figureColumns().size(); ++i) row.push_back(opt(i < r.figures.size() ? r.figures[i] : std::nullopt));
        for (const auto& v : {r.simS, r.wallS, r.elapsedS, r.realTimeFactor}) row.push_back(opt(v));
        row.push_back(textCell(r.parameters));
        row.push_back(textCell(r.runDir));
        row.push_back(textCell(r.error));
        t.rows.push_back(row);
    }
    return toCsv(t);
}

}  // namespace

std::vector<BudgetPoint> defaultBudget() { return {{3.5, 0.30}, {9.0, 2.0}, {15.0, 5.5}}; }

std::vector<BudgetPoint> parseBudget(const std::string& text, const std::string& option) {
    std::vector<BudgetPoint> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        const std::size_t colon = item.find(':');
        try {
            if (colon == std::string::npos) throw std::invalid_argument(item);
            std::size_t a = 0, b = 0;
            BudgetPoint p;
            p.speedMs = std::stod(item.substr(0, colon), &a);
            p.allocationArcsec = std::stod(item.substr(colon + 1), &b);
            if (a != colon || b != item.size() - colon - 1 || !(p.speedMs > 0) || !(p.allocationArcsec > 0))
                throw std::invalid_argument(item);
            out.push_back(p);
        } catch (const std::exception&) {
            throw InputError("", option, "expected SPEED:ALLOCATION pairs with positive numbers, e.g. "
                                         "3.5:0.30,9:2.0,15:5.5 (m/s : arcsec); got '" + item + "'");
        }
    }
    if (out.empty()) throw InputError("", option, "no allocations given");
    return out;
}

ReportResult writeReport(const ReportOptions& o) {
    const fs::path dbPath = databasePath(o.campaignDir);
    if (!fs::exists(dbPath)) throw InputError(o.campaignDir, "", "not a campaign folder (no campaign.sqlite)");
    Database db(dbPath.string(), true);
    const std::vector<CaseRow> rows = db.loadCases();
    const std::string campaign = db.getMeta("campaign").value_or("?");
    const std::string sweepFile = db.getMeta("sweep_file").value_or("");
    const std::string sweepDir = db.getMeta("sweep_dir").value_or(".");

    const CaseRow* spectraRow = o.spectraCase.empty() ? nullptr : &findReportCase(rows, o);  // before any output

    ReportResult res;
    const fs::path out = fs::absolute(o.outDir);
    fs::create_directories(out);
    Writer w(out, res);
    std::vector<Rec> recs;
    recs.reserve(rows.size());
    std::vector<const CaseRow*> failed;
    for (const CaseRow& r : rows) {
        ++res.cases;
        if (r.status == CaseStatus::Done) {
            ++res.done;
            recs.push_back(makeRec(r));
        } else if (r.status == CaseStatus::Failed) {
            ++res.failed;
            failed.push_back(&r);
        } else {
            ++res.pending;
        }
    }

    std::ostringstream md;
    md << "# Campaign report: " << campaign << "\n\n";
    if (auto d = db.getMeta("description"); d && !d->empty()) md << *d << "\n\n";
    md << "- campaign folder: `" << fs::absolute(o.campaignDir).lexically_normal().string() << "`\n"
       << "- sweep file: `" << sweepFile << "`\n"
       << "- cases: " << res.cases << " (" << res.done << " done, " << res.failed << " failed, " << res.pending
       << " not run yet)\n"
       << "- report written " << utcNow() << "; figures in arcsec, from the results database (only done cases)\n"
       << "- all cases with every figure: [results.csv](results.csv)\n\n";
    if (res.pending) note(res, md, "The campaign is not complete: the tables cover the " + std::to_string(res.done) + " done cases.");

    if (!o.leadMarkdown.empty()) md << o.leadMarkdown << "\n";
    for (const Table& t : o.leadTables) w.table(t, md);
    if (o.margins) controlTable(rows, sweepFile, sweepDir, w, md);
    else note(res, md, "Control characteristics left out (not requested: --no-margins, or a sweep run without --margins).");
    windTables(recs, o, w, md);
    scanTable(recs, w, md);
    trackingTable(recs, w, md);
    if (spectraRow) caseSection(*spectraRow, o, sweepFile, sweepDir, w, md);

    if (!failed.empty()) {
        md << "## Failed cases\n\n| id | name | status | attempts | error |\n|---|---|---|---:|---|\n";
        for (const CaseRow* r : failed) {
            std::string err = r->error.substr(0, r->error.find('\n'));
            if (err.size() > 200) err = err.substr(0, 197) + "...";
            for (auto& ch : err)
                if (ch == '|') ch = '/';
            md << "| " << r->id << " | " << r->name << " | " << r->runStatus << " | " << r->attempts << " | " << err
               << " |\n";
        }
        md << "\n";
    }
    w.file("results.csv", resultsCsv(rows));
    w.file("report.md", md.str());
    return res;
}

}  // namespace boresight::campaign
