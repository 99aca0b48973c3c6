#include "src/campaign/wind_sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "src/common/error.hpp"
#include "src/common/format.hpp"
#include "src/common/units.hpp"

namespace fs = std::filesystem;

namespace boresight::campaign {
namespace {

/// Values given once each, finite, in [lo, hi].
void checkValues(const std::vector<double>& v, const std::string& option, double lo, double hi, const char* unit) {
    if (v.empty()) throw InputError("", option, "give at least one value");
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (!std::isfinite(v[i]) || v[i] < lo || v[i] > hi)
            throw InputError("", option, formatShortest(v[i]) + " is out of range: values must lie in [" +
                                             formatShortest(lo) + ", " + formatShortest(hi) + "] " + unit);
        for (std::size_t k = 0; k < i; ++k)
            if (v[k] == v[i]) throw InputError("", option, formatShortest(v[i]) + " is given twice");
    }
}

/// sqrt(XEL^2 + EL^2) of the dynamic PE (the budget table's XEL+EL).
double combined(const std::array<double, sim::kSpectrumChannels>& v) { return std::hypot(v[0], v[1]); }

double elasticity(double down, double up, double step) {
    return down > 0 && up > 0 ? (std::log(up) - std::log(down)) / (std::log(1 + step) - std::log(1 - step))
                              : std::nan("");
}

BudgetValue budgetOf(const std::vector<std::array<double, sim::kSpectrumChannels>>& perAngle) {
    BudgetValue b;
    for (const auto& v : perAngle) {
        b.mean += combined(v) / static_cast<double>(perAngle.size());
        b.worst = std::max(b.worst, combined(v));
    }
    return b;
}

std::string fixedOrDash(double v, int digits) { return std::isfinite(v) ? formatFixed(v, digits, true) : "-"; }

}  // namespace

std::vector<std::size_t> WindSensitivityResult::ranking() const {
    std::vector<std::size_t> idx(params.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    auto key = [&](std::size_t p) {
        double m = 0;
        for (const WindSensitivitySpeed& s : speeds)
            if (std::isfinite(s.meanElasticity[p])) m = std::max(m, std::abs(s.meanElasticity[p]));
        return m;
    };
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return key(a) > key(b); });
    return idx;
}

std::string windSensitivitySweepText(const sim::CaseSpec& c, const sim::SensitivityOptions& o,
                                     const WindSensitivityOptions& w) {
    if (!c.wind) throw InputError(c.file, "--wind-sweep", "the case has no wind: section to sweep");
    if (c.type != sim::CaseType::Tracking)
        throw InputError(c.file, "--wind-sweep", "the budget value is of tracking cases in wind (type: tracking)");
    checkValues({w.elevationDeg}, "--budget-elevation", 0, 90, "deg");
    checkValues(w.speedsMs, "--speeds", 0.1, 100, "m/s");
    checkValues(w.anglesDeg, "--angles", -360, 360, "deg");
    // The single-case sweep (base = the case file, one explicit case per run)
    // with the budget cases as its other dimensions.
    YAML::Node n = YAML::Load(sensitivitySweepText(c, o));
    n["campaign"] = "sensitivity-wind-" + c.name;
    n["description"] = "boresight sensitivity --wind-sweep of " + c.name + ": the budget value at EL " +
                       formatShortest(w.elevationDeg) + " deg over the wind speeds and angles of attack, the case " +
                       "as it is and each parameter scaled by 1 -+ " + formatShortest(o.step) + " (" +
                       sim::solverName(o.solver) + " solver)";
    YAML::Node axes(YAML::NodeType::Map);
    YAML::Node el(YAML::NodeType::Sequence), sp(YAML::NodeType::Sequence), aoa(YAML::NodeType::Sequence);
    el.push_back(formatShortest(w.elevationDeg));
    for (double v : w.speedsMs) sp.push_back(formatShortest(v));
    for (double v : w.anglesDeg) aoa.push_back(formatShortest(v));
    axes["pose.elevation_deg"] = el;
    axes["wind.speed_ms"] = sp;
    axes["wind.angle_of_attack_deg"] = aoa;
    n["axes"] = axes;
    n["case_name"] = "{labels}";   // el20-v9-aoa0-base, el20-v9-aoa0-p1-down, ...
    YAML::Emitter e;
    e << n;
    return std::string(e.c_str()) + "\n";
}

