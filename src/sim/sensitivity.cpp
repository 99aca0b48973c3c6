#include "src/sim/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "controllers/control_overrides.hpp"
#include "src/common/error.hpp"
#include "src/common/format.hpp"
#include "src/common/units.hpp"
#include "src/sim/prepare.hpp"
#include "src/sim/simulation.hpp"

namespace boresight::sim {

namespace {

std::array<double, kSpectrumChannels> dynamicValues(const RunResult& r) {
    return {r.total.xel.dynamic,   r.total.el.dynamic,    r.control.xel.dynamic,
            r.control.el.dynamic, r.residual.xel.dynamic, r.residual.el.dynamic};
}

}  // namespace

double SensitivityRow::rankKey() const {
    const double a = std::abs(elasticity[0]), b = std::abs(elasticity[1]);
    return std::max(std::isfinite(a) ? a : 0.0, std::isfinite(b) ? b : 0.0);
}

std::string controlParamPath(const std::string& param) {
    const std::string prefix = kControlParamPrefix;
    return param.compare(0, prefix.size(), prefix) == 0 ? param.substr(prefix.size()) : "";
}

std::vector<SensitivityVariant> sensitivityVariants(const SensitivityOptions& o) {
    if (!(o.step > 0 && o.step < 1)) throw InputError("", "--step", "must be in (0 %, 100 %), e.g. 10%");
    if (o.params.empty()) throw InputError("", "--param", "give at least one parameter (an override path)");
    const std::string prefix = kControlParamPrefix;
    for (const std::string& p : o.params) {
        const bool control = p.compare(0, prefix.size(), prefix) == 0;
        if (control) {
            const std::string path = p.substr(prefix.size());
            if (path.find('=') != std::string::npos)
                throw InputError("", "--param '" + p + "'",
                                 "expected a controller key path without a value, e.g. control:axes.el.position.kp");
            control::splitControlKeyPath(path, "--param '" + p + "'");   // empty parts
        } else if (p.empty() || p.find('@') == std::string::npos || p.find('=') != std::string::npos) {
            throw InputError("", "--param '" + p + "'",
                             "expected an override path ELEMENT[NAME]/...@ATTRIBUTE without a value, e.g. "
                             "bs:beam[leg_*]/section@iz, or control:KEYPATH for the controller file, e.g. "
                             "control:axes.el.position.kp");
        }
    }
    std::vector<SensitivityVariant> v;
    v.push_back({"the case as it is", "", "", -1, 1});
    const double factors[2] = {1 - o.step, 1 + o.step};
    for (std::size_t i = 0; i < o.params.size(); ++i) {
        const std::string path = controlParamPath(o.params[i]);
        for (double f : factors) {
            const std::string scaled = (path.empty() ? o.params[i] : path) + "*=" + formatShortest(f);
            v.push_back({o.params[i] + " x " + formatShortest(f), path.empty() ? scaled : "", path.empty() ? "" : scaled,
                         static_cast<int>(i), f});
        }
    }
    return v;
}

CaseSpec applyVariant(const CaseSpec& c, const SensitivityVariant& v) {
    CaseSpec s = c;
    if (!v.override.empty()) s.overrides.push_back(v.override);
    if (!v.controlOverride.empty()) s.controlOverrides.push_back(v.controlOverride);
    return s;
}

SensitivityResult assembleSensitivity(const std::string& caseName, const SensitivityOptions& o,
                                      const std::vector<std::array<double, kSpectrumChannels>>& values) {
    if (values.size() != 1 + 2 * o.params.size())
        throw std::logic_error("assembleSensitivity: " + std::to_string(values.size()) + " runs for " +
                               std::to_string(o.params.size()) + " parameters");
    SensitivityResult r;
    r.caseName = caseName;
    r.solver = o.solver;
    r.step = o.step;
    r.base = values[0];
    const double dlnp = std::log(1 + o.step) - std::log(1 - o.step);
    // A channel whose dynamic value is rounding noise (a torque the line of
    // sight does not feel in that axis) has no meaningful elasticity.
    const double scale = std::max(r.base[0], r.base[1]);
    for (std::size_t i = 0; i < o.params.size(); ++i) {
        SensitivityRow row;
        row.param = o.params[i];
        row.down = values[1 + 2 * i];
        row.up = values[2 + 2 * i];
        for (int ch = 0; ch < kSpectrumChannels; ++ch)
            row.elasticity[ch] = row.down[ch] > 0 && row.up[ch] > 0 && r.base[ch] >= kNegligibleDynamic * scale
                                     ? (std::log(row.up[ch]) - std::log(row.down[ch])) / dlnp
                                     : std::nan("");
        r.rows.push_back(row);
    }
    std::stable_sort(r.rows.begin(), r.rows.end(),
                     [](const SensitivityRow& a, const SensitivityRow& b) { return a.rankKey() > b.rankKey(); });
    return r;
}

SensitivityResult calcSensitivity(const CaseSpec& c, const SensitivityOptions& o, const SensitivityProgress& progress) {
    const std::vector<SensitivityVariant> variants = sensitivityVariants(o);
    PrepareOptions po;
    po.solver = o.solver;
    po.durationS = o.durationS;
    // Every scaled case prepared first: a path that matches nothing is refused before any run.
    std::vector<PreparedCase> prepared;
    for (const SensitivityVariant& v : variants) prepared.push_back(prepareCase(applyVariant(c, v), po));
    const int runs = static_cast<int>(prepared.size());
    std::vector<std::array<double, kSpectrumChannels>> values;
    for (int k = 0; k < runs; ++k) {
        const std::string& what = variants[static_cast<std::size_t>(k)].what;
        if (progress) progress(k + 1, runs, what);
        const RunResult res = simulate(prepared[static_cast<std::size_t>(k)]);
        if (!res.ok()) throw RunError(c.name + " with " + what + ": the run diverged: " + res.error);
        values.push_back(dynamicValues(res));
    }
    return assembleSensitivity(c.name, o, values);
}

nlohmann::json sensitivityJson(const SensitivityResult& r) {
    const auto& names = spectrumChannelNames();
    auto arcsec = [&](const std::array<double, kSpectrumChannels>& v) {
        nlohmann::json j;
        for (int c = 0; c < kSpectrumChannels; ++c) j[names[c]] = units::radToArcsec(v[c]);
        return j;
    };
    nlohmann::json j;
    j["case"] = r.caseName;
    j["solver"] = solverName(r.solver);
    j["step"] = r.step;
    j["rule"] = "elasticity = (ln PE(p (1 + step)) - ln PE(p (1 - step))) / (ln(1 + step) - ln(1 - step)), PE the "
                "dynamic value of each channel; rows ranked by the larger |elasticity| of pe_xel and pe_el";
    j["base_dynamic_arcsec"] = arcsec(r.base);
    nlohmann::json rows = nlohmann::json::array();
    for (const SensitivityRow& row : r.rows) {
        nlohmann::json e;
        e["param"] = row.param;
        e["down_dynamic_arcsec"] = arcsec(row.down);
        e["up_dynamic_arcsec"] = arcsec(row.up);
        nlohmann::json el;
        for (int c = 0; c < kSpectrumChannels; ++c)
            el[names[c]] = std::isfinite(row.elasticity[c]) ? nlohmann::json(row.elasticity[c]) : nlohmann::json();
        e["elasticity"] = el;
        rows.push_back(e);
    }
    j["rows"] = rows;
    return j;
}

std::string sensitivityMarkdown(const SensitivityResult& r) {
    auto e = [](double v) { return std::isfinite(v) ? formatFixed(v, 3, true) : "-"; };
    std::string s = "# Sensitivity of the dynamic pointing error: " + r.caseName + "\n\n";
    s += std::string(solverName(r.solver)) + " solver; each parameter scaled by 1 -+ " + formatShortest(100 * r.step) +
         " %; elasticity = d ln(PE) / d ln(p) by central difference (+1: PE grows in proportion). Dynamic PE as it "
         "is: XEL " + formatFixed(units::radToArcsec(r.base[0]), 3) + "\", EL " +
         formatFixed(units::radToArcsec(r.base[1]), 3) + "\".\n\n";
    s += "| rank | parameter | XEL | EL | control XEL | control EL | residual XEL | residual EL |\n";
    s += "|---|---|---|---|---|---|---|---|\n";
    int rank = 0;
    for (const SensitivityRow& row : r.rows) {
        s += "| " + std::to_string(++rank) + " | `" + row.param + "` |";
        for (int c = 0; c < kSpectrumChannels; ++c) s += " " + e(row.elasticity[c]) + " |";
        s += "\n";
    }
    return s;
}

}  // namespace boresight::sim
