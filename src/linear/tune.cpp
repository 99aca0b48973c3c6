#include "src/linear/tune.hpp"

#include <nlopt.hpp>

#include <cmath>
#include <limits>

#include "src/common/error.hpp"

namespace boresight::linear {

TuneResult tuneAxis(const model::BuiltSystem& sys, const control::ControlConfig& start, const std::string& axis,
                    const TuneTargets& tg) {
    if (!(tg.bandwidthHz > 0)) throw InputError("", "--bandwidth", "must be > 0 Hz");
    if (!(tg.phaseMarginDeg > 0 && tg.phaseMarginDeg < 90)) throw InputError("", "--phase-margin", "must be in (0, 90) deg");
    if (tg.elevationsDeg.empty()) throw InputError("", "--elevation", "no elevation to tune at");
    std::vector<ServoPlant> plants;
    for (double el : tg.elevationsDeg) plants.push_back(buildServoPlant(sys, start, {0.0, el * M_PI / 180}));
    const double J = axis == "az" ? plants[0].inertiaAz : plants[0].inertiaEl;

    TuneResult best;
    best.control = start;
    best.cost = std::numeric_limits<double>::infinity();
    LoopAnalysisOptions lo;
    lo.points = 400;

    // The position gain sets the bandwidth almost alone: for a given
    // velocity loop (one model per velocity gain) and integral ratio, solve kp
    // by bisection in log(kp) so that the mean bandwidth over the elevations
    // meets the target (the bandwidth is monotonic in kp but may jump where a
    // resonance peak crosses -3 dB, so no secant steps); the outer search
    // moves the velocity gain and the position integral to meet the margins.
    auto velocityLoops = [&](const control::ControlConfig& c) {
        std::vector<VelocityLoopModel> v;
        for (const ServoPlant& p : plants) v.push_back(buildVelocityLoop(sys, p, c, axis));
        return v;
    };
    auto bandwidthAt = [&](const std::vector<VelocityLoopModel>& v, double logKp, double ratio,
                           std::vector<LoopAnalysis>& res) {
        res.clear();
        double bw = 0;
        bool ok = true;
        for (const auto& m : v) {
            res.push_back(analyzeLoop(m, std::exp(logKp), ratio * std::exp(logKp), lo));
            const LoopAnalysis& r = res.back();
            // Velocity loops stable and positive margins: the position loop is stable (Nyquist).
            if (!m.stable || !std::isfinite(r.bandwidthHz) || !(r.margins.phaseMarginDeg > 0) ||
                !(r.margins.gainMarginDb > 0))
                ok = false;
            bw += r.bandwidthHz / v.size();
        }
        return ok ? bw : -1.0;
    };
    double lastLogKp = std::log(start.axis(axis).positionKp > 0 ? start.axis(axis).positionKp : 1.0);
    auto solveKp = [&](control::ControlConfig& c, std::vector<LoopAnalysis>& res) -> bool {
        control::AxisConfig& a = c.updAxis(axis);
        const double ratio = a.positionKp > 0 ? a.positionKi / a.positionKp : 0.0;
        const std::vector<VelocityLoopModel> v = velocityLoops(c);
        double lo = lastLogKp - 0.3, hi = lastLogKp + 0.3;
        double blo = bandwidthAt(v, lo, ratio, res), bhi = bandwidthAt(v, hi, ratio, res);
        for (int k = 0; k < 12 && !(blo >= 0 && blo <= tg.bandwidthHz); ++k) {
            hi = lo;
            lo -= 0.5;
            blo = bandwidthAt(v, lo, ratio, res);
        }
        for (int k = 0; k < 12 && bhi >= 0 && bhi < tg.bandwidthHz; ++k) {
            lo = hi;
            blo = bhi;
            hi += 0.5;
            bhi = bandwidthAt(v, hi, ratio, res);
        }
        if (!(blo >= 0 && blo <= tg.bandwidthHz)) return false;
        for (int it = 0; it < 16 && hi - lo > 2e-4; ++it) {
            const double mid = 0.5 * (lo + hi);
            const double b = bandwidthAt(v, mid, ratio, res);
            if (b < 0 || b > tg.bandwidthHz) hi = mid;
            else lo = mid;
        }
        bandwidthAt(v, lo, ratio, res);
        a.positionKp = std::exp(lo);
        a.positionKi = ratio * a.positionKp;
        lastLogKp = lo;
        return true;
    };
    auto apply = [&](const std::vector<double>& x, control::ControlConfig& c) {
        control::AxisConfig& a = c.updAxis(axis);
        a.velocityKp = std::exp(x[0]);
        const double ratio = std::max(0.0, x[1]);
        if (a.positionKp <= 0) a.positionKp = 2 * M_PI * tg.bandwidthHz * 0.35;
        a.positionKi = ratio * a.positionKp;
    };
    auto cost = [&](const std::vector<double>& x) {
        control::ControlConfig c = start;
        apply(x, c);
        std::vector<LoopAnalysis> res;
        if (!solveKp(c, res)) return 1e6;
        double f = 0;
        for (const auto& a : res) {
            const double ep = (a.margins.phaseMarginDeg - tg.phaseMarginDeg) / 1.0;
            f += ep * ep;
            if (tg.gainMarginDb) {
                const double gm = std::isfinite(a.margins.gainMarginDb) ? a.margins.gainMarginDb : 60.0;
                const double eg = (gm - *tg.gainMarginDb) / 0.5;
                f += eg * eg;
            }
            const double eb = (a.bandwidthHz / tg.bandwidthHz - 1) / 0.02;
            f += eb * eb;
        }
        // Prefer no position integral when it is not needed.
        return f / res.size() + 1e-3 * x[1] * x[1];
    };

    const control::AxisConfig& a0 = start.axis(axis);
    std::vector<double> x = {std::log(a0.velocityKp > 0 ? a0.velocityKp : J * 2 * M_PI * 3 * tg.bandwidthHz),
                             a0.positionKp > 0 ? a0.positionKi / a0.positionKp : 0.0};
    nlopt::opt opt(nlopt::LN_NELDERMEAD, 2);
    opt.set_lower_bounds({std::log(J * 1e-2), 0.0});
    opt.set_upper_bounds({std::log(J * 1e4), 3.0});
    opt.set_initial_step({0.25, 0.15});
    opt.set_xtol_rel(1e-4);
    opt.set_ftol_abs(1e-4);
    opt.set_maxeval(150);
    int evals = 0;
    std::function<double(const std::vector<double>&)> fn = [&](const std::vector<double>& xx) {
        ++evals;
        return cost(xx);
    };
    opt.set_min_objective(
        [](const std::vector<double>& xx, std::vector<double>&, void* data) {
            return (*static_cast<std::function<double(const std::vector<double>&)>*>(data))(xx);
        },
        &fn);
    double fmin = 0;
    for (int round = 0; round < 3; ++round) {
        const double before = round == 0 ? std::numeric_limits<double>::infinity() : fmin;
        try {
            opt.optimize(x, fmin);
        } catch (const nlopt::roundoff_limited&) {
        } catch (const std::exception& e) {
            throw RunError(std::string("tune: optimizer failed: ") + e.what());
        }
        if (fmin > 0.999 * before) break;
    }
    {
        std::vector<LoopAnalysis> res;
        apply(x, best.control);
        solveKp(best.control, res);
    }
    best.analyses.clear();
    for (const ServoPlant& p : plants) best.analyses.push_back(analyzeAxisLoop(sys, p, best.control, axis));
    best.cost = fmin;
    best.evaluations = evals;
    best.met = true;
    for (const auto& a : best.analyses) {
        if (!lti::isStable(a.closed.closedLoop)) best.met = false;
        if (std::abs(a.bandwidthHz / tg.bandwidthHz - 1) > 0.10) best.met = false;
        if (std::abs(a.margins.phaseMarginDeg - tg.phaseMarginDeg) > 5) best.met = false;
        if (tg.gainMarginDb && std::abs(a.margins.gainMarginDb - *tg.gainMarginDb) > 2) best.met = false;
    }
    return best;
}

}  // namespace boresight::linear