WindSensitivityResult assembleWindSensitivity(
    const std::string& caseName, const sim::SensitivityOptions& o, const WindSensitivityOptions& w,
    const std::vector<std::vector<std::vector<std::array<double, sim::kSpectrumChannels>>>>& values) {
    const std::size_t runs = 1 + 2 * o.params.size();
    if (values.size() != w.speedsMs.size())
        throw std::logic_error("assembleWindSensitivity: values of " + std::to_string(values.size()) + " speeds");
    WindSensitivityResult r;
    r.caseName = caseName;
    r.solver = o.solver;
    r.step = o.step;
    r.wind = w;
    r.params = o.params;
    for (std::size_t s = 0; s < values.size(); ++s) {
        const auto& perAngle = values[s];   // [angle][run]
        if (perAngle.size() != w.anglesDeg.size())
            throw std::logic_error("assembleWindSensitivity: values of " + std::to_string(perAngle.size()) + " angles");
        // Per run: the values over the angles, and their means per channel.
        std::vector<std::vector<std::array<double, sim::kSpectrumChannels>>> byRun(runs);
        std::vector<std::array<double, sim::kSpectrumChannels>> means(runs);
        for (const auto& runsAtAngle : perAngle) {
            if (runsAtAngle.size() != runs) throw std::logic_error("assembleWindSensitivity: runs per angle");
            for (std::size_t k = 0; k < runs; ++k) byRun[k].push_back(runsAtAngle[k]);
        }
        for (std::size_t k = 0; k < runs; ++k)
            for (int ch = 0; ch < sim::kSpectrumChannels; ++ch) {
                double m = 0;
                for (const auto& v : byRun[k]) m += v[ch] / static_cast<double>(byRun[k].size());
                means[k][ch] = m;
            }
        WindSensitivitySpeed sp;
        sp.speedMs = w.speedsMs[s];
        sp.base = budgetOf(byRun[0]);
        for (std::size_t p = 0; p < o.params.size(); ++p) {
            sp.down.push_back(budgetOf(byRun[1 + 2 * p]));
            sp.up.push_back(budgetOf(byRun[2 + 2 * p]));
            sp.meanElasticity.push_back(elasticity(sp.down.back().mean, sp.up.back().mean, o.step));
            sp.worstElasticity.push_back(elasticity(sp.down.back().worst, sp.up.back().worst, o.step));
        }
        sp.channels = sim::assembleSensitivity(caseName + " at " + formatShortest(sp.speedMs) + " m/s", o, means);
        r.speeds.push_back(std::move(sp));
    }
    return r;
}

WindSensitivityStudyResult runWindSensitivityStudy(const sim::CaseSpec& c, const sim::SensitivityOptions& o,
                                                   const WindSensitivityOptions& w, const StudyOptions& s) {
    const std::string text = windSensitivitySweepText(c, o, w);
    const std::vector<sim::SensitivityVariant> variants = sim::sensitivityVariants(o);
    const std::size_t V = variants.size(), A = w.anglesDeg.size(), S = w.speedsMs.size();
    auto where = [&](std::size_t k) {
        return c.name + " at " + formatShortest(w.speedsMs[k / (A * V)]) + " m/s, angle of attack " +
               formatShortest(w.anglesDeg[(k / V) % A]) + " deg, with " + variants[k % V].what;
    };
    const StudyValues v = runStudyValues(text, fs::absolute(c.file).parent_path().string(), s, where);
    WindSensitivityStudyResult res;
    res.exitCode = v.exitCode;
    res.campaignDir = v.campaignDir;
    if (!v.values) return res;
    if (v.values->size() != S * A * V)
        throw std::logic_error("wind sensitivity sweep: " + std::to_string(v.values->size()) + " cases for " +
                               std::to_string(S * A * V) + " runs");
    // Expansion order: elevation (one), speed, angle, then the runs (last fastest); checked.
    std::vector<std::vector<std::vector<std::array<double, sim::kSpectrumChannels>>>> values(
        S, std::vector<std::vector<std::array<double, sim::kSpectrumChannels>>>(A));
    for (std::size_t k = 0; k < v.values->size(); ++k) {
        const std::size_t si = k / (A * V), ai = (k / V) % A;
        const nlohmann::json& p = v.cases[k].parameters;
        const nlohmann::json speed = p.value("wind.speed_ms", nlohmann::json()),
                             angle = p.value("wind.angle_of_attack_deg", nlohmann::json());
        if (!speed.is_number() || !angle.is_number() || speed.get<double>() != w.speedsMs[si] ||
            angle.get<double>() != w.anglesDeg[ai])
            throw std::logic_error("wind sensitivity sweep: case " + std::to_string(k) + " is not " + where(k));
        values[si][ai].push_back((*v.values)[k]);
    }
    res.result = assembleWindSensitivity(c.name, o, w, values);
    return res;
}

