#include "src/sim/verify.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "src/common/units.hpp"

namespace boresight::sim {

namespace {

double relativeDifference(double reference, double value) {
    const double d = std::abs(value - reference);
    if (d == 0) return 0;
    if (reference == 0) return std::numeric_limits<double>::infinity();
    return d / std::abs(reference);
}

}  // namespace

VerifyReport verifySolvers(const CaseSpec& c, double tolerance, const PrepareOptions& options,
                           const ProgressCallback& progress) {
    VerifyReport r;
    r.tolerance = tolerance;
    PrepareOptions o = options;
    o.solver = Solver::Nonlinear;
    r.nonlinear = runCase(c, progress, o);
    o.solver = Solver::Modal;
    r.modal = runCase(c, progress, o);
    const RunResult& a = r.nonlinear.result;
    const RunResult& b = r.modal.result;
    const PointingStats* qa[3] = {&a.total, &a.control, &a.residual};
    const PointingStats* qb[3] = {&b.total, &b.control, &b.residual};
    const char* qn[3] = {"pe", "control", "residual"};
    for (int q = 0; q < 3; ++q)
        for (int ax = 0; ax < 2; ++ax) {
            const SeriesStats& sa = ax == 0 ? qa[q]->xel : qa[q]->el;
            const SeriesStats& sb = ax == 0 ? qb[q]->xel : qb[q]->el;
            const double va[3] = {sa.staticValue, sa.dynamic, sa.peak}, vb[3] = {sb.staticValue, sb.dynamic, sb.peak};
            const char* sn[3] = {"static", "dynamic", "peak"};
            for (int s = 0; s < 3; ++s) {
                VerifyRow row;
                row.quantity = qn[q];
                row.axis = ax == 0 ? "xel" : "el";
                row.statistic = sn[s];
                row.nonlinear = va[s];
                row.modal = vb[s];
                row.relative = relativeDifference(va[s], vb[s]);
                row.checked = s == 1;
                row.pass = !row.checked || row.relative <= tolerance;  // NaN fails
                if (!row.pass) r.pass = false;
                r.rows.push_back(row);
            }
        }
    if (!a.ok() || !b.ok()) r.pass = false;
    return r;
}

std::string verifyTable(const VerifyReport& r) {
    std::string out;
    char line[256];
    std::snprintf(line, sizeof line, "%-9s %-4s %-8s %14s %14s %12s %10s  %s\n", "quantity", "axis", "stat",
                  "nonlinear \"", "modal \"", "diff \"", "rel diff", "check");
    out += line;
    for (const VerifyRow& row : r.rows) {
        const double n = units::radToArcsec(row.nonlinear), m = units::radToArcsec(row.modal);
        char rel[32];
        if (std::isinf(row.relative)) std::snprintf(rel, sizeof rel, "%10s", "inf");
        else std::snprintf(rel, sizeof rel, "%9.3f%%", 100 * row.relative);
        std::snprintf(line, sizeof line, "%-9s %-4s %-8s %14.6f %14.6f %12.3e %10s  %s\n", row.quantity.c_str(),
                      row.axis.c_str(), row.statistic.c_str(), n, m, m - n, rel,
                      row.checked ? (row.pass ? "ok" : "FAIL") : "-");
        out += line;
    }
    const RunResult& a = r.nonlinear.result;
    const RunResult& b = r.modal.result;
    std::snprintf(line, sizeof line,
                  "nonlinear: %s, %.1f s simulated in %.2f s (RTF %.1f); modal: %s, %.2f s (RTF %.0f; linearisation "
                  "%.2f s, %d modes, cut-off %g Hz)\n",
                  runStatusName(a.status), a.simulatedS, a.wallS, a.wallS > 0 ? a.simulatedS / a.wallS : 0.0,
                  runStatusName(b.status), b.wallS, b.wallS > 0 ? b.simulatedS / b.wallS : 0.0, b.modal.linearizeS,
                  b.modal.modes, b.modal.cutoffHz);
    out += line;
    std::snprintf(line, sizeof line, "%s: every dynamic value %s within %.3g%% of the nonlinear run\n",
                  r.pass ? "PASS" : "FAIL", r.pass ? "is" : "is not", 100 * r.tolerance);
    out += line;
    return out;
}

nlohmann::json verifyJson(const VerifyReport& r) {
    nlohmann::json j;
    j["tolerance"] = r.tolerance;
    j["pass"] = r.pass;
    j["nonlinear"] = {{"status", runStatusName(r.nonlinear.result.status)}, {"wall_s", r.nonlinear.result.wallS}};
    j["modal"] = {{"status", runStatusName(r.modal.result.status)},
                  {"wall_s", r.modal.result.wallS},
                  {"linearize_s", r.modal.result.modal.linearizeS},
                  {"modes", r.modal.result.modal.modes},
                  {"cutoff_hz", r.modal.result.modal.cutoffHz}};
    nlohmann::json rows = nlohmann::json::array();
    for (const VerifyRow& row : r.rows) {
        auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
        rows.push_back({{"quantity", row.quantity},
                        {"axis", row.axis},
                        {"statistic", row.statistic},
                        {"nonlinear_arcsec", num(units::radToArcsec(row.nonlinear))},
                        {"modal_arcsec", num(units::radToArcsec(row.modal))},
                        {"relative_difference", num(row.relative)},
                        {"checked", row.checked},
                        {"pass", row.pass}});
    }
    j["rows"] = rows;
    return j;
}

}  // namespace boresight::sim