nlohmann::json windSensitivityJson(const WindSensitivityResult& r) {
    auto arcsec = [](const BudgetValue& b) {
        return nlohmann::json{{"mean", units::radToArcsec(b.mean)}, {"worst", units::radToArcsec(b.worst)}};
    };
    auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
    nlohmann::json j;
    j["case"] = r.caseName;
    j["solver"] = sim::solverName(r.solver);
    j["step"] = r.step;
    j["elevation_deg"] = r.wind.elevationDeg;
    j["speeds_ms"] = r.wind.speedsMs;
    j["angles_of_attack_deg"] = r.wind.anglesDeg;
    j["rule"] = "per speed, the budget value XEL+EL = sqrt(PE_XEL^2 + PE_EL^2) of the dynamic PE of each case, mean "
                "and worst (max) over the angles of attack; elasticity = (ln B(p (1 + step)) - ln B(p (1 - step))) / "
                "(ln(1 + step) - ln(1 - step)); 'channels' are the elasticities of the angle-mean dynamic value of "
                "each statistics channel (as a single-case sensitivity)";
    nlohmann::json speeds = nlohmann::json::array();
    for (const WindSensitivitySpeed& s : r.speeds) {
        nlohmann::json e;
        e["speed_ms"] = s.speedMs;
        e["base_budget_arcsec"] = arcsec(s.base);
        nlohmann::json rows = nlohmann::json::array();
        for (std::size_t p : r.ranking()) {
            nlohmann::json row;
            row["param"] = r.params[p];
            row["down_budget_arcsec"] = arcsec(s.down[p]);
            row["up_budget_arcsec"] = arcsec(s.up[p]);
            row["elasticity"] = {{"budget_mean", num(s.meanElasticity[p])}, {"budget_worst", num(s.worstElasticity[p])}};
            rows.push_back(row);
        }
        e["rows"] = rows;
        e["channels"] = sim::sensitivityJson(s.channels);
        speeds.push_back(e);
    }
    j["speeds"] = speeds;
    return j;
}

std::string windSensitivityMarkdown(const WindSensitivityResult& r) {
    std::string s = "# Sensitivity of the tracking-stability budget value: " + r.caseName + "\n\n";
    s += std::string(sim::solverName(r.solver)) + " solver; at EL " + formatShortest(r.wind.elevationDeg) +
         " deg, each wind speed over the angles of attack";
    for (std::size_t i = 0; i < r.wind.anglesDeg.size(); ++i)
        s += (i ? ", " : " ") + formatShortest(r.wind.anglesDeg[i]);
    s += " deg; each parameter scaled by 1 -+ " + formatShortest(100 * r.step) +
         " %. Budget value B = dynamic PE XEL+EL (sqrt(XEL^2 + EL^2)), mean (and worst) over the angles of attack, "
         "as the budget table; elasticity = d ln(B) / d ln(p) by central difference.\n\n";
    s += "| rank | parameter |";
    for (const WindSensitivitySpeed& sp : r.speeds) s += " " + formatShortest(sp.speedMs) + " m/s mean | worst |";
    s += "\n|---|---|";
    for (std::size_t i = 0; i < r.speeds.size(); ++i) s += "---|---|";
    s += "\n";
    int rank = 0;
    for (std::size_t p : r.ranking()) {
        s += "| " + std::to_string(++rank) + " | `" + r.params[p] + "` |";
        for (const WindSensitivitySpeed& sp : r.speeds)
            s += " " + fixedOrDash(sp.meanElasticity[p], 3) + " | " + fixedOrDash(sp.worstElasticity[p], 3) + " |";
        s += "\n";
    }
    s += "| | budget value as it is [arcsec] |";
    for (const WindSensitivitySpeed& sp : r.speeds)
        s += " " + fixedOrDash(units::radToArcsec(sp.base.mean), 4) + " | " +
             fixedOrDash(units::radToArcsec(sp.base.worst), 4) + " |";
    s += "\n";
    for (const WindSensitivitySpeed& sp : r.speeds) {
        s += "\n## " + formatShortest(sp.speedMs) + " m/s: elasticities of the angle-mean dynamic values\n\n";
        std::string t = sim::sensitivityMarkdown(sp.channels);
        const std::size_t table = t.find("| rank");
        s += table == std::string::npos ? t : t.substr(table);
    }
    return s;
}

}  // namespace boresight::campaign
